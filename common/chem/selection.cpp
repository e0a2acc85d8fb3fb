// The selection language of docs/selection-language.md: a recursive-descent parser over
// the tokens of selection_lexer.cpp, building a tree that is then evaluated atom-parallel.
// Every error is found while parsing, so check_selection_syntax and evaluate_selection
// refuse exactly the same expressions.
#include "common/chem/selection.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <utility>

#include "common/base/error.h"
#include "common/base/text.h"
#include "common/chem/element_data.h"
#include "common/chem/selection_lexer.h"

namespace ocular {
namespace {

using selection_detail::CmpOp;
using selection_detail::NumberParse;
using selection_detail::Token;

char upper(char c) { return c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c; }

// Glob match: '*' any run (also empty), '?' exactly one character. `fold`: ASCII
// case-insensitive. Linear backtracking to the last '*' (no exponential blow-up).
bool glob_match(const std::string& pat, const std::string& s, bool fold) {
  size_t p = 0, i = 0, star = std::string::npos, resume = 0;
  auto eq = [fold](char a, char b) { return fold ? upper(a) == upper(b) : a == b; };
  while (i < s.size()) {
    if (p < pat.size() && (pat[p] == '?' || (pat[p] != '*' && eq(pat[p], s[i])))) {
      ++p;
      ++i;
    } else if (p < pat.size() && pat[p] == '*') {
      star = p++;
      resume = i;
    } else if (star != std::string::npos) {
      p = star + 1;
      i = ++resume;
    } else {
      return false;
    }
  }
  while (p < pat.size() && pat[p] == '*') ++p;
  return p == pat.size();
}

bool literal_match(const std::string& pat, const std::string& s, bool fold) {
  if (pat.size() != s.size()) return false;
  for (size_t i = 0; i < s.size(); ++i)
    if (fold ? upper(pat[i]) != upper(s[i]) : pat[i] != s[i]) return false;
  return true;
}

struct Pattern {
  std::string text;
  bool glob = false;  // unquoted and containing '*' or '?'
  bool matches(const std::string& s, bool fold) const {
    return glob ? glob_match(text, s, fold) : literal_match(text, s, fold);
  }
};

// Every keyword and alias: none of them is ever taken as a value (quote it instead).
const char* const kKeywords[] = {
    "all",   "none",    "protein", "nucleic",  "water",     "hetero", "hydrogen", "backbone",
    "sidechain", "ions", "ligand", "chain",    "resname",   "resn",   "resid",    "resi",
    "index", "serial",  "element", "name",     "not",       "and",    "or",       "within",
    "of",    "same",    "residue", "as",       "to",        "beta",   "occupancy", "x",
    "y",     "z",       "radius"};
bool is_keyword(const Token& t) {
  if (t.kind != Token::Word) return false;
  for (const char* k : kKeywords)
    if (t.lower == k) return true;
  return false;
}

// Words of other selection languages, with what to write here instead.
std::string unknown_word_hint(const std::string& lower) {
  static const std::pair<const char*, const char*> kHints[] = {
      {"b", "beta"},          {"q", "occupancy"},        {"elem", "element"},
      {"e.", "element"},      {"symbol", "element"},     {"resn.", "resname"},
      {"resi.", "resid"},     {"resnum", "resid"},       {"resv", "resid"},
      {"n.", "name"},         {"c.", "chain"},           {"segid", "chain"},
      {"around", "within D of SEL"}, {"near_to", "within D of SEL"}, {"byres", "same residue as SEL"},
      {"bychain", "same chain as SEL"}, {"polymer", "protein or nucleic"}, {"solvent", "water"},
      {"waters", "water"},    {"het", "hetero"},         {"hetatm", "hetero"},
      {"hydro", "hydrogen"},  {"h.", "hydrogen"},        {"bb.", "backbone"},
      {"sc.", "sidechain"},   {"ion", "ions"},           {"inorganic", "ions"},
      {"organic", "ligand"},  {"ligands", "ligand"},     {"nucleic_acid", "nucleic"},
      {"everything", "all"},  {"true", "all"},           {"false", "none"},
      {"xor", "(A and not B) or (B and not A)"}, {"occ", "occupancy"}, {"vdw", "radius"}};
  for (const auto& h : kHints)
    if (lower == h.first) return std::string(" (write '") + h.second + "')";
  return "";
}

enum class Field { Beta, Occupancy, X, Y, Z, ResId, Index, Serial, Radius };

bool field_of(const std::string& lower, Field& f) {
  static const std::pair<const char*, Field> kFields[] = {
      {"beta", Field::Beta}, {"occupancy", Field::Occupancy}, {"x", Field::X},
      {"y", Field::Y},       {"z", Field::Z},                 {"resid", Field::ResId},
      {"resi", Field::ResId}, {"index", Field::Index},        {"serial", Field::Serial},
      {"radius", Field::Radius}};
  for (const auto& p : kFields)
    if (lower == p.first) {
      f = p.second;
      return true;
    }
  return false;
}

struct Node {
  enum Op {
    Flag, All, None, Backbone, Sidechain, Ions, Ligand, Chain, ResName, Name, ResId, Index,
    Serial, Element, Compare, Within, SameResidue, SameChain, Not, And, Or
  };
  Op op = All;
  uint8_t flag = 0;
  std::vector<Pattern> patterns;                        // chain (as is), resname/name (upper)
  std::vector<std::pair<long long, long long>> ranges;  // resid, index, serial
  std::vector<int> elements;
  Field field = Field::Beta;  // Compare
  CmpOp cmp = CmpOp::Eq;
  double number = 0;          // Compare: the right-hand side; Within: the distance
  std::unique_ptr<Node> a;                   // operand of Not, Within, Same*
  std::vector<std::unique_ptr<Node>> terms;  // And/Or: "x or y or z" is one node (depth 1, not 3)
};
using NodePtr = std::unique_ptr<Node>;

class Parser {
 public:
  explicit Parser(const std::string& expr)
      : expr_(expr), tokens_(selection_detail::tokenize_selection(expr, kMaxTokens)) {}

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
    selection_detail::throw_selection_error(expr_, msg, t.column);
  }

