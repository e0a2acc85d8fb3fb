#version 450 core
// Object-space AO (Grottel, Krone, Scharnowski, Ertl, PacificVis 2012): the density
// volume (filled volume fraction per voxel) sampled with trilinear weights at
// p + lambda n, lambda = half a voxel; AO = clamp(1 - g rho, 0, 1).
// The primitive's own volume, which the builder put into the voxel holding its center,
// is taken out of that voxel before weighting (a primitive does not occlude itself), so
// an isolated sphere gets exactly 1. The filtering is done here with texelFetch in
// float32 (hardware trilinear weights have as few as 8 fractional bits).
#include "view.glsl"
#include "gbuffer_in.glsl"

layout(binding = 4) uniform sampler3D ao_volume;
// Per primitive: xyz the voxel holding its center, w its fill fraction (float bits).
layout(std430, binding = 4) readonly buffer PrimAo { ivec4 prim_ao[]; };
uniform vec3 volume_origin;   // local position of the grid's minimum corner
uniform float voxel_A;
uniform ivec3 volume_dims;
uniform float density_scale_g;
// What is left of the own voxel after the subtraction, below which it counts as holding
// nothing else (float rounding and the builder's fixed-point units; rt_ao_passes.cpp).
uniform float own_relative_tolerance;
uniform float own_absolute_tolerance;

layout(location = 0) out float out_ao;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  Surface s = surface_at(px);
  if (!s.covered) {
    out_ao = 1.0;
    return;
  }
  int prim = texelFetch(g_ids, px, 0).y;
  ivec4 own = prim_ao[prim];
  float own_fill = intBitsToFloat(own.w);
  vec3 sp = s.position + s.normal * (0.5 * voxel_A);
  vec3 x = (sp - volume_origin) / voxel_A - 0.5;  // texel space: voxel k's center at k
  vec3 base = floor(x);
  vec3 fr = x - base;
  ivec3 i0 = ivec3(base);
  float rho = 0.0;
  for (int k = 0; k < 8; ++k) {
    ivec3 o = ivec3(k & 1, (k >> 1) & 1, k >> 2);
    ivec3 v = clamp(i0 + o, ivec3(0), volume_dims - 1);  // clamp to edge (the border voxels are empty)
    vec3 w3 = mix(1.0 - fr, fr, vec3(o));
    float d = texelFetch(ao_volume, v, 0).r;
    if (v == own.xyz) {
      float rest = d - own_fill;
      d = rest > own_relative_tolerance * own_fill + own_absolute_tolerance ? rest : 0.0;
    }
    rho += w3.x * w3.y * w3.z * d;
  }
  out_ao = clamp(1.0 - density_scale_g * max(rho, 0.0), 0.0, 1.0);
}
