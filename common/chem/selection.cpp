#include "common/chem/selection.h"

#include <cctype>
#include <memory>
#include <utility>

#include "common/chem/element_data.h"
#include "common/base/error.h"

namespace ocular {
namespace {

struct Token {
  enum Kind { Word, LParen, RParen, End } kind = End;
  std::string text;  // the word as written
  std::string lower; // lowercase, for keywords
  int column = 1;    // 1-based
};

std::string to_lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string to_upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
bool iequals_upper(const std::string& s, const std::string& upper) {
  if (s.size() != upper.size()) return false;
  for (size_t i = 0; i < s.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(s[i])) != upper[i]) return false;
  return true;
}

const char* const kKeywords[] = {"all",   "none",    "protein", "nucleic", "water", "hetero",
                                 "hydrogen", "backbone", "chain", "resname", "resid", "index",
                                 "element",  "name",     "not",   "and",     "or"};
bool is_keyword(const std::string& lower) {
  for (const char* k : kKeywords)
    if (lower == k) return true;
  return false;
}

struct Node {
  enum Op { Flag, All, None, Backbone, Chain, ResName, ResId, Index, Element, Name, Not, And, Or };
  Op op = All;
  uint8_t flag = 0;
  std::vector<std::string> words;                  // chain (as is), resname/name (upper)
  std::vector<std::pair<long long, long long>> ranges;  // resid, index
  std::vector<int> elements;
  std::unique_ptr<Node> a;               // Not's operand
  std::vector<std::unique_ptr<Node>> terms;  // And/Or: a chain "x or y or z" is one node (depth 1, not 3)
};
using NodePtr = std::unique_ptr<Node>;

class Parser {
 public:
  explicit Parser(const std::string& expr) : expr_(expr) { tokenize(); }

  NodePtr parse() {
    if (tok().kind == Token::End) error("empty expression", tok());
    NodePtr n = parse_or(nullptr);
    const Token& t = tok();
    if (t.kind == Token::RParen) error("unexpected ')'", t);
    if (t.kind != Token::End)
      error("expected 'and', 'or' or the end of the expression, found '" + t.text + "'", t);
    return n;
  }

 private:
  [[noreturn]] void error(const std::string& msg, const Token& t) const {
    // A long expression is not echoed whole: the 30 characters before the column say where.
    std::string shown = expr_;
    if (shown.size() > 80) {
      const size_t at = std::min(size_t(std::max(t.column - 1, 0)), shown.size());
      const size_t from = at > 30 ? at - 30 : 0;
      shown = (from > 0 ? "..." : "") + shown.substr(from, 60) + (from + 60 < shown.size() ? "..." : "");
    }
    throw InputError("selection \"" + shown + "\" : " + msg + " at column " + std::to_string(t.column));
  }

  void tokenize() {
    size_t i = 0;
    while (i < expr_.size()) {
      char c = expr_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
        continue;
      }
      Token t;
      t.column = int(i) + 1;
      if (c == '(' || c == ')') {
        t.kind = c == '(' ? Token::LParen : Token::RParen;
        t.text = std::string(1, c);
        ++i;
      } else {
        size_t j = i;
        while (j < expr_.size() && !std::isspace(static_cast<unsigned char>(expr_[j])) &&
               expr_[j] != '(' && expr_[j] != ')')
          ++j;
        t.kind = Token::Word;
        t.text = expr_.substr(i, j - i);
        t.lower = to_lower(t.text);
        i = j;
      }
      tokens_.push_back(std::move(t));
      if (tokens_.size() > kMaxTokens) error("expression too long", tokens_.back());
    }
    Token end;
    end.kind = Token::End;
    end.text = "end of expression";
    end.column = int(expr_.size()) + 1;
    tokens_.push_back(std::move(end));
  }

  const Token& tok() const { return tokens_[pos_]; }
  bool at_word(const char* lower) const { return tok().kind == Token::Word && tok().lower == lower; }

  // `term (OP term)*` as one n-ary node: the tree's depth grows only with parentheses
  // and 'not' (bounded by kMaxDepth), never with the length of a chain.
  template <typename Term>
  NodePtr chain(Node::Op op, const char* word, const Token* after, Term term) {
    NodePtr first = term(after);
    if (!at_word(word)) return first;
    auto n = std::make_unique<Node>();
    n->op = op;
    n->terms.push_back(std::move(first));
    while (at_word(word)) {
      const Token& t = tok();
      ++pos_;
      n->terms.push_back(term(&t));
    }
    return n;
  }

