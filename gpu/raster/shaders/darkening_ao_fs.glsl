#version 450 core
// Depth darkening (Luft, Colditz, Deussen 2006), pass 2: vertical Gaussian of pass 1,
// giving G*D; the spatial importance function dD = G*D - D is negative where a pixel
// lies behind its neighbourhood, and those pixels are darkened:
//   AO = clamp(1 - strength * max(0, D - G*D), 0, 1).
#include "view.glsl"
#include "gbuffer_in.glsl"

layout(binding = 3) uniform sampler2D ao_in;  // pass 1 (horizontally blurred D)
uniform int kernel_radius;
uniform float weights[128];
uniform float strength;

layout(location = 0) out float out_ao;

float blurred_x(ivec2 q) { return texelFetch(ao_in, clamp(q, ivec2(0), ivec2(view.image.xy) - 1), 0).r; }

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float d = depth_at(px, -1.0);
  if (d < 0.0) {
    out_ao = 1.0;
    return;
  }
  float g = weights[0] * blurred_x(px);
  for (int k = 1; k <= kernel_radius; ++k)
    g += weights[k] * (blurred_x(px + ivec2(0, k)) + blurred_x(px - ivec2(0, k)));
  out_ao = clamp(1.0 - strength * max(0.0, d - g), 0.0, 1.0);
}
