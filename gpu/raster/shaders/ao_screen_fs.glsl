#version 450 core
// Screen-space AO (Kajalin 2009, Crytek; the normal-oriented hemisphere variant): the
// kernel's points (unit hemisphere, z along the normal) scaled by the radius around the
// pixel's surface point, rotated about the normal by a 4x4 Bayer pattern of angles,
// projected into the image and compared with the depth stored there. A sample counts as
// occluded when the stored surface lies in front of it by more than `bias_A` and within
// `radius_A` of the pixel's own depth (range check). AO = 1 - occluded / samples.
// Samples outside the image or over the background count as unoccluded.
#include "view.glsl"
#include "gbuffer_in.glsl"

layout(std430, binding = 3) readonly buffer Kernel { vec4 kernel[]; };
uniform int sample_count;
uniform float radius_A;
uniform float bias_A;

layout(location = 0) out float out_ao;

const int BAYER[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  Surface s = surface_at(px);
  if (!s.covered || sample_count <= 0) {
    out_ao = 1.0;
    return;
  }
  vec3 n = s.normal;
  vec3 helper = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 t0 = normalize(cross(helper, n));
  vec3 b0 = cross(n, t0);
  float angle = (float(BAYER[(px.x & 3) + 4 * (px.y & 3)]) + 0.5) * (6.283185307179586 / 16.0);
  vec3 tangent = cos(angle) * t0 + sin(angle) * b0;
  vec3 bitangent = cross(n, tangent);
  ivec2 size = ivec2(view.image.xy);
  int occluded = 0;
  for (int i = 0; i < sample_count; ++i) {
    vec3 k = kernel[i].xyz;
    vec3 sp = s.position + (tangent * k.x + bitangent * k.y + n * k.z) * radius_A;
    vec2 win;
    if (!project_to_window(sp, win)) continue;
    ivec2 q = ivec2(floor(win));
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    float stored = depth_at(q, -1.0);
    if (stored < 0.0) continue;
    if (stored < view_depth(sp) - bias_A && abs(s.depth - stored) < radius_A) ++occluded;
  }
  out_ao = 1.0 - float(occluded) / float(sample_count);
}
