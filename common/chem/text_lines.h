// Reading text line by line with line numbers, for the line-oriented topology readers
// (GRO, PSF): "\n" or "\r\n" ends a line; a last line without one counts.
#pragma once
#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

namespace ocular {

class TextLines {
 public:
  explicit TextLines(const std::string& text) : p_(text.data()), end_(text.data() + text.size()) {
    total_ = size_t(std::count(p_, end_, '\n')) + (text.empty() || text.back() == '\n' ? 0 : 1);
  }
  // The next line (without its end), false at the end of the text.
  bool next(std::string_view* line) {
    if (p_ >= end_) return false;
    const char* e = std::find(p_, end_, '\n');
    size_t n = size_t(e - p_);
    if (n && p_[n - 1] == '\r') --n;
    *line = std::string_view(p_, n);
    p_ = e < end_ ? e + 1 : end_;
    ++line_no_;
    return true;
  }
  int line_no() const { return line_no_; }  // of the line last returned (1-based)
  size_t lines_left() const { return total_ - size_t(line_no_); }

 private:
  const char* p_;
  const char* end_;
  size_t total_ = 0;
  int line_no_ = 0;
};

inline std::string_view trim_view(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Columns [begin, begin + width) of `line` (shorter where the line ends), trimmed.
inline std::string_view columns(std::string_view line, size_t begin, size_t width) {
  if (begin >= line.size()) return {};
  return trim_view(line.substr(begin, width));
}

// Whitespace-separated fields.
inline std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// The whole of `s` as a number (a leading '+' allowed); false otherwise.
template <typename T>
bool parse_whole(std::string_view s, T* v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace ocular
