#include "common/scene/strict_json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>

namespace ocular::strict_json {

size_t edit_distance(const std::string& a_in, const std::string& b_in) {
  std::string a = a_in, b = b_in;
  for (auto* s : {&a, &b})
    for (char& c : *s) c = char(std::tolower(static_cast<unsigned char>(c)));
  // Three rows (the transposition looks two back): O(|b|) memory, whatever |a| is.
  std::vector<size_t> prev2(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) cur[j] = std::min(cur[j], prev2[j - 2] + 1);
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

bool is_prefix_ci(const std::string& p, const std::string& s) {
  if (p.size() < 2 || p.size() > s.size()) return false;
  for (size_t i = 0; i < p.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(p[i])) != std::tolower(static_cast<unsigned char>(s[i])))
      return false;
  return true;
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& c : candidates) {
    // A word much longer than every candidate is no typo of one (and its distance would
    // cost |word| x |candidate| to compute): only prefixes of it are considered.
    if (word.size() > 2 * c.size() + 8) {
      if (is_prefix_ci(c, word) && c.size() >= 4 && best.empty()) best = c;
      continue;
    }
    size_t d = edit_distance(word, c);
    if (d > std::max<size_t>(2, c.size() / 3) && !is_prefix_ci(word, c) && !is_prefix_ci(c, word)) continue;
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "\"" : ", \"") + n + "\"";
  return s;
}

std::string quote(const std::string& text) {
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string describe(const Json& v) {
  // Never dump a container: its depth and size are the input's, and dump() recurses.
  if (v.is_structured()) {
    // A few scalars are shown as written ([1,2]); anything nested or long by its size.
    bool flat = v.size() <= 16;
    for (const Json& e : v) flat = flat && !(e.is_structured() && !e.empty());
    if (flat) return shorten(v.dump(-1, ' ', false, Json::error_handler_t::replace), 40);
    const std::string n = std::to_string(v.size());
    if (v.is_object()) return "an object of " + n + (v.size() == 1 ? " key" : " keys");
    return "an array of " + n + (v.size() == 1 ? " value" : " values");
  }
  if (v.is_string()) return quote(shorten(v.get_ref<const std::string&>(), 37));
  return shorten(v.dump(), 40);
}

std::string format_number(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return Json(v).dump();
}

std::string key_path(const std::string& parent, const std::string& key) {
  bool ident = !key.empty() && !std::isdigit(static_cast<unsigned char>(key[0]));
  for (char c : key) ident = ident && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  return ident && key.size() <= kMaxEchoedKey ? parent + "." + key
                                              : parent + "[" + quote(shorten(key, kMaxEchoedKey)) + "]";
}

void expect_object(const Node& n) {
  if (!n.j.is_object()) n.fail("expected an object, got " + describe(n.j));
}

void check_keys(const Node& n, const std::vector<std::string>& known) {
  expect_object(n);
  for (const auto& item : n.j.items()) {
    if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
    Node bad{item.value(), key_path(n.path, item.key()), n.file};
    std::string guess = nearest(item.key(), known);
    if (!guess.empty()) bad.fail("unknown key (did you mean \"" + guess + "\"?)");
    bad.fail("unknown key (known keys: " + quoted_list(known) + ")");
  }
}

std::optional<Node> opt(const Node& n, const std::string& key) {
  auto it = n.j.find(key);
  if (it == n.j.end()) return std::nullopt;
  return Node{*it, key_path(n.path, key), n.file};
}

Node required(const Node& n, const std::string& key) {
  auto c = opt(n, key);
  if (!c) n.fail("missing required key \"" + key + "\"");
  return *c;
}

Node element(const Node& n, size_t i) {
  return Node{n.j[i], n.path + "[" + std::to_string(i) + "]", n.file};
}

void expect_array(const Node& n) {
  if (!n.j.is_array()) n.fail("expected an array, got " + describe(n.j));
}

double get_number(const Node& n) {
  if (!n.j.is_number()) n.fail("expected a number, got " + describe(n.j));
  double v = n.j.get<double>();
  if (!std::isfinite(v)) n.fail("expected a finite number, got " + describe(n.j));
  return v;
}

double get_at_least(const Node& n, double lo) {
  double v = get_number(n);
  if (!(v >= lo)) n.fail("must be >= " + format_number(lo) + ", got " + describe(n.j));
  return v;
}

double get_positive(const Node& n) {
  double v = get_number(n);
  if (!(v > 0)) n.fail("must be > 0, got " + describe(n.j));
  return v;
}

double get_in_range(const Node& n, double lo, double hi, const std::string& unit, bool open_low) {
  const double v = get_number(n);
  if ((open_low ? v > lo : v >= lo) && v <= hi) return v;
  n.fail("must be in " + std::string(open_low ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]" +
         (unit.empty() ? "" : " " + unit) + ", got " + describe(n.j));
}

int64_t get_integer(const Node& n, int64_t lo, int64_t hi) {
  const std::string range = "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  if (n.j.is_number_unsigned()) {
    uint64_t u = n.j.get<uint64_t>();
    if ((lo > 0 && u < uint64_t(lo)) || u > uint64_t(hi)) n.fail(range + ", got " + describe(n.j));
    return int64_t(u);
  }
  if (n.j.is_number_integer()) {
    int64_t v = n.j.get<int64_t>();
    if (v < lo || v > hi) n.fail(range + ", got " + describe(n.j));
    return v;
  }
  if (n.j.is_number_float()) {
    double d = n.j.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9.0e15) {
      if (d < double(lo) || d > double(hi)) n.fail(range + ", got " + describe(n.j));
      return int64_t(d);
    }
  }
  n.fail("expected an integer, got " + describe(n.j));
}