  const Token& tok() const { return tokens_[pos_]; }
  bool at_word(const char* lower) const { return tok().kind == Token::Word && tok().lower == lower; }
  bool at_and() const { return tok().kind == Token::And || at_word("and"); }
  bool at_or() const { return tok().kind == Token::Or || at_word("or"); }
  bool at_not() const { return tok().kind == Token::Not || at_word("not"); }
  static std::string found(const Token& t) {
    return t.kind == Token::End ? std::string() : ", found '" + t.text + "'";
  }

  // `term (OP term)*` as one n-ary node: the tree's depth grows only with parentheses
  // and the prefix operators (bounded by kMaxDepth), never with the length of a chain.
  template <typename At, typename Term>
  NodePtr chain(Node::Op op, At at, const Token* after, Term term) {
    NodePtr first = term(after);
    if (!(this->*at)()) return first;
    auto n = std::make_unique<Node>();
    n->op = op;
    n->terms.push_back(std::move(first));
    while ((this->*at)()) {
      const Token& t = tok();
      ++pos_;
      n->terms.push_back(term(&t));
    }
    return n;
  }

  NodePtr parse_or(const Token* after) {
    return chain(Node::Or, &Parser::at_or, after, [this](const Token* a) { return parse_and(a); });
  }

  NodePtr parse_and(const Token* after) {
    return chain(Node::And, &Parser::at_and, after, [this](const Token* a) { return parse_unary(a); });
  }

