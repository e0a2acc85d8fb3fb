// Echoing user input in messages: never the whole of a long value.
#pragma once
#include <cctype>
#include <string>

namespace ocular {

// `text` cut to at most `max_chars` bytes (on a UTF-8 boundary), "..." marking a cut.
inline std::string shorten(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  size_t cut = max_chars > 3 ? max_chars - 3 : 0;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return text.substr(0, cut) + "...";
}

// ASCII upper case (names in structure and radius files).
inline std::string ascii_upper(std::string s) {
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace ocular
