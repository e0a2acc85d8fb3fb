#version 450 core
// Mesh fragments write the same G-buffer as the glyphs (gbuffer_out.glsl's layout): the
// interpolated position lies on the triangle where the pixel's own camera ray crosses it
// (perspective-correct interpolation), so t = (p - o) . d is the Z AOV along that ray.
// The rasterized depth is the true depth of a triangle: no gl_FragDepth here.
#include "view.glsl"

in vec3 v_position;
in vec3 v_normal;
in vec3 v_color;
flat in ivec2 v_ids;

layout(location = 0) out vec4 out_normal_t;
layout(location = 1) out vec4 out_albedo;
layout(location = 2) out ivec2 out_ids;
layout(location = 3) out float out_depth;

void main() {
  vec3 o, d;
  camera_ray(gl_FragCoord.xy, o, d);
  vec3 n = v_normal;
  float len = length(n);
  n = len > 0.0 ? n / len : -d;
  if (dot(n, d) > 0.0) n = -n;  // face the viewer (the inside of a surface the eye is in)
  out_normal_t = vec4(n, dot(v_position - o, d));
  out_albedo = vec4(v_color, 1.0);
  out_ids = v_ids;
  out_depth = view_depth(v_position);
}
