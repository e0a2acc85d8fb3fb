// Contour-Buildup of the Solvent Excluded Surface (gpu/compute/ses_contour_buildup_cl.h), single
// precision, coordinates relative to the builder's local origin.
//
// Atom k: atoms[k] = (local center, SAS radius R = r + p). On the unit sphere of k's SAS
// sphere, neighbor j (d = |c_j - c_k| < R_k + R_j) covers the open cap {u : u.n > a},
// n = (c_j - c_k) / d, a = (R_k^2 + d^2 - R_j^2) / (2 R_k d). Per atom the neighbor
// slots k * maxn + s (s < min(count, maxn)) hold the neighbors sorted by index.
//
//  ses_neighbors     one work-item per atom: neighbor slots, caps, buried flag (a cap
//                    with a <= -1, or a coincident atom that is larger / equal and
//                    of lower index), duplicate flags (a circle equal to the circle of a
//                    lower neighbor: only the lower one bounds).
//  ses_arc_count     one work-item per slot (circle): crossing points with the other
//                    circles that no third cap strictly contains, sorted by angle; the
//                    exposed arcs between consecutive points (midpoint outside all caps),
//                    or a full ring. Counts tori (k < j), fixed probes (k < j < l) and
//                    all exposed arcs (for the buried test of atoms covered by a union).
//  ses_arc_write     the same, writing tori and probes at the scanned offsets.
//  ses_atom_status   cap counts (0 for buried atoms; an atom whose circles have no
//                    exposed arc at all is buried).
//  ses_atoms_write   the atom records and their caps at the scanned offsets.
//  ses_overlap_count / ses_overlap_write   probe-probe overlaps (below).
//
// Crossing points of two circles are always computed with the lower slot first, so the
// two work-items of the circles get the same floats. A fixed probe is decided and
// emitted by one work-item only: on the sphere of the smallest atom k of its triple, by
// the circle of the smaller neighbor j (k < j < l); a torus arc by circle (k, j), k < j.
//
// Tolerances (float): a cap contains a point when dot(x, n) > a + OCULAR_SES_EPS. Each
// circle tests its points only against the caps that reach it (a superset, with a 1e-5
// margin), which gives the same answers as testing all caps: both circles of a crossing
// point decide its exposure alike, so every partial arc ends at an emitted fixed probe
// (near-tangent circles at the limit of float precision may split an arc where the
// double-precision reference does not). Arcs shorter than OCULAR_SES_MIN_ARC are gaps
// between coincident crossing points and are dropped.
#include "ocl_common.h"

#ifndef OCULAR_SES_MAX_POINTS
#define OCULAR_SES_MAX_POINTS 64
#endif
// A point counts as inside a cap when dot(x, n) > a + OCULAR_SES_EPS: points on a third
// circle within float noise (cocircular atoms: more than three touch one probe position)
// stay exposed, so the probe is not lost and the arcs stay closed.
#define OCULAR_SES_EPS 2e-6f
// Arcs shorter than this (rad) are the gaps between coincident crossing points.
#define OCULAR_SES_MIN_ARC 1e-5f
#ifndef OCULAR_SES_MAX_LIST
#define OCULAR_SES_MAX_LIST 128
#endif

#define OCULAR_SES_TWO_PI 6.28318530717958647692f

#include "../../layout/ses_patch_layout.h"

// A unit vector perpendicular to n: n crossed with the coordinate axis of the smallest
// |component| of n.
float3 ses_perp(float3 n) {
  const float3 m = fabs(n);
  float3 t;
  if (m.x <= m.y && m.x <= m.z) t = (float3)(1.0f, 0.0f, 0.0f);
  else if (m.y <= m.z) t = (float3)(0.0f, 1.0f, 0.0f);
  else t = (float3)(0.0f, 0.0f, 1.0f);
  return normalize(cross(n, t));
}

