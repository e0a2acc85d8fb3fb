/* The records of the glyph passes' primitive buffers, declared once for the host
 * (gpu/raster/rt_gbuffer.cpp fills them) and the GLSL glyph shaders
 * (raster/shaders/primitives.glsl). Positions are local (see view.glsl). */
#ifndef OCULAR_GLYPH_LAYOUT_H
#define OCULAR_GLYPH_LAYOUT_H
#include "device_layout.h"

#if defined(__cplusplus)
namespace ocular::rt {
#endif

OCULAR_RECORD_BEGIN(SphereGpu)
  OCULAR_F4(center_radius) /* xyz center, w radius (A) */
  OCULAR_F4(color)         /* rgb linear albedo */
  OCULAR_I4(ids)           /* x atom id */
OCULAR_RECORD_END(SphereGpu)

OCULAR_RECORD_BEGIN(CylinderGpu)
  OCULAR_F4(p0_radius)     /* xyz p0, w radius */
  OCULAR_F4(p1)            /* xyz p1 */
  OCULAR_F4(color)         /* rgb linear albedo */
  OCULAR_I4(ids)           /* x atom id, y caps (bit 0: cap at p0, bit 1: cap at p1) */
OCULAR_RECORD_END(CylinderGpu)

#if defined(__cplusplus)
}  /* namespace ocular::rt */
#endif

#endif