  NodePtr parse_or(const Token* after) {
    return chain(Node::Or, "or", after, [this](const Token* a) { return parse_and(a); });
  }

  NodePtr parse_and(const Token* after) {
    return chain(Node::And, "and", after, [this](const Token* a) { return parse_not(a); });
  }

  NodePtr parse_not(const Token* after) {
    if (++depth_ > kMaxDepth) error("expression nested too deeply", tok());
    NodePtr n;
    if (at_word("not")) {
      const Token& op = tok();
      ++pos_;
      n = std::make_unique<Node>();
      n->op = Node::Not;
      n->a = parse_not(&op);
    } else {
      n = parse_primary(after);
    }
    --depth_;
    return n;
  }

  NodePtr parse_primary(const Token* after) {
    const Token& t = tok();
    std::string where = after ? " after '" + after->text + "'" : "";
    if (t.kind == Token::LParen) {
      ++pos_;
      NodePtr inner = parse_or(&t);
      if (tok().kind != Token::RParen)
        error("expected ')' to close the '(' of column " + std::to_string(t.column) +
                  ", found '" + tok().text + "'",
              tok());
      ++pos_;
      return inner;
    }
    if (t.kind == Token::End) error("expected a term" + where, t);
    if (t.kind == Token::RParen) error("expected a term" + where + ", found ')'", t);
    if (t.lower == "and" || t.lower == "or")
      error("expected a term" + where + ", found '" + t.text + "'", t);
    ++pos_;
    auto n = std::make_unique<Node>();
    const std::string& k = t.lower;
    if (k == "all") n->op = Node::All;
    else if (k == "none") n->op = Node::None;
    else if (k == "backbone") n->op = Node::Backbone;
    else if (k == "protein") set_flag(*n, ATOM_PROTEIN);
    else if (k == "nucleic") set_flag(*n, ATOM_NUCLEIC);
    else if (k == "water") set_flag(*n, ATOM_WATER);
    else if (k == "hetero") set_flag(*n, ATOM_HETERO);
    else if (k == "hydrogen") set_flag(*n, ATOM_HYDROGEN);
    else if (k == "chain" || k == "resname" || k == "name" || k == "element" || k == "resid" ||
             k == "index")
      parse_values(*n, t);
    else
      error("unknown keyword '" + t.text + "'", t);
    return n;
  }

  static void set_flag(Node& n, uint8_t f) {
    n.op = Node::Flag;
    n.flag = f;
  }

  void parse_values(Node& n, const Token& key) {
    const std::string& k = key.lower;
    std::vector<const Token*> values;
    while (tok().kind == Token::Word && !is_keyword(tok().lower)) values.push_back(&tokens_[pos_++]);
    if (values.empty()) {
      const char* what = k == "chain" ? "chain names" : k == "resname" ? "residue names"
                       : k == "name" ? "atom names" : k == "element" ? "element symbols"
                       : k == "resid" ? "residue numbers or ranges" : "atom indices or ranges";
      error(std::string("expected ") + what + " after '" + key.text + "'", tok());
    }
    for (const Token* v : values) {
      if (k == "chain") {
        n.op = Node::Chain;
        n.words.push_back(v->text);
      } else if (k == "resname" || k == "name") {
        n.op = k == "name" ? Node::Name : Node::ResName;
        n.words.push_back(to_upper(v->text));
      } else if (k == "element") {
        n.op = Node::Element;
        int z = element_from_symbol(v->text);
        if (z == 0 && to_upper(v->text) != "X") error("unknown element '" + v->text + "'", *v);
        n.elements.push_back(z);
      } else {
        bool resid = k == "resid";
        n.op = resid ? Node::ResId : Node::Index;
        n.ranges.push_back(parse_range(*v, resid));
      }
    }
  }