  // not X | within D of X | same residue as X | same chain as X | primary. The prefix
  // operators take one unary operand, so "within 5 of A and B" is "(within 5 of A) and B".
  NodePtr parse_unary(const Token* after) {
    if (++depth_ > kMaxDepth) error("expression nested too deeply", tok());
    NodePtr n;
    if (at_not()) {
      const Token& op = tok();
      ++pos_;
      n = std::make_unique<Node>();
      n->op = Node::Not;
      n->a = parse_unary(&op);
    } else if (at_word("within")) {
      const Token& kw = tok();
      ++pos_;
      const Token& d = tok();
      double dist = 0;
      const NumberParse r = d.kind == Token::Word ? selection_detail::parse_number(d.value, dist)
                                                  : NumberParse::Malformed;
      if (r == NumberParse::Malformed)
        error("expected a distance in Angstrom after '" + kw.text + "'" + found(d), d);
      if (r == NumberParse::OutOfRange || dist < 0)
        error("the distance of 'within' must be a finite number >= 0, found '" + d.text + "'", d);
      ++pos_;
      if (!at_word("of")) error("expected 'of' after '" + kw.text + " " + d.text + "'" + found(tok()), tok());
      const Token& of = tok();
      ++pos_;
      n = std::make_unique<Node>();
      n->op = Node::Within;
      n->number = dist;
      n->a = parse_unary(&of);
    } else if (at_word("same")) {
      const Token& kw = tok();
      ++pos_;
      const Token& what = tok();
      if (!at_word("residue") && !at_word("chain"))
        error("expected 'residue' or 'chain' after '" + kw.text + "'" + found(what), what);
      ++pos_;
      if (!at_word("as"))
        error("expected 'as' after '" + kw.text + " " + what.text + "'" + found(tok()), tok());
      const Token& as = tok();
      ++pos_;
      n = std::make_unique<Node>();
      n->op = what.lower == "residue" ? Node::SameResidue : Node::SameChain;
      n->a = parse_unary(&as);
    } else {
      n = parse_primary(after);
    }
    --depth_;
    return n;
  }

  NodePtr parse_primary(const Token* after) {
    const Token& t = tok();
    const std::string where = after ? " after '" + after->text + "'" : "";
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
    if (t.kind == Token::Cmp)
      error("expected a term" + where + ", found '" + t.text +
                "' (a comparison needs a numeric field on its left, e.g. 'beta > 50')",
            t);
    if (t.kind == Token::Quoted)
      error("expected a term" + where + ", found the quoted value '" + t.text +
                "' (quoted values follow chain, resname, name or element)",
            t);
    if (t.kind != Token::Word || t.lower == "and" || t.lower == "or")
      error("expected a term" + where + ", found '" + t.text + "'", t);
    ++pos_;
    auto n = std::make_unique<Node>();
    const std::string& k = t.lower;
    Field field;
    if (k == "all") n->op = Node::All;
    else if (k == "none") n->op = Node::None;
    else if (k == "backbone") n->op = Node::Backbone;
    else if (k == "sidechain") n->op = Node::Sidechain;
    else if (k == "ions") n->op = Node::Ions;
    else if (k == "ligand") n->op = Node::Ligand;
    else if (k == "protein") set_flag(*n, ATOM_PROTEIN);
    else if (k == "nucleic") set_flag(*n, ATOM_NUCLEIC);
    else if (k == "water") set_flag(*n, ATOM_WATER);
    else if (k == "hetero") set_flag(*n, ATOM_HETERO);
    else if (k == "hydrogen") set_flag(*n, ATOM_HYDROGEN);
    else if (k == "chain" || k == "resname" || k == "resn" || k == "name")
      parse_names(*n, t);
    else if (k == "element")
      parse_elements(*n, t);
    else if (field_of(k, field)) {
      const bool has_list = k == "resid" || k == "resi" || k == "index" || k == "serial";
      if (tok().kind == Token::Cmp || !has_list) parse_comparison(*n, t, field);
      else parse_ranges(*n, t);
    } else if (k == "of" || k == "to" || k == "as" || k == "residue")
      error("'" + t.text + "' is only used in " +
                (k == "of" ? std::string("'within D of SEL'")
                 : k == "to" ? std::string("ranges such as 'resid 10 to 20'")
                             : std::string("'same residue as SEL'")),
            t);
    else
      error("unknown keyword '" + t.text + "'" + unknown_word_hint(k), t);
    return n;
  }

  static void set_flag(Node& n, uint8_t f) {
    n.op = Node::Flag;
    n.flag = f;
  }

  // A value of a value list: an unquoted non-keyword word or a quoted value. The
  // one-letter fields x, y, z are also chain and atom names (`chain X`, `chain Z`): they
  // are values unless a comparison follows (`chain A x > 5` ends the list at x).
  bool at_value() const {
    const Token& t = tok();
    if (t.kind == Token::Quoted) return true;
    if (t.kind != Token::Word) return false;
    if (!is_keyword(t)) return true;
    const bool axis = t.lower == "x" || t.lower == "y" || t.lower == "z";
    return axis && pos_ + 1 < tokens_.size() && tokens_[pos_ + 1].kind != Token::Cmp;
  }

