#include "common/chem/selection_lexer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "common/base/error.h"

namespace ocular::selection_detail {
namespace {

bool is_ascii_alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

std::string lower_ascii(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

// Why a character is refused, for the characters users of other programs type.
std::string character_hint(char c) {
  switch (c) {
    case ',': return " (separate values with spaces)";
    case '/': return " (PyMOL '/' paths are not supported; use e.g. 'chain A and resid 10 and name CA')";
    case ':': return " (write ranges as 10-20 or 10 to 20)";
    case '@': case '%': case '$': return " (macros and variables of other programs are not supported)";
    case '[': case ']': case '{': case '}': return " (use '(' and ')' for grouping)";
    default: return "";
  }
}

std::string printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string(1, c);
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", unsigned(u));
  return buf;
}

}  // namespace

bool is_word_char(char c) {
  return is_ascii_alnum(c) || c == '\'' || c == '*' || c == '?' || c == '_' || c == '+' || c == '-' ||
         c == '.';
}

void throw_selection_error(const std::string& expr, const std::string& msg, int column) {
  // A long expression is not echoed whole: the 30 characters before the column say where.
  std::string shown = expr;
  if (shown.size() > 80) {
    const size_t at = std::min(size_t(std::max(column - 1, 0)), shown.size());
    const size_t from = at > 30 ? at - 30 : 0;
    shown = (from > 0 ? "..." : "") + shown.substr(from, 60) + (from + 60 < shown.size() ? "..." : "");
  }
  throw InputError("selection \"" + shown + "\" : " + msg + " at column " + std::to_string(column));
}

std::vector<Token> tokenize_selection(const std::string& expr, size_t max_tokens) {
  std::vector<Token> tokens;
  size_t i = 0;
  const size_t n = expr.size();
  while (i < n) {
    const char c = expr[i];
    if (is_space(c)) {
      ++i;
      continue;
    }
    Token t;
    t.column = int(i) + 1;
    size_t len = 1;
    if (c == '(' || c == ')') {
      t.kind = c == '(' ? Token::LParen : Token::RParen;
    } else if (c == '&') {
      t.kind = Token::And;
    } else if (c == '|') {
      t.kind = Token::Or;
    } else if (c == '!') {
      if (i + 1 < n && expr[i + 1] == '=') {
        t.kind = Token::Cmp;
        t.cmp = CmpOp::Ne;
        len = 2;
      } else {
        t.kind = Token::Not;
      }
    } else if (c == '<' || c == '>') {
      t.kind = Token::Cmp;
      const bool eq = i + 1 < n && expr[i + 1] == '=';
      t.cmp = c == '<' ? (eq ? CmpOp::Le : CmpOp::Lt) : (eq ? CmpOp::Ge : CmpOp::Gt);
      len = eq ? 2 : 1;
    } else if (c == '=') {
      t.kind = Token::Cmp;
      t.cmp = CmpOp::Eq;
      len = i + 1 < n && expr[i + 1] == '=' ? 2 : 1;
    } else if (c == '"') {
      const size_t close = expr.find('"', i + 1);
      if (close == std::string::npos) throw_selection_error(expr, "unterminated quoted value", t.column);
      if (close == i + 1) throw_selection_error(expr, "empty quoted value", t.column);
      t.kind = Token::Quoted;
      t.value = expr.substr(i + 1, close - i - 1);
      len = close - i + 1;
    } else if (is_word_char(c)) {
      size_t j = i;
      while (j < n && is_word_char(expr[j])) ++j;
      t.kind = Token::Word;
      len = j - i;
      t.value = expr.substr(i, len);
      t.lower = lower_ascii(t.value);
    } else {
      throw_selection_error(expr, "unexpected character '" + printable(c) + "'" + character_hint(c), t.column);
    }
    t.text = expr.substr(i, len);
    i += len;
    tokens.push_back(std::move(t));
    if (tokens.size() > max_tokens) throw_selection_error(expr, "expression too long", tokens.back().column);
  }
  Token end;
  end.kind = Token::End;
  end.text = "end of expression";
  end.column = int(n) + 1;
  tokens.push_back(std::move(end));
  return tokens;
}

NumberParse parse_number(const std::string& s, double& out) {
  size_t i = 0;
  const size_t n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  size_t digits = 0;
  while (i < n && is_digit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return NumberParse::Malformed;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < n && is_digit(s[i])) ++i, ++exp_digits;
    if (exp_digits == 0) return NumberParse::Malformed;
  }
  if (i != n) return NumberParse::Malformed;
  // from_chars takes no '+' and is locale-independent.
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  double v = 0;
  const auto r = std::from_chars(first, s.data() + n, v);
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(v)) return NumberParse::OutOfRange;
  if (r.ec != std::errc() || r.ptr != s.data() + n) return NumberParse::Malformed;
  out = v;
  return NumberParse::Ok;
}

}  // namespace ocular::selection_detail
