// Tokens of the atom selection language (docs/selection-language.md); used only by
// selection.cpp. Not a public API.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace ocular::selection_detail {

enum class CmpOp { Lt, Le, Gt, Ge, Eq, Ne };

struct Token {
  enum Kind {
    Word,    // run of identifier characters: letters, digits, ' * ? _ + - .
    Quoted,  // "..." (value = the characters between the quotes)
    LParen,
    RParen,
    And,     // &
    Or,      // |
    Not,     // !
    Cmp,     // < <= > >= == = !=
    End
  } kind = End;
  std::string text;   // as written ("end of expression" for End)
  std::string value;  // Word: as written; Quoted: without the quotes
  std::string lower;  // Word: lowercase (for keywords); empty otherwise
  CmpOp cmp = CmpOp::Eq;
  int column = 1;     // 1-based
};

// Letters, digits and ' * ? _ + - . (ASCII only).
bool is_word_char(char c);

// Throws the InputError `selection "EXPR" : MSG at column N` (a long EXPR shortened
// around the column).
[[noreturn]] void throw_selection_error(const std::string& expr, const std::string& msg, int column);

// The tokens of `expr`, ending with an End token. Throws on a character outside the
// language, an unterminated or empty quoted value, and more than `max_tokens` tokens.
std::vector<Token> tokenize_selection(const std::string& expr, size_t max_tokens);

enum class NumberParse { Ok, Malformed, OutOfRange };
// Strict decimal number [+-]?(D+[.D*]|.D+)([eE][+-]?D+)?; finite (no inf, nan, hex).
NumberParse parse_number(const std::string& s, double& out);

}  // namespace ocular::selection_detail