  // After a value list (empty or not): a comparison operator or a keyword in place of
  // the first value get their own message; otherwise `what` is expected.
  void check_list_end(const Token& key, size_t count, const std::string& what) const {
    const Token& t = tok();
    if (t.kind == Token::Cmp)
      error("the comparison '" + t.text + "' does not apply to '" + key.text +
                "' (only to beta, occupancy, x, y, z, resid, index, serial, radius)",
            t);
    if (count > 0) return;
    if (is_keyword(t) && t.lower != "and" && t.lower != "or" && t.lower != "not")
      error("expected " + what + " after '" + key.text + "', found the keyword '" + t.text +
                "' (quote a value spelled like a keyword: \"" + t.text + "\")",
            t);
    error("expected " + what + " after '" + key.text + "'", t);
  }

  void parse_names(Node& n, const Token& key) {
    const std::string& k = key.lower;
    const bool is_chain = k == "chain";
    n.op = is_chain ? Node::Chain : k == "name" ? Node::Name : Node::ResName;
    while (at_value()) {
      const Token& v = tokens_[pos_++];
      Pattern p;
      if (v.kind == Token::Quoted) {
        p.text = v.value;  // literal: '*' and '?' match themselves
      } else {
        const size_t plus = v.value.find('+');
        if (plus != std::string::npos && v.value.find_first_not_of('+', plus) != std::string::npos)
          error("'+' inside the value '" + v.text +
                    "' (PyMOL '+' lists are not supported; separate values with spaces, or quote a "
                    "value that contains '+')",
                v);
        p.text = v.value;
        p.glob = p.text.find_first_of("*?") != std::string::npos;
      }
      if (!is_chain) p.text = ascii_upper(p.text);
      n.patterns.push_back(std::move(p));
    }
    check_list_end(key, n.patterns.size(),
                   is_chain ? "chain names" : k == "name" ? "atom names" : "residue names");
  }

  void parse_elements(Node& n, const Token& key) {
    n.op = Node::Element;
    while (at_value()) {
      const Token& v = tokens_[pos_++];
      const int z = element_from_symbol(v.value);
      if (z == 0 && ascii_upper(v.value) != "X") error("unknown element '" + v.value + "'", v);
      n.elements.push_back(z);
    }
    check_list_end(key, n.elements.size(), "element symbols");
  }

  // resid / index / serial: numbers, "A-B" ranges and "A to B" ranges, inclusive.
  void parse_ranges(Node& n, const Token& key) {
    const std::string& k = key.lower;
    const bool resid = k == "resid" || k == "resi";
    n.op = resid ? Node::ResId : k == "index" ? Node::Index : Node::Serial;
    const char* what = resid ? "residue numbers or ranges" : k == "index" ? "atom indices or ranges"
                                                                        : "serial numbers or ranges";
    if (at_word("to")) error("expected a number before '" + tok().text + "'", tok());
    while (tok().kind == Token::Word && !is_keyword(tok())) {
      const Token& v = tokens_[pos_++];
      bool single = false;
      std::pair<long long, long long> r = parse_range(v, resid, n.op == Node::Serial, single);
      if (at_word("to")) {
        const Token& to = tokens_[pos_++];
        if (!single) error("'" + to.text + "' must follow a single number, not the range '" + v.text + "'", to);
        const Token& e = tok();
        if (e.kind != Token::Word || is_keyword(e))
          error("expected a number after '" + to.text + "'" + found(e), e);
        ++pos_;
        bool single_end = false;
        const auto r2 = parse_range(e, resid, n.op == Node::Serial, single_end);
        if (!single_end) error("expected a number after '" + to.text + "', found the range '" + e.text + "'", e);
        r.second = r2.first;
        if (r.second < r.first)
          error("empty range '" + v.text + " to " + e.text + "' (the end is below the start)", v);
      }
      n.ranges.push_back(r);
    }
    check_list_end(key, n.ranges.size(), what);
  }

