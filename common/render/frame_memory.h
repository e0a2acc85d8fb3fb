// What rendering a Frame costs in memory, estimated before any of it is spent: both
// backends' peak grows by ~115 (ref) and ~140 (rt) bytes per pixel (measured at 1024^2 and
// 2048^2: the Frame's planes, the accumulators, the GL framebuffers and the read-back).
#pragma once
#include <string>

namespace ocular {

constexpr double kFrameBytesPerPixel = 160;  // above both measurements

// Throws InputError "<source>: a WxH image would need about X of memory, more than the
// limit ..." when width x height x kFrameBytesPerPixel exceeds the memory limit.
void check_frame_memory(int width, int height, const std::string& source);

}  // namespace ocular
