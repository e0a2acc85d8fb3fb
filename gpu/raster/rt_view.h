// The camera as the rt backend's shaders see it: positions relative to a local origin
// (the center of the geometry's bounds), the basis and projection of common/render/camera.h,
// and a GL projection whose near/far planes enclose the scene's bounding sphere.
#pragma once
#include <cstddef>

#include "common/render/camera.h"
#include "common/base/vec3.h"
#include "gpu/layout/view_layout.h"

namespace ocular::rt {

// ViewUniforms: gpu/layout/view_layout.h (the std140 View block, shared with the shaders).
static_assert(sizeof(ViewUniforms) == 144, "std140 View block");
static_assert(offsetof(ViewUniforms, image) == 64 && offsetof(ViewUniforms, view_proj) == 80, "std140 View block");

struct RtView {
  Vec3d local_origin;  // world position of the shaders' (0, 0, 0)
  Vec3d eye_local;     // eye - local_origin, in double
  bool orthographic = false;
  double near_A = 1, far_A = 2;  // view-depth range of the projection
  ViewUniforms uniforms{};
};

// `world_bounds`: bounds of all primitives (with radii), empty for an empty scene.
RtView make_rt_view(const Camera& camera, const Bounds3d& world_bounds);

}  // namespace ocular::rt