  // "12", "-3", "10-20", "-5--2" (negative numbers only for resid).
  std::pair<long long, long long> parse_range(const Token& t, bool allow_negative, bool serial,
                                              bool& single) const {
    const std::string& s = t.value;
    const char* what = allow_negative ? "residue number or range" : serial ? "serial number or range"
                                                                       : "atom index or range";
    size_t i = 0;
    auto number = [&](long long& out) {
      size_t b = i;
      if (allow_negative && i < s.size() && s[i] == '-') ++i;
      size_t digits = i;
      while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
      if (i == digits || i - digits > 12) return false;
      out = std::stoll(s.substr(b, i - b));
      return true;
    };
    long long lo = 0, hi = 0;
    bool ok = number(lo);
    hi = lo;
    single = ok && i == s.size();
    if (ok && i < s.size()) {
      ok = s[i] == '-';
      ++i;
      ok = ok && number(hi) && i == s.size();
    }
    if (!ok)
      error(std::string("malformed ") + what + " '" + s + "'" +
                (s.find('+') != std::string::npos
                     ? " (PyMOL '+' lists are not supported; separate values with spaces)"
                     : ""),
            t);
    if (hi < lo) error("empty range '" + s + "' (the end is below the start)", t);
    return {lo, hi};
  }

  void parse_comparison(Node& n, const Token& key, Field field) {
    const Token& op = tok();
    if (op.kind != Token::Cmp)
      error("expected a comparison operator (< <= > >= == !=) after '" + key.text + "'" + found(op), op);
    ++pos_;
    const Token& v = tok();
    double x = 0;
    const NumberParse r = v.kind == Token::Word ? selection_detail::parse_number(v.value, x)
                                                : NumberParse::Malformed;
    if (r == NumberParse::Malformed) error("expected a number after '" + op.text + "'" + found(v), v);
    if (r == NumberParse::OutOfRange) error("the number '" + v.text + "' is out of range", v);
    ++pos_;
    n.op = Node::Compare;
    n.field = field;
    n.cmp = op.cmp;
    n.number = x;
  }

