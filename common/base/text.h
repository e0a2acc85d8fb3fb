// Echoing user input in messages: never the whole of a long value.
#pragma once
#include <string>

namespace ocular {

// `text` cut to at most `max_chars` bytes (on a UTF-8 boundary), "..." marking a cut.
inline std::string shorten(const std::string& text, size_t max_chars) {
  if (text.size() <= max_chars) return text;
  size_t cut = max_chars > 3 ? max_chars - 3 : 0;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
  return text.substr(0, cut) + "...";
}

}  // namespace ocular