kernel void ses_neighbors(global const float4* atoms, global const uint* cell_atoms, global const uint* cell_start,
                          int4 cell_dims, float4 grid_origin_inv_cell, float coincident_A, uint n, uint maxn,
                          global int* nbr_idx, global float4* nbr_cap, global uint* nbr_count,
                          global int* atom_flags, global uchar* nbr_dup) {
  OCULAR_GUARD(n);
  const uint k = (uint)get_global_id(0);
  const float4 A = atoms[k];
  const float Rk = A.w;
  const float inv_cell = grid_origin_inv_cell.w;
  const int3 c = clamp(convert_int3(floor((A.xyz - grid_origin_inv_cell.xyz) * inv_cell)), (int3)(0),
                       cell_dims.xyz - (int3)(1));
  const uint base = k * maxn;
  uint cnt = 0u;
  int buried = 0;
  for (int cz = max(c.z - 1, 0); cz <= min(c.z + 1, cell_dims.z - 1) && !buried; ++cz)
    for (int cy = max(c.y - 1, 0); cy <= min(c.y + 1, cell_dims.y - 1) && !buried; ++cy) {
      const int row = cell_dims.x * (cy + cell_dims.y * cz);
      const uint q_end = cell_start[row + min(c.x + 1, cell_dims.x - 1) + 1];
      for (uint q = cell_start[row + max(c.x - 1, 0)]; q < q_end && !buried; ++q) {
        const uint j = cell_atoms[q];
        if (j == k) continue;
        const float4 B = atoms[j];
        const float3 v = B.xyz - A.xyz;
        const float d2 = dot(v, v);
        const float Rs = Rk + B.w;
        if (d2 >= Rs * Rs) continue;
        const float d = sqrt(d2);
        if (d <= coincident_A) {
          if (B.w > Rk || (B.w == Rk && j < k)) buried = 1;
          continue;  // else j lies inside k (or is k's higher duplicate): no cap
        }
        const float a = (Rk * Rk + d2 - B.w * B.w) / (2.0f * Rk * d);
        if (a <= -1.0f) {
          buried = 1;
          continue;
        }
        if (a >= 1.0f) continue;
        if (cnt < maxn) {
          uint i = cnt;
          while (i > 0u && nbr_idx[base + i - 1u] > (int)j) {
            nbr_idx[base + i] = nbr_idx[base + i - 1u];
            nbr_cap[base + i] = nbr_cap[base + i - 1u];
            --i;
          }
          nbr_idx[base + i] = (int)j;
          nbr_cap[base + i] = (float4)(v / d, a);
        }
        ++cnt;
      }
    }
  if (buried) {
    nbr_count[k] = 0u;
    atom_flags[k] = 1;
    return;
  }
  nbr_count[k] = cnt;
  atom_flags[k] = 0;
  const uint m = min(cnt, maxn);
  for (uint s = 0u; s < m; ++s) {
    const float4 C = nbr_cap[base + s];
    uchar dup = 0;
    for (uint t = 0u; t < s && !dup; ++t) {
      const float4 D = nbr_cap[base + t];
      const float3 dn = C.xyz - D.xyz;
      if (dot(dn, dn) < 1e-12f && fabs(C.w - D.w) < 1e-6f) dup = 1;
    }
    nbr_dup[base + s] = dup;
  }
}

// The two points of the unit sphere on both circles (cap A's and cap B's), or false.
bool ses_cross(float4 A, float4 B, float3* x0, float3* x1) {
  const float3 w = cross(A.xyz, B.xyz);
  const float s2 = dot(w, w);
  if (s2 < 1e-12f) return false;
  const float c = dot(A.xyz, B.xyz);
  const float al = (A.w - B.w * c) / s2, be = (B.w - A.w * c) / s2;
  const float g2 = (1.0f - al * A.w - be * B.w) / s2;
  if (!(g2 > 0.0f)) return false;
  const float g = sqrt(g2);
  const float3 b = al * A.xyz + be * B.xyz;
  *x0 = b + g * w;
  *x1 = b - g * w;
  return true;
}

// Whether x lies outside (or on) every cap in the list lst (slots, nl of them) other
// than slot t. *hint: the list position that last contained a point (tested first:
// nearby points of a circle tend to lie in the same cap); updated. The answer does not
// depend on it.
bool ses_exposed(float3 x, global const float4* caps, uint base, const ushort* lst, uint nl, uint t, uint* hint) {
  const uint h = *hint;
  if (h < nl && lst[h] != t) {
    const float4 C = caps[base + lst[h]];
    if (dot(x, C.xyz) > C.w + OCULAR_SES_EPS) return false;
  }
  for (uint i = 0u; i < nl; ++i) {
    const uint u = lst[i];
    if (u == t || i == h) continue;
    const float4 C = caps[base + u];
    if (dot(x, C.xyz) > C.w + OCULAR_SES_EPS) {
      *hint = i;
      return false;
    }
  }
  return true;
}

