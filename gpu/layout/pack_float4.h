// Packing host values into the 16-byte members of device records (gpu/layout/device_layout.h):
// a double-precision vector and a fourth value, each rounded to float once.
#pragma once
#include "common/base/vec3.h"

namespace ocular::rt {

inline void pack_float4(float* dst, const Vec3d& v, double w) {
  dst[0] = float(v.x);
  dst[1] = float(v.y);
  dst[2] = float(v.z);
  dst[3] = float(w);
}

}  // namespace ocular::rt