uint64_t get_uint64(const Node& n) {
  if (n.j.is_number_unsigned()) return n.j.get<uint64_t>();
  if (n.j.is_number_integer()) n.fail("must be >= 0, got " + describe(n.j));
  return uint64_t(get_integer(n, 0, int64_t(1) << 53));
}

bool get_bool(const Node& n) {
  if (!n.j.is_boolean()) n.fail("expected true or false, got " + describe(n.j));
  return n.j.get<bool>();
}

std::string get_string(const Node& n) {
  if (!n.j.is_string()) n.fail("expected a string, got " + describe(n.j));
  return n.j.get<std::string>();
}

std::string get_nonempty_string(const Node& n) {
  std::string s = get_string(n);
  if (s.empty()) n.fail("must not be empty");
  return s;
}

Vec3d get_vec3(const Node& n) {
  if (!n.j.is_array() || n.j.size() != 3 ||
      !std::all_of(n.j.begin(), n.j.end(), [](const Json& e) { return e.is_number(); }))
    n.fail("expected an array of 3 numbers, got " + describe(n.j));
  Vec3d v{get_number(element(n, 0)), get_number(element(n, 1)), get_number(element(n, 2))};
  return v;
}

Vec3d get_direction(const Node& n) {
  Vec3d v = get_vec3(n);
  // Scaled by its largest component first, so that [1e308, 1e308, 1e308] is a direction
  // (its length would overflow) and [1e-300, 0, 0] is not lost to underflow.
  const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (m == 0) n.fail("must not be the zero vector");
  const double len = length(v);
  if (std::isfinite(len) && len > 1e-100) return v;  // as written (scenes keep their text)
  return normalize(Vec3d{v.x / m, v.y / m, v.z / m});
}

Rgb get_color(const Node& n) {
  if (!n.j.is_string()) n.fail("expected an sRGB color \"#rrggbb\" or a color name, got " + describe(n.j));
  return parse_color(n.j.get<std::string>(), n.where());
}

size_t get_choice(const Node& n, const std::vector<std::string>& names, const std::string& what) {
  std::string s = get_string(n);
  for (size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return i;
  std::string guess = nearest(s, names);
  n.fail("unknown " + what + " " + quote(shorten(s, kMaxEchoedKey)) + (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)") +
         "; valid: " + quoted_list(names));
}

Json parse_text(const std::string& text, const std::string& file) {
  struct Level {
    bool array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Level> stack;
  auto bump = [&] {
    if (!stack.empty() && stack.back().array) ++stack.back().index;
  };
  auto path_of = [&](size_t levels) {
    std::string path = "$";
    for (size_t i = 0; i < levels && i < 8; ++i)
      path = stack[i].array ? path + "[" + std::to_string(stack[i].index) + "]" : key_path(path, stack[i].key);
    return levels > 8 ? path + "..." : path;
  };
  Json::parser_callback_t cb = [&](int, Json::parse_event_t ev, Json& parsed) {
    using E = Json::parse_event_t;
    if (ev == E::object_start || ev == E::array_start) {
      bump();
      if (stack.size() >= kMaxDepth)
        throw InputError(file + ": " + path_of(stack.size()) + ": nested deeper than " + std::to_string(kMaxDepth) +
                         " levels (no scene needs more)");
      stack.push_back({ev == E::array_start, -1, "", {}});
    } else if (ev == E::object_end || ev == E::array_end) {
      stack.pop_back();
    } else if (ev == E::value) {
      bump();
    } else if (ev == E::key) {
      std::string k = parsed.get<std::string>();
      if (!stack.back().keys.insert(k).second)
        throw InputError(file + ": " + key_path(path_of(stack.size() - 1), k) + ": duplicate key");
      stack.back().key = k;
    }
    return true;
  };
  // "file:line:column" of the byte at 0-based `offset` (column in characters, from 1).
  auto location = [&](size_t offset) {
    int line = 1, column = 1;
    for (size_t i = 0; i < std::min(offset, text.size()); ++i) {
      if (text[i] == '\n')
        ++line, column = 1;
      else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80)
        ++column;  // count UTF-8 characters
    }
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  };
  try {
    return Json::parse(text, cb);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte: 1-based index of the last byte read, i.e. the offending one.
    std::string msg = e.what();
    size_t at = msg.find("parse error");
    size_t colon = at == std::string::npos ? std::string::npos : msg.find(": ", at);
    if (colon != std::string::npos) msg = msg.substr(colon + 2);
    throw InputError(location(e.byte > 0 ? e.byte - 1 : 0) + ": malformed JSON: " + msg);
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double: "number overflow parsing '1e999'" (no position
    // given, so the literal is looked up in the text).
    std::string msg = e.what();
    msg = msg.substr(msg.find(']') + 2);
    size_t q = msg.find('\'');
    size_t pos =
        q == std::string::npos ? std::string::npos : text.find(msg.substr(q + 1, msg.size() - q - 2));
    throw InputError((pos == std::string::npos ? file : location(pos)) + ": malformed JSON: " + msg);
  }
}

}  // namespace ocular::strict_json
