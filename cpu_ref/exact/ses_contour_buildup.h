// Patch decomposition of the analytic Solvent Excluded Surface (Richards 1977; Connolly
// 1983) by Contour-Buildup (Totrov & Abagyan 1996; as parallelized by Lindow et al. 2010).
// Double precision, TBB over atoms. Atom i: center c_i, van der Waals radius r_i; probe p;
// SAS sphere radius R_i = r_i + p.
//
//  1. Neighbors from a uniform grid (cell 2 r_max + 2 p). On the unit sphere of SAS sphere
//     i, neighbor j covers the open cap {x : x.n_ij > a_ij}, a_ij = (R_i^2 + d^2 - R_j^2) /
//     (2 R_i d). Circles inside another cap are dropped; a_ij <= -1: atom i is buried.
//  2. The exposed arcs of each circle (outside every other cap) are found per circle from
//     the crossing points with all other circles (exposed_region, cpu_ref/exact/cap_region.h). The exposed
//     region of SAS sphere i, scaled by r_i / R_i, is the convex patch of atom i.
//  3. Circle (i, j), i < j, is the path of the probe center rolling over i and j: ring
//     center c_i + R_i a_ij n_ij, radius rho = R_i sqrt(1 - a_ij^2), axis n_ij. Its
//     exposed arcs (angle intervals in the frame e1, e2 of the circle) are the saddle
//     (toroidal) patches; a circle without crossings is a full ring (isolated pair).
//  4. A crossing point of circles (i, j) and (i, k) outside every other cap is a fixed
//     probe position touching i, j, k (a concave spherical triangle). Found on the sphere
//     of the lowest index only. Cocircular arrangements (the point lies on further SAS
//     spheres within 1e-12 of the unit sphere): all touching atoms form one concave
//     spherical polygon, emitted once, by the smallest three indices of the touching set.
//  5. Probe-probe overlaps: for each fixed probe the other fixed probes closer than 2 p
//     (their balls cut caps off its concave polygon; see ses_area.h for how they count).
//
// Singularities handled (see ses_area.h for the area formulas):
//  - spindle tori (rho < p): the saddle is cut at the two cusps on the axis. Exact: every
//    point of a probe's generating arc beyond the axis lies strictly inside the ball of
//    every other probe position on the same ring, so any arc of positive length removes it.
//  - concave polygon minus the balls of overlapping fixed probes (any number, overlapping
//    each other or not, crossing the polygon's edges or not): exact, by the arcs of the
//    caps and of the edges. The probes rolling along an arc that ends at this probe cover
//    on this polygon exactly the cap of the arc's other fixed end (shown in ses_area.cpp),
//    so the fixed-probe caps are also what those rolling probes remove.
//  - convex and saddle (the part not beyond a cusp) patches are never inside any probe
//    ball (shown in ses_area.cpp), so they need no clipping.
//  - a probe rolling along an arc that does NOT end at this probe, or rolling freely on an
//    SAS sphere, that enters the polygon outside the fixed-probe caps: the boundary is a
//    sphere-torus curve (or a circle) of a moving probe; such patches get the arcs and
//    faces within reach (SesConcave::clip_arcs, clip_faces) and are integrated
//    (cpu_ref/exact/ses_concave_clip.h). Detection: probe positions sampled along each arc
//    within 2 p (9 per window, each one's clip cap tested exactly against the polygon) and
//    42 points per fan triangle of the polygon against every arc and face; an intrusion
//    thinner than both samplings is missed. No real clip was met in 60,000 random 14-atom
//    clusters (probes 1 - 8 A) nor on 1CRN, 1UBQ, 1TII, 1AF6 with hydrogens (probes 1.4,
//    2.0 A): the detection, conservative, flagged 7 patches of the clusters and 3 of 1AF6,
//    whose integrals equal their closed forms. The configurations once refused as such
//    were a phantom saddle of a buried atom, a bug of the union of caps (cap_region.cpp:
//    two caps larger than hemispheres read as disjoint), fixed. The integration is tested
//    with an artificial probe path (tests/exact/ses_stress_test.cpp).
// Detected and refused (InputError naming the atoms): a fixed-probe ball that reaches the
// non-cusp part of a polygon edge (impossible by the argument above; a consistency check at
// 7 points per edge).
// Precision: fixed probes closer than ~1e-6 A (nearly cocircular atoms) get a cap axis
// from the difference of two absolute positions; the area error is then about
// p^2 * 1e-16 * |coordinates| / distance, negligible unless both are extreme.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "cpu_ref/exact/cap_region.h"
#include "common/base/vec3.h"

namespace ocular {

struct SesSaddle {
  uint32_t i = 0, j = 0;  // i < j
  Vec3d ring_center, axis, e1, e2;  // axis = (c_j - c_i) / d; e2 = axis x e1
  double ring_radius = 0;           // rho
  double theta_i = 0, theta_j = 0;  // meridian angles of the contacts (see ses_area.cpp)
  std::vector<std::pair<double, double>> arcs;  // exposed angle intervals of the ring
};

struct SesConcave {
  Vec3d center;                  // probe center
  std::vector<uint32_t> atoms;   // touching atoms, counterclockwise seen from outside the probe sphere
  std::vector<uint32_t> overlaps;  // indices (into SesPatches::concave) of fixed probes closer than 2 p
  // Clipped by moving probes (cpu_ref/exact/ses_concave_clip.h): the arcs (saddle index, arc
  // index) and faces (atoms) within reach; both empty for a regular patch.
  std::vector<std::pair<uint32_t, uint32_t>> clip_arcs;
  std::vector<uint32_t> clip_faces;
  bool clipped() const { return !clip_arcs.empty() || !clip_faces.empty(); }
};

struct SesPatches {
  double probe_A = 0;
  std::vector<uint8_t> buried;            // per atom: SAS sphere fully inside others (no convex patch)
  std::vector<double> convex_unit_area;   // per atom: exposed area of the unit SAS sphere
  std::vector<Vec3d> convex_unit_moment;  // per atom: integral of x dA over it
  // Per non-buried atom i: the atoms whose SAS spheres cut its own (its caps), in CSR form:
  // cutting[cutting_begin[i] .. cutting_begin[i + 1]), increasing.
  std::vector<uint32_t> cutting_begin;    // n + 1 entries
  std::vector<uint32_t> cutting;
  std::vector<SesSaddle> saddles;         // circles with exposed arcs, sorted by (i, j)
  std::vector<SesConcave> concave;        // sorted by their atom triple
  // Wall time per stage (s): neighbor grid; per atom (TBB): neighbors, caps, exposed arcs,
  // saddles and fixed probes; gathering the per-atom results; probe-probe overlaps and the
  // singularity checks.
  struct Timings {
    double grid_s = 0, atoms_s = 0, gather_s = 0, overlaps_s = 0;
  } timings;
  size_t spindle_saddles = 0;             // saddles with rho < p
  size_t cocircular_probes = 0;           // fixed probes touching more than 3 atoms
};

// Throws InputError naming the index for a non-finite center or radius, a radius <= 0, a
// probe radius < 0 or non-finite, or arrays of different sizes; and for the impossible
// case listed above (naming the atoms).
SesPatches ses_contour_buildup(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe_A);

}  // namespace ocular