// The circle of slot `item`: counts (write == 0) or writes (write != 0) its patches.
void ses_circle(uint item, global const float4* atoms, global const int* nbr_idx, global const float4* nbr_cap,
                global const uint* nbr_count, global const int* atom_flags, global const uchar* nbr_dup, uint maxn,
                float probe, global int* error_atom, int write, global SesTorusGpu* tori, uint torus_base,
                global SesProbeGpu* probes, uint probe_base, uint* n_tori, uint* n_probes, uint* n_arcs) {
  *n_tori = 0u;
  *n_probes = 0u;
  *n_arcs = 0u;
  const uint k = item / maxn, s = item % maxn;
  if (atom_flags[k] & 1) return;
  const uint m = min(nbr_count[k], maxn);
  if (s >= m) return;
  const uint base = k * maxn;
  if (nbr_dup[item]) return;
  const float4 A = nbr_cap[item];
  const int j = nbr_idx[item];
  const float3 nv = A.xyz;
  const float a = A.w;
  const float sa = sqrt(fmax(0.0f, 1.0f - a * a));
  const float3 e1 = ses_perp(nv);
  const float3 e2 = cross(nv, e1);
  const float4 ck = atoms[k];
  const int emit = (int)k < j && probe > 0.0f;
  float ang[OCULAR_SES_MAX_POINTS];
  uint cnt = 0u;
  uint np = 0u;
  uint hint = 0xffffffffu;
  // The caps that reach circle s (min / max of dot(x, n_t) over the circle: a c -/+ sa
  // sqrt(1 - c^2); conservatively, with a 1e-5 margin): only they can contain a point of
  // it. A cap that contains the whole circle (by the margin) leaves nothing of it.
  ushort lst[OCULAR_SES_MAX_LIST];
  uint nl = 0u;
  for (uint t = 0u; t < m; ++t) {
    if (t == s || nbr_dup[base + t]) continue;
    const float4 B = nbr_cap[base + t];
    const float c = dot(nv, B.xyz);
    const float sc = sqrt(fmax(0.0f, 1.0f - c * c));
    if (a * c - sa * sc > B.w + 1e-5f) return;
    if (a * c + sa * sc < B.w - 1e-5f) continue;
    if (nl == OCULAR_SES_MAX_LIST) {
      atomic_min(error_atom, (int)k);
      return;
    }
    lst[nl++] = (ushort)t;
  }
  for (uint i = 0u; i < nl; ++i) {
    const uint t = lst[i];
    const float4 B = nbr_cap[base + t];
    float3 x[2];
    const bool ok = s < t ? ses_cross(A, B, &x[0], &x[1]) : ses_cross(B, A, &x[0], &x[1]);
    if (!ok) continue;
    const int l = nbr_idx[base + t];
    for (int h = 0; h < 2; ++h) {
      if (!ses_exposed(x[h], nbr_cap, base, lst, nl, t, &hint)) continue;
      if (cnt == OCULAR_SES_MAX_POINTS) {
        atomic_min(error_atom, (int)k);
        return;
      }
      const float3 v = x[h] - a * nv;
      ang[cnt++] = atan2(dot(v, e2), dot(v, e1));
      if (emit && j < l) {
        if (write) {
          SesProbeGpu P;
          P.center_p = (float4)(ck.xyz + ck.w * x[h], probe);
          P.atoms = (int4)((int)k, j, l, 0);
          P.counts = (int4)(0);
          probes[probe_base + np] = P;
        }
        ++np;
      }
    }
  }
  *n_probes = np;
  // Sort the angles (insertion sort: a handful of points per circle).
  for (uint i = 1u; i < cnt; ++i) {
    const float v = ang[i];
    uint q = i;
    while (q > 0u && ang[q - 1u] > v) {
      ang[q] = ang[q - 1u];
      --q;
    }
    ang[q] = v;
  }
  // Ring geometry (for the tori).
  const float4 cj = atoms[j];
  const float3 dv = cj.xyz - ck.xyz;
  const float d = length(dv);
  const float rho = ck.w * sa;
  const float3 center = ck.xyz + (ck.w * a) * nv;
  const float th_i = atan2(-a, sa), th_j = atan2(d - ck.w * a, rho);
  uint arcs = 0u;
  if (cnt == 0u) {
    if (ses_exposed(a * nv + sa * e1, nbr_cap, base, lst, nl, s, &hint)) {
      if (emit && write) {
        SesTorusGpu T;
        T.center_rho = (float4)(center, rho);
        T.axis_p = (float4)(nv, probe);
        T.e1_phi0 = (float4)(e1, 0.0f);
        T.e2_phi1 = (float4)(e2, OCULAR_SES_TWO_PI);
        T.theta = (float4)(th_i, th_j, rho + probe, 0.0f);
        T.ids = (int4)((int)k, j, 0, 0);
        tori[torus_base] = T;
      }
      arcs = 1u;
    }
  } else {
    for (uint i = 0u; i < cnt; ++i) {
      const float t0 = ang[i];
      const float t1 = i + 1u < cnt ? ang[i + 1u] : ang[0] + OCULAR_SES_TWO_PI;
      if (!(t1 - t0 > OCULAR_SES_MIN_ARC)) continue;
      const float tm = 0.5f * (t0 + t1);
      const float3 xm = a * nv + sa * (cos(tm) * e1 + sin(tm) * e2);
      if (!ses_exposed(xm, nbr_cap, base, lst, nl, s, &hint)) continue;
      if (emit && write) {
        SesTorusGpu T;
        T.center_rho = (float4)(center, rho);
        T.axis_p = (float4)(nv, probe);
        T.e1_phi0 = (float4)(e1, t0);
        T.e2_phi1 = (float4)(e2, t1);
        T.theta = (float4)(th_i, th_j, rho + probe, 0.0f);
        T.ids = (int4)((int)k, j, 0, 0);
        tori[torus_base + arcs] = T;
      }
      ++arcs;
    }
  }
  *n_arcs = arcs;
  *n_tori = emit ? arcs : 0u;
}

