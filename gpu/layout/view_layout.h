/* The camera as the rt backend's shaders see it: the std140 uniform block View, declared
 * once for the host (gpu/raster/rt_view.cpp fills it: ViewUniforms) and the shaders
 * (raster/shaders/view.glsl: the block instance `view`). Positions are relative to the
 * local origin (the center of the geometry's bounds). */
#ifndef OCULAR_VIEW_LAYOUT_H
#define OCULAR_VIEW_LAYOUT_H
#include "device_layout.h"

#if defined(__cplusplus)
namespace ocular::rt {
struct ViewUniforms {
#else
layout(std140, binding = 0) uniform View {
#endif
  OCULAR_F4(eye)       /* xyz: eye (local); w: 1 orthographic, 0 perspective */
  OCULAR_F4(forward)   /* xyz: unit view direction; w: tan(fov_y / 2) */
  OCULAR_F4(right)     /* xyz: unit right; w: aspect = width / height */
  OCULAR_F4(up)        /* xyz: unit up; w: orthographic half height (A) */
  OCULAR_F4(image)     /* width, height (pixels), near, far (view depth, A) */
  OCULAR_M4(view_proj) /* local position -> clip space, consistent with camera_ray() */
#if defined(__cplusplus)
};
}  /* namespace ocular::rt */
#else
} view;
#endif

#endif
