// Strict reading of JSON documents written by users: every value is a Node that knows
// its JSON path ("$.representations[1].color"), typed getters that throw InputError
// "file: $.path: expected ..., got ...", key checks with a "did you mean" by edit
// distance, and parsing that reports line:column and rejects duplicate keys.
// Internal to ocular_common (nlohmann_json is its private dependency): include it from
// .cpp files only.
#pragma once
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/color.h"
#include "common/base/error.h"
#include "common/base/text.h"
#include "common/base/vec3.h"

namespace ocular::strict_json {

using Json = nlohmann::ordered_json;

// ---- messages --------------------------------------------------------------------

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions),
// case-insensitive.
size_t edit_distance(const std::string& a_in, const std::string& b_in);

bool is_prefix_ci(const std::string& p, const std::string& s);

// The nearest candidate when it is close enough to be a plausible typo, else "".
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

std::string quoted_list(const std::vector<std::string>& names);

// Nesting depth a document may have (deeper input is refused while parsing, before any
// recursive code sees it), and how much of a key or string a message echoes.
constexpr size_t kMaxDepth = 64;
constexpr size_t kMaxEchoedKey = 40;


// `text` as a JSON string literal (invalid UTF-8 replaced, never thrown on).
std::string quote(const std::string& text);

// A value as the user wrote it, shortened; containers by their size only (no recursion).
std::string describe(const Json& v);

std::string format_number(double v);

// ---- a node: a JSON value with its path ------------------------------------------

struct Node {
  const Json& j;
  std::string path;  // "$.representations[1].color"
  const std::string& file;

  [[noreturn]] void fail(const std::string& msg) const { throw InputError(file + ": " + path + ": " + msg); }
  std::string where() const { return file + ": " + path; }
};

std::string key_path(const std::string& parent, const std::string& key);

void expect_object(const Node& n);

// Checks that `n` is an object whose keys are all in `known`.
void check_keys(const Node& n, const std::vector<std::string>& known);

std::optional<Node> opt(const Node& n, const std::string& key);

Node required(const Node& n, const std::string& key);

Node element(const Node& n, size_t i);

void expect_array(const Node& n);

double get_number(const Node& n);

double get_at_least(const Node& n, double lo);

double get_positive(const Node& n);

// A finite number in [lo, hi] ((lo, hi] with open_low); the message gives the range and `unit`.
double get_in_range(const Node& n, double lo, double hi, const std::string& unit = "", bool open_low = false);

// An integer in [lo, hi]; a float with an integral value (800.0) is accepted.
int64_t get_integer(const Node& n, int64_t lo, int64_t hi);

uint64_t get_uint64(const Node& n);

bool get_bool(const Node& n);

std::string get_string(const Node& n);

std::string get_nonempty_string(const Node& n);

Vec3d get_vec3(const Node& n);

// A nonzero vector of 3 finite numbers: as written, or normalized where its length
// would overflow or underflow (any magnitude up to DBL_MAX is a direction).
Vec3d get_direction(const Node& n);

Rgb get_color(const Node& n);

// One of `names` (exact match); `what` names the kind in the message.
size_t get_choice(const Node& n, const std::vector<std::string>& names, const std::string& what);

// Parses JSON, turning nlohmann's byte offset into line:column and rejecting duplicate
// keys (which nlohmann would silently resolve to the last one).
Json parse_text(const std::string& text, const std::string& file);

}  // namespace ocular::strict_json