kernel void ses_arc_count(global const float4* atoms, global const int* nbr_idx, global const float4* nbr_cap,
                          global const uint* nbr_count, global const int* atom_flags, global const uchar* nbr_dup,
                          uint maxn, uint items, float probe, global int* error_atom, global uint* torus_counts,
                          global uint* probe_counts, global uint* arc_counts) {
  OCULAR_GUARD(items);
  const uint item = (uint)get_global_id(0);
  uint nt, np, na;
  ses_circle(item, atoms, nbr_idx, nbr_cap, nbr_count, atom_flags, nbr_dup, maxn, probe, error_atom, 0,
             (global SesTorusGpu*)0, 0u, (global SesProbeGpu*)0, 0u, &nt, &np, &na);
  torus_counts[item] = nt;
  probe_counts[item] = np;
  arc_counts[item] = na;
}

kernel void ses_arc_write(global const float4* atoms, global const int* nbr_idx, global const float4* nbr_cap,
                          global const uint* nbr_count, global const int* atom_flags, global const uchar* nbr_dup,
                          uint maxn, uint items, float probe, global int* error_atom,
                          global const uint* torus_offsets, global const uint* probe_offsets,
                          global const uint* torus_counts, global const uint* probe_counts,
                          global SesTorusGpu* tori, global SesProbeGpu* probes) {
  OCULAR_GUARD(items);
  const uint item = (uint)get_global_id(0);
  if (torus_counts[item] == 0u && probe_counts[item] == 0u) return;
  uint nt, np, na;
  ses_circle(item, atoms, nbr_idx, nbr_cap, nbr_count, atom_flags, nbr_dup, maxn, probe, error_atom, 1, tori,
             torus_offsets[item], probes, probe_offsets[item], &nt, &np, &na);
}

kernel void ses_atom_status(global const uint* nbr_count, global int* atom_flags, global const uint* arc_counts,
                            uint maxn, uint n, global uint* cap_counts) {
  OCULAR_GUARD(n);
  const uint k = (uint)get_global_id(0);
  if (atom_flags[k] & 1) {
    cap_counts[k] = 0u;
    return;
  }
  const uint m = min(nbr_count[k], maxn);
  uint arcs = 0u;
  for (uint s = 0u; s < m; ++s) arcs += arc_counts[k * maxn + s];
  if (m > 0u && arcs == 0u) {
    atom_flags[k] |= 1;
    cap_counts[k] = 0u;
    return;
  }
  cap_counts[k] = m;
}

kernel void ses_atoms_write(global const float4* atoms, global const float* radii, global const float4* colors,
                            global const int* atom_ids, global const int* atom_flags, global const uint* cap_counts,
                            global const uint* cap_offsets, global const float4* nbr_cap, uint maxn, uint n,
                            global SesAtomGpu* out_atoms, global float4* out_caps) {
  OCULAR_GUARD(n);
  const uint k = (uint)get_global_id(0);
  const float4 A = atoms[k];
  const uint m = cap_counts[k], off = cap_offsets[k];
  SesAtomGpu o;
  o.center_radius = (float4)(A.xyz, radii[k]);
  o.color = (float4)(colors[k].xyz, A.w);
  o.ids = (int4)(atom_ids[k], (int)off, (int)m, atom_flags[k] & 1);
  out_atoms[k] = o;
  for (uint s = 0u; s < m; ++s) out_caps[off + s] = nbr_cap[k * maxn + s];
}

