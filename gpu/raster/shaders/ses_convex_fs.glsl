#version 450 core
// Convex SES patch of one atom: the front hit of the pixel's ray with its van der Waals
// sphere, kept unless its direction u from the center lies in one of the atom's caps
// (dot(u, n) > a). Only the front hit: a back-facing point of a closed surface is always
// hidden behind a front-facing one.
#include "view.glsl"
#include "ses_common.glsl"
#include "ray_sphere.glsl"
#include "gbuffer_out.glsl"

flat in int v_index;
flat in vec4 v_bound;

const float CAP_EPS = 2e-4;  // keep a sliver under the saddle's edge: no cracks at the seam

void main() {
  SesAtomGpu a = ses_atoms[v_index];
  vec3 c = a.center_radius.xyz + ses_shift;
  float r = a.center_radius.w;
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  float t;
  vec3 n;
  if (!ray_sphere(o, d, c, r, t, n)) discard;
  vec3 u = (o + t * d - c) / r;
  int first = a.ids.y, count = a.ids.z;
  for (int k = 0; k < count; ++k) {
    vec4 cap = ses_caps[first + k].n_a;
    if (dot(u, cap.xyz) > cap.w + CAP_EPS) discard;
  }
  write_gbuffer(o, d, t, n, a.color.rgb, a.ids.x, prim_base + v_index);
}
