#version 450 core
// Depth-aware box blur of the raw screen-space AO: the (2k+1)^2 neighbourhood, k =
// blur_px, averaging only covered neighbours whose view depth is within
// depth_threshold_A of the pixel's (so AO does not bleed across silhouettes).
#include "view.glsl"
#include "gbuffer_in.glsl"

layout(binding = 3) uniform sampler2D ao_in;
uniform int blur_px;
uniform float depth_threshold_A;

layout(location = 0) out float out_ao;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float zc = depth_at(px, -1.0);
  if (zc < 0.0) {
    out_ao = 1.0;
    return;
  }
  ivec2 size = ivec2(view.image.xy);
  float sum = 0.0, count = 0.0;
  for (int dy = -blur_px; dy <= blur_px; ++dy)
    for (int dx = -blur_px; dx <= blur_px; ++dx) {
      ivec2 q = px + ivec2(dx, dy);
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
      float z = depth_at(q, -1.0);
      if (z < 0.0 || abs(z - zc) > depth_threshold_A) continue;
      sum += texelFetch(ao_in, q, 0).r;
      count += 1.0;
    }
  out_ao = sum / count;  // count >= 1: the pixel itself
}
