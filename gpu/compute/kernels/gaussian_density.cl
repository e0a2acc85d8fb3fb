// The Gaussian density map of a QuickSurf surface (common/scene/gaussian_surface.h) on the
// shared DensityGridLayout: D(p) = sum_i exp(-|p - c_i|^2 / (2 alpha_i^2)) over the atoms
// with |p - c_i| <= cutoff_sigmas * alpha_i (the same truncation as the reference).
//
// Gather: one work-item per run of OCULAR_COARSEN consecutive grid points along x (thread
// coarsening); the atoms arrive sorted by the cell of a uniform acceleration grid whose
// cell edge is the largest cutoff radius, so every atom that can reach a point lies in
// the 3 x 3 x 3 cells around it, and the cells of one (y, z) row are contiguous in the
// sorted order: 9 contiguous ranges per run. Per atom, the y/z part of the exponent is
// computed once for the whole run and the atom is skipped when it alone exceeds the
// cutoff. Each point sums its atoms in a fixed order: the result is deterministic.
//
// Coordinates are in A relative to the grid origin (computed on the host in double), so
// the float math is the same for a molecule at 1e5 A as at the origin.
//
// With OCULAR_DENSITY_ATTRIBUTES: per point also the density-weighted color
// sum_i w_i c_i / sum_i w_i (linear, stored sRGB-encoded in 8 bits a channel, RGBA8
// packed in a uint, alpha 255) and the index (into the surface's atoms) of the atom of
// largest contribution w_i (-1 where no atom reaches).
#ifndef OCULAR_COARSEN
#define OCULAR_COARSEN 8
#endif

// atoms[i] = (x, y, z relative to the origin, 1 / (2 alpha^2)), sorted by cell;
// cell_start[c] .. cell_start[c + 1] the atoms of cell c (x fastest).
// half_cut2 = cutoff_sigmas^2 / 2: an atom's term is kept when d^2 / (2 alpha^2) <= it.
uint ocular_pack_srgb8(float3 c) {
  c = clamp(c, 0.0f, 1.0f);
  float3 s = select(1.055f * pow(c, (float3)(1.0f / 2.4f)) - 0.055f, 12.92f * c, c <= (float3)(0.0031308f));
  uint3 q = convert_uint3_sat_rte(s * 255.0f);
  return q.x | (q.y << 8) | (q.z << 16) | (255u << 24);
}

kernel void gaussian_density(global const float4* atoms, global const uint* cell_start, int4 cell_dims,
                             float cell_A, float spacing_A, int4 dims, float half_cut2, global float* density
#ifdef OCULAR_DENSITY_ATTRIBUTES
                             , global const float4* colors, global const int* atom_index,
                             global uint* color_out, global int* atom_out
#endif
) {
  const int i0 = (int)get_global_id(0) * OCULAR_COARSEN;
  const int j = (int)get_global_id(1), k = (int)get_global_id(2);
  if (i0 >= dims.x || j >= dims.y || k >= dims.z) return;
  const int run = min(OCULAR_COARSEN, dims.x - i0);
  const float x0 = (float)i0 * spacing_A, y = (float)j * spacing_A, z = (float)k * spacing_A;
  const float x1 = (float)(i0 + run - 1) * spacing_A;
  const float inv_cell = 1.0f / cell_A;
  // The cells within one cutoff radius (= one cell) of the run, clamped to the grid.
  const int cx0 = clamp((int)floor((x0 - cell_A) * inv_cell), 0, cell_dims.x - 1);
  const int cx1 = clamp((int)floor((x1 + cell_A) * inv_cell), 0, cell_dims.x - 1);
  const int cy0 = clamp((int)floor((y - cell_A) * inv_cell), 0, cell_dims.y - 1);
  const int cy1 = clamp((int)floor((y + cell_A) * inv_cell), 0, cell_dims.y - 1);
  const int cz0 = clamp((int)floor((z - cell_A) * inv_cell), 0, cell_dims.z - 1);
  const int cz1 = clamp((int)floor((z + cell_A) * inv_cell), 0, cell_dims.z - 1);

  // The points' x, each computed as index * H (as the layout does), so a point's value
  // does not depend on the coarsening factor.
  float xs[OCULAR_COARSEN];
  float d[OCULAR_COARSEN];
#ifdef OCULAR_DENSITY_ATTRIBUTES
  float3 csum[OCULAR_COARSEN];
  float best[OCULAR_COARSEN];
  int best_atom[OCULAR_COARSEN];
#endif
  for (int m = 0; m < OCULAR_COARSEN; ++m) {
    xs[m] = (float)(i0 + m) * spacing_A;
    d[m] = 0.0f;
#ifdef OCULAR_DENSITY_ATTRIBUTES
    csum[m] = (float3)(0.0f);
    best[m] = 0.0f;
    best_atom[m] = -1;
#endif
  }
  for (int cz = cz0; cz <= cz1; ++cz)
    for (int cy = cy0; cy <= cy1; ++cy) {
      const int row = cell_dims.x * (cy + cell_dims.y * cz);
      const uint a_end = cell_start[row + cx1 + 1];
      for (uint a = cell_start[row + cx0]; a < a_end; ++a) {
        const float4 at = atoms[a];
        const float dy = y - at.y, dz = z - at.z;
        const float tyz = (dy * dy + dz * dz) * at.w;
        if (tyz > half_cut2) continue;
#ifdef OCULAR_DENSITY_ATTRIBUTES
        const float3 col = colors[a].xyz;
        const int id = atom_index[a];
#endif
        for (int m = 0; m < OCULAR_COARSEN; ++m) {
          const float dx = xs[m] - at.x;
          const float t = tyz + dx * dx * at.w;
          if (t <= half_cut2) {
            const float e = exp(-t);
            d[m] += e;
#ifdef OCULAR_DENSITY_ATTRIBUTES
            csum[m] += e * col;
            if (e > best[m]) {
              best[m] = e;
              best_atom[m] = id;
            }
#endif
          }
        }
      }
    }
  const size_t base = (size_t)i0 + (size_t)dims.x * ((size_t)j + (size_t)dims.y * (size_t)k);
  for (int m = 0; m < run; ++m) {
    density[base + m] = d[m];
#ifdef OCULAR_DENSITY_ATTRIBUTES
    color_out[base + m] = d[m] > 0.0f ? ocular_pack_srgb8(csum[m] / d[m]) : 0u;
    atom_out[base + m] = best_atom[m];
#endif
  }
}
