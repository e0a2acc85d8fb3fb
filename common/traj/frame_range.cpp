#include "common/traj/frame_range.h"

#include <cstdint>

#include "common/base/error.h"

namespace ocular {

namespace {

constexpr uint64_t kMaxFrame = uint64_t(1) << 40;

std::optional<size_t> parse_index(const std::string& part, const std::string& text, const std::string& what) {
  if (part.empty()) return std::nullopt;
  uint64_t v = 0;
  for (char c : part) {
    if (c < '0' || c > '9' || part.size() > 13)
      throw InputError(what + " '" + text + "': expected A:B[:STEP] with whole numbers >= 0 (frames 0-based, B exclusive)");
    v = v * 10 + uint64_t(c - '0');
  }
  if (v > kMaxFrame) throw InputError(what + " '" + text + "': frame number too large");
  return size_t(v);
}

}  // namespace

FrameRange parse_frame_range(const std::string& text, const std::string& what) {
  std::vector<std::string> parts(1);
  for (char c : text) {
    if (c == ':') parts.emplace_back();
    else parts.back() += c;
  }
  if (text.empty() || parts.size() > 3)
    throw InputError(what + " '" + text + "': expected A:B[:STEP] (frames 0-based, B exclusive)");
  FrameRange r;
  if (parts.size() == 1) {  // one frame
    const std::optional<size_t> k = parse_index(parts[0], text, what);
    r.first = *k;
    r.end = *k + 1;
    return r;
  }
  r.first = parse_index(parts[0], text, what).value_or(0);
  r.end = parse_index(parts[1], text, what);
  if (parts.size() == 3) {
    const std::optional<size_t> s = parse_index(parts[2], text, what);
    if (s && *s == 0) throw InputError(what + " '" + text + "': the step must be at least 1");
    r.step = s.value_or(1);
  }
  if (r.end && *r.end <= r.first)
    throw InputError(what + " '" + text + "': the end (exclusive) must be after the first frame");
  return r;
}

std::vector<size_t> frames_in(const FrameRange& r, size_t frame_count, const std::string& what) {
  const std::string spelled = what + " " + to_string(r);
  if (r.first >= frame_count)
    throw InputError(spelled + ": the trajectory has " + std::to_string(frame_count) + " frames (0 to " +
                     std::to_string(frame_count == 0 ? 0 : frame_count - 1) + ")");
  if (r.end && *r.end > frame_count)
    throw InputError(spelled + ": ends after the last frame; the trajectory has " + std::to_string(frame_count) +
                     " frames (the end is exclusive: at most " + std::to_string(frame_count) + ")");
  const size_t end = r.end.value_or(frame_count);
  std::vector<size_t> out;
  for (size_t k = r.first; k < end; k += r.step) out.push_back(k);
  return out;
}

std::string to_string(const FrameRange& r) {
  std::string s = std::to_string(r.first) + ":" + (r.end ? std::to_string(*r.end) : std::string());
  if (r.step != 1) s += ":" + std::to_string(r.step);
  return s;
}

}  // namespace ocular
