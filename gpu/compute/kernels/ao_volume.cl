// The particle density volume of object-space AO (gpu/layout/ao_volume.h): every primitive's
// volume is added, in fixed point, to the voxel holding its center; then each voxel's
// sum is turned into a fill fraction.
//
// Why fixed-point integer atomics and not a sort: OpenCL C 1.2 has no float atomics,
// and float sums in arrival order would not be deterministic anyway. Integer addition is
// associative and commutative, so 32-bit atomic_add on a uint grid gives bit-identical
// sums in any order, in one pass over the primitives with no memory beyond the grid.
// A sort by voxel (histogram, scan, scatter, per-voxel sum) would be deterministic too,
// but needs four or more launches, an index buffer per primitive and several passes over
// it, for no gain in exactness; there are only tens of primitives per voxel, so
// contention on the atomics is low.
//
// Fixed point (ao_volume_shared.h): units of 2^-16 voxel volume. Per primitive the
// rounding error is at most 2^-17 voxel volume; a uint holds up to ~65536 voxel volumes,
// far above realistic packing (a fully packed voxel is ~1-3 with overlapping van der
// Waals spheres counted whole); it is reached only when voxels are much smaller than
// atoms (r / voxel > ~25: e.g. resolution > ~400 on a 50 A protein), where the AO term
// 1 - g * density is clamped to 0 anyway. Past that the voxel saturates: the carry out of the
// 32-bit add is detected from atomic_add's old value and recorded in a bit mask, and the
// voxel reads back as OCULAR_AO_SATURATED_FILL. Whether a voxel saturates does not depend
// on the order of the adds (the partial sums only grow), so saturation is deterministic.
//
// Coordinates arrive in voxel units relative to the grid origin (computed on the host in
// double), so the float math is the same for a molecule at 1e5 A as at the origin.
#include "ocl_common.h"
#include "../../layout/ao_volume_shared.h"

void ao_accumulate(global uint* grid, global uint* saturated, uint v, float volume) {
  float units = volume * OCULAR_AO_FIXED_ONE;
  uint q = convert_uint_sat_rte(units);
  if (q == 0u) return;
  uint old = atomic_add(&grid[v], q);
  if (units >= 4294967295.0f || old > 0xffffffffu - q) atomic_or(&saturated[v >> 5], 1u << (v & 31u));
}

// spheres[i] = (center - origin) / voxel, radius / voxel.
kernel void ao_splat_spheres(global const float4* spheres, uint n, int4 dims, global uint* grid,
                             global uint* saturated) {
  OCULAR_GUARD(n);
  float4 s = spheres[get_global_id(0)];
  float volume = (4.0f / 3.0f) * M_PI_F * s.w * s.w * s.w;
  ao_accumulate(grid, saturated, ocular_voxel_index(s.xyz, dims), volume);
}

// ends[2i] = (p0 - origin) / voxel, radius / voxel; ends[2i+1] = (p1 - origin) / voxel, 0.
// The cylinder's volume pi r^2 |p1 - p0| goes to the voxel of its midpoint.
kernel void ao_splat_cylinders(global const float4* ends, uint n, int4 dims, global uint* grid,
                               global uint* saturated) {
  OCULAR_GUARD(n);
  size_t i = get_global_id(0);
  float4 a = ends[2 * i], b = ends[2 * i + 1];
  float3 d = b.xyz - a.xyz;  // voxel units: no overflow, so no need for length()'s scaling
  float volume = M_PI_F * a.w * a.w * sqrt(dot(d, d));
  ao_accumulate(grid, saturated, ocular_voxel_index(0.5f * (a.xyz + b.xyz), dims), volume);
}

// density[i] = grid[i] / units per voxel volume, for the 4 voxels 4w..4w+3 of work-item w
// (uint4 loads: vectorised on CPUs, coalesced on GPUs); grid[i] is reset to 0 for the
// next build (the saturation mask is cleared by the host).
kernel void ao_resolve(global uint* grid, global const uint* saturated, uint n, global float* density) {
  size_t i0 = 4 * get_global_id(0);
  if (i0 >= n) return;
  uint m = saturated[i0 >> 5] >> (i0 & 31);  // i0 is a multiple of 4: bits i0..i0+3 in one word
  const float scale = 1.0f / OCULAR_AO_FIXED_ONE;
  if (i0 + 4 <= n) {
    float4 d = convert_float4(vload4(0, grid + i0)) * scale;
    if (m & 15u) {
      d.x = (m & 1u) ? OCULAR_AO_SATURATED_FILL : d.x;
      d.y = (m & 2u) ? OCULAR_AO_SATURATED_FILL : d.y;
      d.z = (m & 4u) ? OCULAR_AO_SATURATED_FILL : d.z;
      d.w = (m & 8u) ? OCULAR_AO_SATURATED_FILL : d.w;
    }
    vstore4(d, 0, density + i0);
    vstore4((uint4)(0u), 0, grid + i0);
  } else {
    for (size_t i = i0; i < n; ++i, m >>= 1) {
      density[i] = (m & 1u) ? OCULAR_AO_SATURATED_FILL : (float)grid[i] * scale;
      grid[i] = 0u;
    }
  }
}