// Probe-probe overlaps: for fixed probe P the other fixed probes Q with |P - Q| < 2 p.
// Probes are sorted by their first (smallest) atom: atom a's probes are
// probe_first(a) .. probe_first(a + 1) - 1 with probe_first(a) = probe_offsets[a * maxn]
// (the scanned per-circle counts; n_probes past the last atom). Q is found once, through
// its first atom a, which lies within R_a + 2 p of P (it touches Q): the atoms of the
// grid cells within R_max + 2 p of P (`reach` cells each way).
// Pass 0 (write == 0): counts[i] = the count. Pass 1: P.atoms.w = first overlap,
// P.counts.x = count, overlap centers (xyz, 0) at offsets[i].
void ses_overlaps(uint i, global const float4* atoms, global const uint* cell_atoms, global const uint* cell_start,
                  int4 cell_dims, float4 grid_origin_inv_cell, int reach, uint n, uint maxn,
                  global const uint* probe_offsets, uint n_probes, float probe, global SesProbeGpu* probes,
                  int write, global uint* counts, global const uint* offsets, global float4* out) {
  const float3 P = probes[i].center_p.xyz;
  const float two_p = 2.0f * probe, two_p2 = two_p * two_p;
  const int3 c = clamp(convert_int3(floor((P - grid_origin_inv_cell.xyz) * grid_origin_inv_cell.w)), (int3)(0),
                       cell_dims.xyz - (int3)(1));
  uint cnt = 0u;
  const uint off = write ? offsets[i] : 0u;
  for (int cz = max(c.z - reach, 0); cz <= min(c.z + reach, cell_dims.z - 1); ++cz)
    for (int cy = max(c.y - reach, 0); cy <= min(c.y + reach, cell_dims.y - 1); ++cy) {
      const int row = cell_dims.x * (cy + cell_dims.y * cz);
      const uint q_end = cell_start[row + min(c.x + reach, cell_dims.x - 1) + 1];
      for (uint q = cell_start[row + max(c.x - reach, 0)]; q < q_end; ++q) {
        const uint a = cell_atoms[q];
        const float4 A = atoms[a];
        const float3 v = A.xyz - P;
        const float lim = A.w + two_p;
        if (dot(v, v) >= lim * lim) continue;
        const uint b0 = probe_offsets[a * maxn];
        const uint b1 = a + 1u < n ? probe_offsets[(a + 1u) * maxn] : n_probes;
        for (uint o = b0; o < b1; ++o) {
          if (o == i) continue;
          const float3 Q = probes[o].center_p.xyz;
          const float3 w = Q - P;
          if (dot(w, w) >= two_p2) continue;
          if (write) out[off + cnt] = (float4)(Q, 0.0f);
          ++cnt;
        }
      }
    }
  if (write) {
    probes[i].atoms.w = (int)off;
    probes[i].counts.x = (int)cnt;
  } else {
    counts[i] = cnt;
  }
}

kernel void ses_overlap_count(global const float4* atoms, global const uint* cell_atoms, global const uint* cell_start,
                              int4 cell_dims, float4 grid_origin_inv_cell, int reach, uint n, uint maxn,
                              global const uint* probe_offsets, uint n_probes, float probe,
                              global SesProbeGpu* probes, global uint* counts) {
  OCULAR_GUARD(n_probes);
  ses_overlaps((uint)get_global_id(0), atoms, cell_atoms, cell_start, cell_dims, grid_origin_inv_cell, reach, n, maxn,
               probe_offsets, n_probes, probe, probes, 0, counts, (global const uint*)0, (global float4*)0);
}

kernel void ses_overlap_write(global const float4* atoms, global const uint* cell_atoms, global const uint* cell_start,
                              int4 cell_dims, float4 grid_origin_inv_cell, int reach, uint n, uint maxn,
                              global const uint* probe_offsets, uint n_probes, float probe,
                              global SesProbeGpu* probes, global const uint* offsets, global float4* out) {
  OCULAR_GUARD(n_probes);
  ses_overlaps((uint)get_global_id(0), atoms, cell_atoms, cell_start, cell_dims, grid_origin_inv_cell, reach, n, maxn,
               probe_offsets, n_probes, probe, probes, 1, (global uint*)0, offsets, out);
}
