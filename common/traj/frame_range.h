// A range of trajectory frames as users write it (VMD/Python slices): "A:B[:STEP]",
// 0-based, B exclusive; "A:" to the end, ":B" from 0, "K" the one frame K. The spelling
// is the contract of `--frames` and of the scene key "frames".
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ocular {

struct FrameRange {
  size_t first = 0;
  std::optional<size_t> end;  // exclusive; none = to the last frame
  size_t step = 1;
};

// InputError naming `what` (e.g. "--frames") for anything else: signs, B <= A, step 0,
// numbers beyond 2^40, extra colons or characters.
FrameRange parse_frame_range(const std::string& text, const std::string& what);

// The frame indices of `range` in a trajectory of `frame_count` frames. InputError naming
// `what` and the file's frame count when the range starts beyond the file, ends beyond it
// or selects no frame.
std::vector<size_t> frames_in(const FrameRange& range, size_t frame_count, const std::string& what);

// "0:10:2" (the canonical spelling, for messages and reports).
std::string to_string(const FrameRange& range);

}  // namespace ocular
