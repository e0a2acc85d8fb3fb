#version 450 core
// Cylinder glyph: ray cast the pixel's camera ray against the finite cylinder (flat caps
// where its flags say, open ends otherwise), discard on a miss, write the G-buffer.
#include "view.glsl"
#include "primitives.glsl"
#include "ray_cylinder.glsl"
#include "gbuffer_out.glsl"

uniform int prim_base;

flat in int v_cyl;

void main() {
  CylinderGpu c = cylinders[v_cyl];
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  float t;
  vec3 n;
  if (!ray_cylinder(o, d, c.p0_radius.xyz, c.p1.xyz, c.p0_radius.w, c.ids.y, t, n)) discard;
  write_gbuffer(o, d, t, n, c.color.rgb, c.ids.x, prim_base + v_cyl);
}