  static constexpr int kMaxDepth = 500;
  static constexpr size_t kMaxTokens = 20000;
  const std::string& expr_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  int depth_ = 0;
};

// ---------------------------------------------------------------- evaluation

bool in_ranges(long long v, const std::vector<std::pair<long long, long long>>& r) {
  for (const auto& p : r)
    if (v >= p.first && v <= p.second) return true;
  return false;
}

const Residue* residue_of(const Structure& s, size_t i) {
  if (i >= s.residue.size() || s.residue[i] >= s.residues.size()) return nullptr;
  return &s.residues[s.residue[i]];
}

bool name_in(const std::string& name, std::initializer_list<const char*> upper_names) {
  for (const char* u : upper_names)
    if (literal_match(u, name, true)) return true;
  return false;
}

// Elements of `ions` (docs/selection-language.md): alkali and alkaline-earth metals,
// Al Ga In Tl, the 3d metals Cr-Zn, Mo W Ru Rh Pd Ag Pt Au Cd Hg Pb, the lanthanides
// and the halides F Cl Br I.
const std::array<bool, 256>& ion_elements() {
  static const std::array<bool, 256> table = [] {
    std::array<bool, 256> t{};
    for (const char* sym : {"Li", "Na", "K",  "Rb", "Cs", "Be", "Mg", "Ca", "Sr", "Ba", "Al", "Ga",
                            "In", "Tl", "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Mo", "W",  "Ru",
                            "Rh", "Pd", "Ag", "Pt", "Au", "Cd", "Hg", "Pb", "La", "Ce", "Pr", "Nd",
                            "Pm", "Sm", "Eu", "Gd", "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "F",
                            "Cl", "Br", "I"})
      t[size_t(element_from_symbol(sym))] = true;
    t[0] = false;
    return t;
  }();
  return table;
}

struct CellKey {
  long long x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator<(const CellKey& o) const {
    return x != o.x ? x < o.x : y != o.y ? y < o.y : z < o.z;
  }
};

uint64_t mix(uint64_t h) {
  h ^= h >> 31;
  h *= 0x7FB5D329728EA185ull;
  h ^= h >> 27;
  h *= 0x81DADEF4BC2DD44Dull;
  return h ^ (h >> 33);
}
uint64_t cell_hash(const CellKey& k) {
  return mix(uint64_t(k.x) * 0x9E3779B97F4A7C15ull ^ mix(uint64_t(k.y) + 0xC2B2AE3D27D4EB4Full) ^
             mix(uint64_t(k.z) * 0x165667B19E3779F9ull + 1));
}

bool finite(const Vec3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

double dist2(const Vec3d& a, const Vec3d& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// Atoms within `d` (distance <= d) of an atom of `sel`, plus `sel` itself. Atoms with
// non-finite coordinates are within nothing.
//
// The selected atoms go into a spatial hash: cells a little larger than 2d, only occupied
// cells stored (an open-addressing table over the atoms sorted by cell), so memory is O(N)
// whatever d and the coordinates are. Every other atom looks into the 2x2x2 cells on the
// side of the half-cell it lies in, which hold every point within d of it, and stops at the
// first hit. When d covers the whole bounding box every finite atom is within d of any
// selected one, which is answered without a grid.
std::vector<uint8_t> within(const Structure& s, std::vector<uint8_t> m, double d) {
  const size_t n = s.atom_count();
  std::vector<uint32_t> src;
  Bounds3d box;
  for (size_t i = 0; i < n; ++i) {
    if (!finite(s.position[i])) continue;
    box.add(s.position[i]);
    if (m[i]) src.push_back(uint32_t(i));
  }
  if (src.empty()) return m;
  const double d2 = d * d;
  // Any two atoms of the box are at most its diagonal apart (with the same rounding as
  // dist2: |fl(p-q)| <= fl(hi-lo) per axis), so this agrees exactly with the pair test.
  if (dist2(box.hi, box.lo) <= d2) {
    for (size_t i = 0; i < n; ++i)
      if (finite(s.position[i])) m[i] = 1;
    return m;
  }
  const Vec3d ext = box.extent();
  double span = std::max({ext.x, ext.y, ext.z});
  if (!std::isfinite(span)) span = DBL_MAX;
  // A little more than 2d, so that rounding in the cell coordinates never hides a
  // neighbour; at least 1e-12 of the span so that cell indices stay below 2^41.
  double cell = std::max({2 * d * (1 + 1e-6) + span * 1e-12, 1e-9});
  if (!std::isfinite(cell)) cell = DBL_MAX;
  // Cell index along one axis and which neighbours to visit: the lower one (-1..0) in the
  // lower half of the cell, the upper one (0..1) in the upper half, both when clamped
  // (only for spans near DBL_MAX: then one big cell, still exact).
  struct Axis {
    long long c;
    int from, to;
  };
  auto axis = [&](double v, double lo) {
    const double t = (v - lo) / cell;
    const double f = std::floor(t);
    if (!(f >= 0) || f > 4e15) return Axis{!(f >= 0) ? 0 : 4000000000000000LL, -1, 1};
    return t - f < 0.5 ? Axis{(long long)f, -1, 0} : Axis{(long long)f, 0, 1};
  };
  std::vector<std::pair<CellKey, uint32_t>> keyed;
  keyed.reserve(src.size());
  for (uint32_t i : src) {
    const Vec3d& p = s.position[i];
    keyed.push_back({CellKey{axis(p.x, box.lo.x).c, axis(p.y, box.lo.y).c, axis(p.z, box.lo.z).c}, i});
  }
  // Sorted by cell, then by position: atoms at the same place are stored once, so that
  // clumps of coincident atoms (broken files) do not multiply the work.
  auto at = [&](uint32_t i) { return std::array<double, 3>{s.position[i].x, s.position[i].y, s.position[i].z}; };
  std::sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && at(a.second) < at(b.second));
  });
  keyed.erase(std::unique(keyed.begin(), keyed.end(),
                          [&](const auto& a, const auto& b) { return a.first == b.first && at(a.second) == at(b.second); }),
              keyed.end());
  std::vector<Vec3d> pos(keyed.size());
  for (size_t k = 0; k < keyed.size(); ++k) pos[k] = s.position[keyed[k].second];
  struct Slot {
    CellKey key{0, 0, 0};
    uint32_t start = 0, count = 0;  // count 0: empty slot
  };
  size_t cap = 16;
  while (cap < 2 * keyed.size()) cap *= 2;
  const size_t mask = cap - 1;
  std::vector<Slot> table(cap);
  for (size_t k = 0; k < keyed.size();) {
    size_t e = k;
    while (e < keyed.size() && keyed[e].first == keyed[k].first) ++e;
    size_t h = size_t(cell_hash(keyed[k].first)) & mask;
    while (table[h].count) h = (h + 1) & mask;
    table[h] = Slot{keyed[k].first, uint32_t(k), uint32_t(e - k)};
    k = e;
  }
  auto find = [&](const CellKey& key) -> const Slot* {
    for (size_t h = size_t(cell_hash(key)) & mask; table[h].count; h = (h + 1) & mask)
      if (table[h].key == key) return &table[h];
    return nullptr;
  };
  for (size_t i = 0; i < n; ++i) {
    if (m[i] || !finite(s.position[i])) continue;
    const Vec3d& p = s.position[i];
    const Axis ax = axis(p.x, box.lo.x), ay = axis(p.y, box.lo.y), az = axis(p.z, box.lo.z);
    bool hit = false;
    for (int dx = ax.from; dx <= ax.to && !hit; ++dx)
      for (int dy = ay.from; dy <= ay.to && !hit; ++dy)
        for (int dz = az.from; dz <= az.to && !hit; ++dz) {
          const Slot* c = find(CellKey{ax.c + dx, ay.c + dy, az.c + dz});
          if (!c) continue;
          for (uint32_t k = c->start; k < c->start + c->count; ++k)
            if (dist2(p, pos[k]) <= d2) {
              hit = true;
              break;
            }
        }
    m[i] = hit;
  }
  return m;
}

