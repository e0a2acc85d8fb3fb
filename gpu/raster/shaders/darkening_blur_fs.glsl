#version 450 core
// Depth darkening (Luft, Colditz, Deussen 2006), pass 1: horizontal Gaussian of the
// linear depth D (view depth in A; background pixels count as the far plane, i.e. the
// far end of the scene's bounding sphere), image edges clamped.
#include "view.glsl"
#include "gbuffer_in.glsl"

uniform int kernel_radius;
uniform float weights[128];  // normalized Gaussian, weights[|k|]

layout(location = 0) out float out_blurred;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float far_depth = view.image.w;
  float sum = weights[0] * depth_at(px, far_depth);
  for (int k = 1; k <= kernel_radius; ++k)
    sum += weights[k] * (depth_at(px + ivec2(k, 0), far_depth) + depth_at(px - ivec2(k, 0), far_depth));
  out_blurred = sum;
}
