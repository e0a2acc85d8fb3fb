// The Frame contract: the AOV planes both backends produce, so that two renders of the
// same scene can be compared pixel by pixel (see docs/aovs.md).
//  - pixel (i, j): column i from the left, row j from the top, center at (i+0.5, j+0.5);
//  - Z, N, albedo, atom_id from the primary ray through the pixel center (no jitter);
//  - color and AO are averages over the pixel's samples; AO_stderr the standard error
//    of that average;
//  - background: Z = +inf, atom_id = -1, AO = 1, AO_stderr = 0, A = 0, N = 0, albedo = 0.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/base/color.h"

namespace ocular {

struct Frame {
  int width = 0, height = 0;
  // Always present: linear RGBA, 4 floats a pixel; RGB already composited over the
  // background, A = fraction of the pixel's samples that hit geometry.
  std::vector<float> rgba;
  // Optional planes: empty when not requested.
  std::vector<float> z;          // Angstrom along the ray from the eye (+inf = no hit)
  std::vector<float> normal;     // 3 floats a pixel, world space, unit, facing the viewer
  std::vector<float> ao;         // [0, 1]
  std::vector<float> ao_stderr;
  std::vector<float> albedo;     // 3 floats a pixel, linear
  std::vector<int32_t> atom_id;  // -1 = no hit
  // Written into the EXR header as string attributes ("ocular:backend", ...).
  std::map<std::string, std::string> metadata;
  // What RGB was composited over (linear), or none: with `transparent` RGB is premultiplied
  // by A. Files hold premultiplied RGB either way (image_io.h); set by the backends.
  Rgb background{1, 1, 1};
  bool transparent = false;
  // OpenEXR's worldToCamera and worldToNDC (Camera::world_to_camera_exr): 16 floats,
  // row-vector convention, or empty.
  std::vector<float> world_to_camera, world_to_ndc;

  size_t pixel_count() const { return size_t(width) * size_t(height); }
  void allocate(int w, int h, bool depth, bool normals, bool ao_planes, bool albedo_plane, bool ids);
};

}  // namespace ocular