template <typename T>
bool compare(T a, CmpOp op, T b) {
  if (std::isnan(double(a))) return false;  // NaN satisfies no comparison, not even !=
  switch (op) {
    case CmpOp::Lt: return a < b;
    case CmpOp::Le: return a <= b;
    case CmpOp::Gt: return a > b;
    case CmpOp::Ge: return a >= b;
    case CmpOp::Eq: return a == b;
    case CmpOp::Ne: return a != b;
  }
  return false;
}

// The number compared with a float field, rounded to float as the field was (so that
// 'occupancy == 0.3' finds 0.3); beyond the float range it is +-inf.
float as_float(double v) {
  if (v > double(FLT_MAX)) return HUGE_VALF;
  if (v < -double(FLT_MAX)) return -HUGE_VALF;
  return float(v);
}

std::vector<uint8_t> evaluate(const Node& n, const Structure& s) {
  const size_t count = s.atom_count();
  auto flag = [&](size_t i) { return i < s.flags.size() ? s.flags[i] : uint8_t(0); };
  auto name_is_any = [&](size_t i, std::initializer_list<const char*> names) {
    return i < s.atom_name.size() && name_in(s.atom_name[i], names);
  };
  auto is_backbone = [&](size_t i) {
    return (flag(i) & ATOM_PROTEIN) && name_is_any(i, {"N", "CA", "C", "O"});
  };
  switch (n.op) {
    case Node::Not: {
      std::vector<uint8_t> m = evaluate(*n.a, s);
      for (auto& v : m) v = !v;
      return m;
    }
    case Node::And:
    case Node::Or: {
      std::vector<uint8_t> m = evaluate(*n.terms[0], s);
      for (size_t k = 1; k < n.terms.size(); ++k) {
        const std::vector<uint8_t> r = evaluate(*n.terms[k], s);
        for (size_t i = 0; i < count; ++i) m[i] = n.op == Node::And ? (m[i] && r[i]) : (m[i] || r[i]);
      }
      return m;
    }
    case Node::Within: return within(s, evaluate(*n.a, s), n.number);
    case Node::SameResidue:
    case Node::SameChain: {
      std::vector<uint8_t> m = evaluate(*n.a, s);
      const bool by_chain = n.op == Node::SameChain;
      std::vector<uint8_t> mark(by_chain ? s.chains.size() : s.residues.size(), 0);
      auto group = [&](size_t i) -> long long {
        if (i >= s.residue.size() || s.residue[i] >= s.residues.size()) return -1;
        if (!by_chain) return s.residue[i];
        const int c = s.residues[s.residue[i]].chain;
        return c >= 0 && size_t(c) < s.chains.size() ? c : -1;
      };
      for (size_t i = 0; i < count; ++i)
        if (m[i]) {
          const long long g = group(i);
          if (g >= 0) mark[size_t(g)] = 1;
        }
      for (size_t i = 0; i < count; ++i) {
        const long long g = group(i);
        if (g >= 0 && mark[size_t(g)]) m[i] = 1;
      }
      return m;
    }
    default: break;
  }
  std::vector<uint8_t> m(count, 0);
  switch (n.op) {
    case Node::All: std::fill(m.begin(), m.end(), 1); break;
    case Node::None: break;
    case Node::Flag:
      for (size_t i = 0; i < count; ++i) m[i] = (flag(i) & n.flag) != 0;
      break;
    case Node::Backbone:
      for (size_t i = 0; i < count; ++i) m[i] = is_backbone(i);
      break;
    case Node::Sidechain:
      for (size_t i = 0; i < count; ++i)
        m[i] = (flag(i) & ATOM_PROTEIN) && i < s.atom_name.size() && !is_backbone(i) &&
               !name_is_any(i, {"OXT", "OT1", "OT2", "H", "HN", "H1", "H2", "H3", "HT1", "HT2",
                                "HT3", "HA", "HA2", "HA3"});
      break;
    case Node::Ions:
    case Node::Ligand: {
      const auto& ions = ion_elements();
      for (size_t i = 0; i < count; ++i) {
        const uint8_t f = flag(i);
        const Residue* r = residue_of(s, i);
        const bool ion = (f & ATOM_HETERO) && !(f & ATOM_WATER) && r && r->atom_count == 1 &&
                         i < s.element.size() && ions[s.element[i]];
        m[i] = n.op == Node::Ions
                   ? ion
                   : (f & ATOM_HETERO) && !(f & (ATOM_WATER | ATOM_PROTEIN | ATOM_NUCLEIC)) && !ion;
      }
      break;
    }
    case Node::Chain:
      for (size_t i = 0; i < count; ++i) {
        const Residue* r = residue_of(s, i);
        if (!r || r->chain < 0 || size_t(r->chain) >= s.chains.size()) continue;
        for (const Pattern& p : n.patterns)
          if (p.matches(s.chains[size_t(r->chain)].name, false)) m[i] = 1;
      }
      break;
    case Node::ResName:
      for (size_t i = 0; i < count; ++i)
        if (const Residue* r = residue_of(s, i))
          for (const Pattern& p : n.patterns)
            if (p.matches(r->name, true)) m[i] = 1;
      break;
    case Node::Name:
      for (size_t i = 0; i < count && i < s.atom_name.size(); ++i)
        for (const Pattern& p : n.patterns)
          if (p.matches(s.atom_name[i], true)) m[i] = 1;
      break;
    case Node::ResId:
      for (size_t i = 0; i < count; ++i)
        if (const Residue* r = residue_of(s, i)) m[i] = in_ranges(r->seq_num, n.ranges);
      break;
    case Node::Index:
      for (const auto& p : n.ranges)
        for (long long i = std::max(0LL, p.first); i <= p.second && size_t(i) < count; ++i) m[size_t(i)] = 1;
      break;
    case Node::Serial:
      for (size_t i = 0; i < count && i < s.serial.size(); ++i) m[i] = in_ranges(s.serial[i], n.ranges);
      break;
    case Node::Element:
      for (size_t i = 0; i < count && i < s.element.size(); ++i)
        for (int z : n.elements)
          if (s.element[i] == z) m[i] = 1;
      break;
    case Node::Compare: {
      const float f = as_float(n.number);
      for (size_t i = 0; i < count; ++i) {
        bool v = false;
        switch (n.field) {
          case Field::Beta: v = i < s.b_factor.size() && compare(s.b_factor[i], n.cmp, f); break;
          case Field::Occupancy: v = i < s.occupancy.size() && compare(s.occupancy[i], n.cmp, f); break;
          case Field::Radius: v = i < s.vdw_radius_A.size() && compare(s.vdw_radius_A[i], n.cmp, f); break;
          case Field::X: v = compare(s.position[i].x, n.cmp, n.number); break;
          case Field::Y: v = compare(s.position[i].y, n.cmp, n.number); break;
          case Field::Z: v = compare(s.position[i].z, n.cmp, n.number); break;
          case Field::ResId: {
            const Residue* r = residue_of(s, i);
            v = r && compare(double(r->seq_num), n.cmp, n.number);
            break;
          }
          case Field::Index: v = compare(double(i), n.cmp, n.number); break;
          case Field::Serial: v = i < s.serial.size() && compare(double(s.serial[i]), n.cmp, n.number); break;
        }
        m[i] = v;
      }
      break;
    }
    default: break;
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