  // "12", "-3", "10-20", "-5--2" (negative numbers only for resid).
  std::pair<long long, long long> parse_range(const Token& t, bool allow_negative) const {
    const std::string& s = t.text;
    const char* what = allow_negative ? "residue number or range" : "atom index or range";
    size_t i = 0;
    auto number = [&](long long& out) {
      size_t b = i;
      if (allow_negative && i < s.size() && s[i] == '-') ++i;
      size_t digits = i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      if (i == digits || i - digits > 12) return false;
      out = std::stoll(s.substr(b, i - b));
      return true;
    };
    long long lo = 0, hi = 0;
    bool ok = number(lo);
    hi = lo;
    if (ok && i < s.size()) {
      ok = s[i] == '-';
      ++i;
      ok = ok && number(hi) && i == s.size();
    }
    if (!ok) error(std::string("malformed ") + what + " '" + s + "'", t);
    if (hi < lo) error("empty range '" + s + "' (the end is below the start)", t);
    return {lo, hi};
  }

  static constexpr int kMaxDepth = 500;
  static constexpr size_t kMaxTokens = 20000;
  const std::string& expr_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;
};

bool in_ranges(long long v, const std::vector<std::pair<long long, long long>>& r) {
  for (const auto& p : r)
    if (v >= p.first && v <= p.second) return true;
  return false;
}

const Residue* residue_of(const Structure& s, size_t i) {
  if (i >= s.residue.size() || s.residue[i] >= s.residues.size()) return nullptr;
  return &s.residues[s.residue[i]];
}

std::vector<uint8_t> evaluate(const Node& n, const Structure& s) {
  const size_t count = s.atom_count();
  std::vector<uint8_t> m(count, 0);
  auto flag = [&](size_t i) { return i < s.flags.size() ? s.flags[i] : uint8_t(0); };
  auto name_is = [&](size_t i, const std::string& upper) {
    return i < s.atom_name.size() && iequals_upper(s.atom_name[i], upper);
  };
  switch (n.op) {
    case Node::All: std::fill(m.begin(), m.end(), 1); break;
    case Node::None: break;
    case Node::Flag:
      for (size_t i = 0; i < count; ++i) m[i] = (flag(i) & n.flag) != 0;
      break;
    case Node::Backbone:
      for (size_t i = 0; i < count; ++i)
        m[i] = (flag(i) & ATOM_PROTEIN) &&
               (name_is(i, "N") || name_is(i, "CA") || name_is(i, "C") || name_is(i, "O"));
      break;
    case Node::Chain:
      for (size_t i = 0; i < count; ++i) {
        const Residue* r = residue_of(s, i);
        if (!r || r->chain < 0 || size_t(r->chain) >= s.chains.size()) continue;
        for (const std::string& w : n.words)
          if (s.chains[size_t(r->chain)].name == w) m[i] = 1;
      }
      break;
    case Node::ResName:
      for (size_t i = 0; i < count; ++i)
        if (const Residue* r = residue_of(s, i))
          for (const std::string& w : n.words)
            if (iequals_upper(r->name, w)) m[i] = 1;
      break;
    case Node::ResId:
      for (size_t i = 0; i < count; ++i)
        if (const Residue* r = residue_of(s, i)) m[i] = in_ranges(r->seq_num, n.ranges);
      break;
    case Node::Index:
      for (const auto& p : n.ranges)
        for (long long i = std::max(0LL, p.first); i <= p.second && size_t(i) < count; ++i) m[size_t(i)] = 1;
      break;
    case Node::Element:
      for (size_t i = 0; i < count && i < s.element.size(); ++i)
        for (int z : n.elements)
          if (s.element[i] == z) m[i] = 1;
      break;
    case Node::Name:
      for (size_t i = 0; i < count; ++i)
        for (const std::string& w : n.words)
          if (name_is(i, w)) m[i] = 1;
      break;
    case Node::Not:
      m = evaluate(*n.a, s);
      for (auto& v : m) v = !v;
      break;
    case Node::And:
    case Node::Or: {
      m = evaluate(*n.terms[0], s);
      for (size_t k = 1; k < n.terms.size(); ++k) {
        const std::vector<uint8_t> r = evaluate(*n.terms[k], s);
        for (size_t i = 0; i < count; ++i) m[i] = n.op == Node::And ? (m[i] && r[i]) : (m[i] || r[i]);
      }
      break;
    }
  }
  return m;
}

}  // namespace

std::vector<uint8_t> evaluate_selection(const Structure& s, const std::string& expr) {
  NodePtr root = Parser(expr).parse();
  return evaluate(*root, s);
}

void check_selection_syntax(const std::string& expr) { Parser(expr).parse(); }

}  // namespace ocular
