// Marching cubes on the Gaussian density map (gpu/compute/marching_cubes.h), in the classic steps:
//   mc_classify: per cube, the 8-bit case from its corners (bit i: corner i inside,
//                D > isovalue) and an active flag (the case has triangles);
//   (exclusive scan of the flags: gpu/compute/kernels/exclusive_scan.cl;)
//   mc_compact:  active cubes to a dense list, with their vertex counts (3 a triangle);
//   (exclusive scan of the vertex counts: every active cube's first vertex;)
//   mc_emit:     per active cube, its triangles: 3 vertices each (no vertices shared
//                between triangles here; the host may weld them by edge key).
// Grid points are D[i + nx (j + ny k)] at origin + H (i, j, k); cube (i, j, k) has its
// corner 0 at point (i, j, k), cubes are indexed i + (nx-1) (j + (ny-1) k).
#include "ocl_common.h"
#include "marching_cubes_tables.h"

size_t mc_point(int4 dims, int i, int j, int k) {
  return (size_t)i + (size_t)dims.x * ((size_t)j + (size_t)dims.y * (size_t)k);
}

int4 mc_cube(uint c, int4 dims) {
  const uint cx = (uint)dims.x - 1u, cy = (uint)dims.y - 1u;
  return (int4)((int)(c % cx), (int)((c / cx) % cy), (int)(c / (cx * cy)), 0);
}

kernel void mc_classify(global const float* density, int4 dims, float isovalue, uint ncubes, global uchar* cases,
                        global uint* flags) {
  OCULAR_GUARD(ncubes);
  const uint c = (uint)get_global_id(0);
  const int4 q = mc_cube(c, dims);
  uint code = 0u;
  for (int v = 0; v < 8; ++v) {
    const int3 p = q.xyz + (int3)(OCULAR_MC_CORNER[v][0], OCULAR_MC_CORNER[v][1], OCULAR_MC_CORNER[v][2]);
    const float d = density[mc_point(dims, p.x, p.y, p.z)];
    code |= (d > isovalue ? 1u : 0u) << v;
  }
  cases[c] = (uchar)code;
  flags[c] = OCULAR_MC_TRI_COUNT[code] > 0 ? 1u : 0u;
}

kernel void mc_compact(global const uchar* cases, global const uint* offsets, uint ncubes, global uint* active,
                       global uint* vertex_counts) {
  OCULAR_GUARD(ncubes);
  const uint c = (uint)get_global_id(0);
  const uint n = OCULAR_MC_TRI_COUNT[cases[c]];
  if (n == 0u) return;
  const uint o = offsets[c];
  active[o] = c;
  vertex_counts[o] = 3u * n;
}

// The density gradient at grid point p by central differences (one-sided at the
// grid's faces), in density per A.
float3 mc_gradient(global const float* density, int4 dims, int3 p, float spacing_A) {
  const int3 lo = max(p - (int3)(1), (int3)(0));
  const int3 hi = min(p + (int3)(1), dims.xyz - (int3)(1));
  // (Each line keeps its brackets balanced: the build-time embedding needs that.)
  const float dx = density[mc_point(dims, hi.x, p.y, p.z)] - density[mc_point(dims, lo.x, p.y, p.z)];
  const float dy = density[mc_point(dims, p.x, hi.y, p.z)] - density[mc_point(dims, p.x, lo.y, p.z)];
  const float dz = density[mc_point(dims, p.x, p.y, hi.z)] - density[mc_point(dims, p.x, p.y, lo.z)];
  const float gx = dx / ((float)(hi.x - lo.x) * spacing_A);
  const float gy = dy / ((float)(hi.y - lo.y) * spacing_A);
  const float gz = dz / ((float)(hi.z - lo.z) * spacing_A);
  return (float3)(gx, gy, gz);
}

float3 mc_srgb8_to_linear(uint packed) {
  const float3 s = convert_float3((uint3)(packed & 255u, (packed >> 8) & 255u, (packed >> 16) & 255u)) / 255.0f;
  return select(pow((s + 0.055f) / 1.055f, (float3)(2.4f)), s / 12.92f, s <= (float3)(0.04045f));
}

// Vertex v of the output: positions/normals/colors 3 floats each (A relative to the grid
// origin; unit outward normal -grad D / |grad D|; linear color), atom index (into the
// surface's atoms), edge key 3 * (lower grid point) + axis (the same for every cube
// that shares the edge, and the vertex is then bitwise the same: computed from the same
// two grid points in the same order).
kernel void mc_emit(global const float* density, int4 dims, float isovalue, float spacing_A,
                    global const uint* active, global const uint* first_vertex, global const uchar* cases,
                    uint nactive, global const uint* colors, global const int* atoms, int with_attributes,
                    global float* positions, global float* normals, global float* out_colors,
                    global int* out_atoms, global uint* keys) {
  OCULAR_GUARD(nactive);
  const uint a = (uint)get_global_id(0);
  const uint c = active[a];
  const uint code = cases[c];
  const int4 q = mc_cube(c, dims);
  const uint ntri = OCULAR_MC_TRI_COUNT[code];
  uint v = first_vertex[a];
  for (uint t = 0; t < 3u * ntri; ++t, ++v) {
    const int e = OCULAR_MC_TRI_TABLE[code][t];
    const int c0 = OCULAR_MC_EDGE_CORNERS[e][0], c1 = OCULAR_MC_EDGE_CORNERS[e][1];
    const int3 p0 = q.xyz + (int3)(OCULAR_MC_CORNER[c0][0], OCULAR_MC_CORNER[c0][1], OCULAR_MC_CORNER[c0][2]);
    const int3 p1 = q.xyz + (int3)(OCULAR_MC_CORNER[c1][0], OCULAR_MC_CORNER[c1][1], OCULAR_MC_CORNER[c1][2]);
    const size_t i0 = mc_point(dims, p0.x, p0.y, p0.z), i1 = mc_point(dims, p1.x, p1.y, p1.z);
    const float d0 = density[i0], d1 = density[i1];
    const float f = (isovalue - d0) / (d1 - d0);  // in [0, 1]: exactly one end is inside
    const float3 g0 = convert_float3(p0), axis = convert_float3(p1 - p0);
    const float3 pos = (g0 + f * axis) * spacing_A;
    vstore3(pos, v, positions);
    const float3 grad = mix(mc_gradient(density, dims, p0, spacing_A), mc_gradient(density, dims, p1, spacing_A), f);
    const float len = length(grad);
    vstore3(len > 0.0f ? -grad / len : (float3)(0.0f, 0.0f, 1.0f), v, normals);
    const int ax = p1.x != p0.x ? 0 : (p1.y != p0.y ? 1 : 2);
    keys[v] = 3u * (uint)i0 + (uint)ax;
    if (with_attributes) {
      const float3 col = mix(mc_srgb8_to_linear(colors[i0]), mc_srgb8_to_linear(colors[i1]), f);
      vstore3(col, v, out_colors);
      out_atoms[v] = d0 > isovalue ? atoms[i0] : atoms[i1];  // the inside end's dominant atom
    }
  }
}
