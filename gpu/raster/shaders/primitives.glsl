// Primitive buffers of the glyph passes (layouts: SphereGpu / CylinderGpu in
// gpu/raster/rt_gbuffer.h, static_asserted there). Positions are local (see view.glsl).
struct Sphere {
  vec4 center_radius;  // xyz center, w radius (A)
  vec4 color;          // rgb linear albedo
  ivec4 ids;           // x atom id
};
struct Cylinder {
  vec4 p0_radius;      // xyz p0, w radius
  vec4 p1;             // xyz p1
  vec4 color;          // rgb linear albedo
  ivec4 ids;           // x atom id, y caps (bit 0: cap at p0, bit 1: cap at p1)
};
layout(std430, binding = 0) readonly buffer Spheres { Sphere spheres[]; };
layout(std430, binding = 1) readonly buffer Cylinders { Cylinder cylinders[]; };
