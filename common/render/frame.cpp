// Frame::allocate: sizes the planes and fills them with the background values of
// frame.h (Z = +inf, atom_id = -1, AO = 1, everything else 0).
#include "common/render/frame.h"

#include <limits>
#include <string>

#include "common/base/error.h"

namespace ocular {

void Frame::allocate(int w, int h, bool depth, bool normals, bool ao_planes, bool albedo_plane, bool ids) {
  if (w < 0 || h < 0)
    throw InputError("Frame::allocate: negative size " + std::to_string(w) + "x" + std::to_string(h));
  width = w;
  height = h;
  const size_t n = pixel_count();
  auto fill = [](auto& plane, bool wanted, size_t count, auto value) {
    plane.clear();
    if (wanted) plane.assign(count, value);
    plane.shrink_to_fit();
  };
  fill(rgba, true, 4 * n, 0.0f);
  fill(z, depth, n, std::numeric_limits<float>::infinity());
  fill(normal, normals, 3 * n, 0.0f);
  fill(ao, ao_planes, n, 1.0f);
  fill(ao_stderr, ao_planes, n, 0.0f);
  fill(albedo, albedo_plane, 3 * n, 0.0f);
  fill(atom_id, ids, n, int32_t(-1));
}

}  // namespace ocular
