#version 450 core
// Sphere glyph: ray cast the pixel's own camera ray (the reference's pixel convention)
// against the sphere, discard on a miss, write the G-buffer and the true depth.
#include "view.glsl"
#include "ray_sphere.glsl"
#include "gbuffer_out.glsl"

flat in vec4 v_center_radius;
flat in vec3 v_color;
flat in int v_atom_id;
flat in int v_prim;

void main() {
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  float t;
  vec3 n;
  if (!ray_sphere(o, d, v_center_radius.xyz, v_center_radius.w, t, n)) discard;
  write_gbuffer(o, d, t, n, v_color, v_atom_id, v_prim);
}
