// Exact surface area of a union of spheres: per sphere, the area of the part of its
// surface that lies inside no other sphere (van der Waals surface with atomic radii,
// solvent-accessible surface with radii + probe). Double precision throughout.
//
// Method (per sphere i, radius r, all geometry relative to its center c_i; steps 3-4 are
// cpu_ref/exact/cap_region.h, shared with the SES Contour-Buildup):
//  1. Neighbors j with |c_j - c_i| < r + r_j come from a uniform grid (cell 2 r_max,
//     O(n) for molecular inputs); spheres are processed in parallel (TBB).
//  2. On the unit sphere, neighbor j covers the open cap {x : x.n_j > a_j}, with
//     n_j = (c_j - c_i)/d and a_j = (r^2 + d^2 - r_j^2) / (2 r d). a_j <= -1: sphere i
//     lies inside sphere j (area 0). a_j >= 1: no cut (j is inside i, or they touch).
//  3. The exposed region R is the sphere minus the union of the caps. Its boundary is
//     made of arcs of the cap circles x.n_j = a_j that lie inside no other cap. For each
//     pair of circles the two crossing points are computed once, and both circles use the
//     same points as the ends of the interval the other cap covers, so the arcs of all
//     circles meet exactly (to rounding) at shared vertices.
//  4. Area by Stokes' theorem with one global 1-form (no Euler characteristic, no tracing
//     of boundary loops, no pairing of arcs at vertices). Pick a point S on the unit
//     sphere far from every circle, N = -S, and
//         w = (x cross dx) . N / (1 + x . N),   dw = dA on the sphere minus {S}
//     (w = (1 - cos phi) d lambda in polar coordinates about N). Then
//         Area(R) = sum over boundary arcs (R on the left) of  integral of w
//                   + 4 pi [S lies in R].
//     On circle j parametrized x(t) = a n + s (e1 cos t + e2 sin t), s = sqrt(1 - a^2),
//     with N = nu n + rho (e1 cos t0 + e2 sin t0), the integrand is exactly
//         -a + (a + nu) / (P + Q cos(t - t0)),  P = 1 + a nu,  Q = s rho,
//     with P^2 - Q^2 = (a + nu)^2, whose antiderivative is
//         F(t) = -a t + sign(a + nu) * 2 atan(k tan((t - t0)/2)),
//         k = |a + nu| / (P + Q)   (continued across the branches of tan).
//     An exposed interval [t1, t2] of circle j (counterclockwise about n_j) is
//     traversed from t2 to t1 (cap on the right, R on the left): -(F(t2) - F(t1)).
//     Each arc's term depends on that arc only, so several circles through one point
//     (a ring of spheres, symmetric clusters) need no special case: an error of a few
//     ulps in where two arcs end changes the sum by the integral over that sliver only.
//  5. Degenerate cases, all deterministic: a sphere with no neighbors has 4 pi r^2;
//     identical centers and radii: the lower index keeps its surface, the higher is
//     buried (so the union is counted once); identical centers, different radii: the
//     smaller is buried; circles that coincide (same n and a, up to 1e-12), e.g. from
//     duplicated neighbors: the lower index's circle bounds, the other is dropped;
//     tangent spheres (d = r + r_j, or internally tangent) do not cut; circles that do not
//     cross are either inside another cap (no arc) or fully exposed.
//
// Precision: per sphere, the absolute error is a small multiple of 1e-15 * 4 pi r^2 times
// the number of boundary arcs for well-conditioned inputs (tests check closed forms to
// 1e-12 relative). Where two circles are tangent to within ~1e-8 rad, crossing points are
// ill-conditioned (square root of the rounding error), and the error is bounded by the
// area of the sliver between them (far below 1e-12 * 4 pi r^2 in practice). Coordinates
// are used relative to each sphere's center, so an offset of the whole input by 1e5 A costs
// only the rounding of the inputs themselves. Per-sphere areas are clamped to
// [0, 4 pi r^2]; no result is ever NaN. The total is summed in index order
// (deterministic for any thread count).
#pragma once
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

struct SphereUnionArea {
  std::vector<double> per_sphere_A2;  // exposed area of each sphere, A^2
  double total_A2 = 0;                // sum of per_sphere_A2 (area of the union's surface)
};

// centers[i] and radii[i] (A) describe sphere i. Throws InputError (naming the index) on a
// non-finite center or radius, a radius <= 0, or arrays of different sizes. Empty input
// gives an empty result with total 0.
SphereUnionArea sphere_union_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii);

}  // namespace ocular
