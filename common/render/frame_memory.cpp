#include "common/render/frame_memory.h"

#include "common/base/resource_limits.h"

namespace ocular {

void check_frame_memory(int width, int height, const std::string& source) {
  check_memory(double(width) * double(height) * kFrameBytesPerPixel,
               source + ": a " + std::to_string(width) + "x" + std::to_string(height) + " image");
}

}  // namespace ocular
