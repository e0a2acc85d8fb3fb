#include "cpu_ref/exact/ses_area.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/base/error.h"
#include "cpu_ref/exact/ses_concave_clip.h"

// Why the patches need no clipping beyond what ses_contour_buildup.h lists (A = the set
// of accessible probe centers, the complement of the open SAS balls; a surface point x is
// on the SES iff no point of A is closer than p):
//  - Convex: x = c_i + r_i u, probe q = c_i + R_i u. A point a of A with |a - x| < p would
//    have |a - c_i| < p + r_i = R_i: inside SAS ball i, not in A.
//  - Saddle, the part on the probe's side of the axis: in the meridian half-plane through
//    q (the two SAS disks centered on the axis meet at q), x lies in the triangle q c_i c_j,
//    so the angles at x toward c_i and c_j, seen from the direction of q, add up to >= pi.
//    The circle of radius p about x passes through q; its arc inside SAS disk i is centered
//    on the direction of c_i with half-width = the angle (q, x, c_i), likewise for j, so
//    the two arcs cover the whole circle and the disk B(x, p) lies in the union of the two
//    SAS disks. Rotating any 3D point of B(x, p) about the axis into this half-plane only
//    brings it closer to x, so B(x, p) is inside SAS_i union SAS_j: no point of A within p.
//  - Spindle cut: a point of the generating arc of the probe at ring angle psi beyond the
//    axis (radial s' = p cos(theta) - rho > 0 on the opposite side) has squared distance
//    p^2 - 2 s' rho (1 + cos(chi - psi - pi)) < p^2 to the probe at any other ring angle
//    chi (expand with p cos(theta) = s' + rho): covered as soon as the arc has length > 0.
//  - Concave, rolling probes of an arc that ends at this probe q0 = q(0), ring angle delta
//    toward the rest of the arc, v a direction on the probe sphere with v.t <= 0 (t the
//    arc's tangent at q0; the concave polygon lies on that side): |q0 + p v - q(delta)| < p
//    iff -v.w0 + cot(delta / 2) (v.t) > rho / p (w0 radial), whose left side increases with
//    delta on (0, 2 pi). So the union over the arc is the set for its far end, the cap of
//    the fixed probe there (which is among the overlaps when it covers anything).

namespace ocular {

namespace {

// Integrals over theta in [t0, t1] of (rho - p cos), sin (rho - p cos), cos (rho - p cos).
struct MeridianIntegrals {
  double g = 0, is = 0, ic = 0;
  void add(double rho, double p, double t0, double t1) {
    if (!(t1 > t0)) return;
    g += rho * (t1 - t0) - p * (std::sin(t1) - std::sin(t0));
    auto Fs = [&](double t) { return -rho * std::cos(t) - 0.5 * p * std::sin(t) * std::sin(t); };
    auto Fc = [&](double t) { return rho * std::sin(t) - p * (0.5 * t + 0.25 * std::sin(2 * t)); };
    is += Fs(t1) - Fs(t0);
    ic += Fc(t1) - Fc(t0);
  }
};

}  // namespace

SesArea ses_area_from_patches(const SesPatches& P, const std::vector<Vec3d>& centers,
                              const std::vector<double>& radii) {
  SesArea out;
  const size_t n = centers.size();
  const double p = P.probe_A;
  out.per_atom_A2.assign(n, 0.0);
  if (n == 0) return out;
  Vec3d O{0, 0, 0};
  for (const Vec3d& c : centers) O += c;
  O = O / double(n);
  double moment = 0;  // sum of integral (x - O).n dA
  Vec3d normal{0, 0, 0};  // sum of integral n dA: 0 for a closed surface

  // Convex patches: x = c + r u, n = u.
  for (size_t i = 0; i < n; ++i) {
    out.buried_atoms += P.buried[i];
    double r = radii[i];
    double A = P.convex_unit_area[i] * r * r;
    out.per_atom_A2[i] += A;
    out.convex_A2 += A;
    moment += r * A + dot(centers[i] - O, P.convex_unit_moment[i]) * (r * r);
    normal += P.convex_unit_moment[i] * (r * r);
  }

  // Saddle patches: probe center q = t + rho w(psi), surface x = q + p v,
  // v = sin(theta) n - cos(theta) w, outward normal -v, dA = p (rho - p cos theta) dtheta dpsi.
  // (x - O).(-v) = -p - (q - O).v, (q - O).v = sin(theta) T.n - cos(theta) (T.w + rho), T = t - O.
  for (const SesSaddle& s : P.saddles) {
    const double rho = s.ring_radius;
    MeridianIntegrals lo, hi;  // theta < 0 (atom i's half), theta > 0 (atom j's)
    double cut = rho < p ? std::acos(rho / p) : 0.0;
    lo.add(rho, p, s.theta_i, std::min(s.theta_j, -cut));
    hi.add(rho, p, std::max(s.theta_i, cut), s.theta_j);
    const double is = lo.is + hi.is, ic = lo.ic + hi.ic;
    const Vec3d T = s.ring_center - O;
    const double Tn = dot(T, s.axis), T1 = dot(T, s.e1), T2 = dot(T, s.e2);
    for (const auto& arc : s.arcs) {
      double dpsi = arc.second - arc.first;
      double W = T1 * (std::sin(arc.second) - std::sin(arc.first)) - T2 * (std::cos(arc.second) - std::cos(arc.first));
      double Ai = p * dpsi * lo.g, Aj = p * dpsi * hi.g;
      out.per_atom_A2[s.i] += Ai;
      out.per_atom_A2[s.j] += Aj;
      out.saddle_A2 += Ai + Aj;
      moment += -p * (Ai + Aj) - p * (Tn * is * dpsi - ic * (W + rho * dpsi));
      // n = -v: integral -p [axis is dpsi - ic (e1 (sin - sin) - e2 (cos - cos))].
      const Vec3d Wv = s.e1 * (std::sin(arc.second) - std::sin(arc.first)) - s.e2 * (std::cos(arc.second) - std::cos(arc.first));
      normal -= (s.axis * (is * dpsi) - Wv * ic) * p;
      ++out.saddle_patches;
    }
    out.spindle_saddles += rho < p;
  }

  // Concave patches: x = q + p u, outward normal -u: (x - O).n = -p - (q - O).u.
  // Computed in parallel, summed in index order (deterministic).
  std::vector<double> cA(P.concave.size()), cM(P.concave.size());
  std::vector<Vec3d> cN(P.concave.size());
  std::vector<double> sas(n);
  for (size_t i = 0; i < n; ++i) sas[i] = radii[i] + p;
  const ConcaveClipView view{centers, sas, P};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, P.concave.size(), 16), [&](const tbb::blocked_range<size_t>& range) {
    std::vector<Vec3d> d;
    for (size_t ci = range.begin(); ci != range.end(); ++ci) {
      const SesConcave& c = P.concave[ci];
      const size_t m = c.atoms.size();
      d.resize(m);
      for (size_t k = 0; k < m; ++k) d[k] = normalize(centers[c.atoms[k]] - c.center);
      double unit_area = 0;
      Vec3d unit_mom{0, 0, 0};
      if (c.clipped()) {
        // Clipped by moving probes: integrated (cpu_ref/exact/ses_concave_clip.h).
        ConcaveIntegral ci_ = clipped_concave_integral(view, c);
        unit_area = ci_.unit_area;
        unit_mom = ci_.unit_moment;
      } else if (c.overlaps.empty()) {
        // Fan of geodesic triangles (Van Oosterom & Strackee); moment = 1/2 sum over the
        // edges of (edge angle) * (unit normal of the edge's great circle).
        for (size_t f = 1; f + 1 < m; ++f) {
          const Vec3d &a = d[0], &b = d[f], &e = d[f + 1];
          double det = dot(a, cross(b, e));
          unit_area += 2 * std::atan2(det, 1 + dot(a, b) + dot(b, e) + dot(e, a));
        }
        for (size_t k = 0; k < m; ++k) {
          Vec3d x = cross(d[k], d[(k + 1) % m]);
          double sx = length(x);
          if (sx > 0) unit_mom += x * (0.5 * std::atan2(sx, dot(d[k], d[(k + 1) % m])) / sx);
        }
      } else {
        // The polygon is the sphere minus the hemispheres beyond its edges; minus the caps
        // inside the overlapping probes' balls (radical plane at half the distance).
        CapRegion reg = exposed_region(concave_region_caps(view, c));
        unit_area = reg.area;
        unit_mom = reg.moment;
      }
      unit_area = std::max(0.0, unit_area);
      cA[ci] = unit_area * p * p;
      cM[ci] = -p * cA[ci] - dot(c.center - O, unit_mom) * (p * p);
      cN[ci] = unit_mom * (-p * p);
    }
  });
  for (size_t ci = 0; ci < P.concave.size(); ++ci) {
    const SesConcave& c = P.concave[ci];
    for (uint32_t a : c.atoms) out.per_atom_A2[a] += cA[ci] / double(c.atoms.size());
    out.concave_A2 += cA[ci];
    moment += cM[ci];
    normal += cN[ci];
    ++out.concave_patches;
    out.overlapping_probes += !c.overlaps.empty();
    out.clipped_probes += c.clipped();
    out.cocircular_probes += c.atoms.size() > 3;
  }
  for (double a : out.per_atom_A2) out.total_A2 += a;
  out.volume_A3 = moment / 3;
  out.normal_integral_A2 = normal;
  return out;
}

SesArea ses_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe_A) {
  SesPatches P = ses_contour_buildup(centers, radii, probe_A);
  SesArea a = ses_area_from_patches(P, centers, radii);
  // Closure: a hole or a patch counted twice would make the volume wrong; refuse it.
  const double open = length(a.normal_integral_A2);
  if (!(open <= 1e-7 * std::max(1.0, a.total_A2)))
    throw InputError("ses: internal check failed: the patches do not close (the normal integrates to " +
                     std::to_string(open) + " A^2 of " + std::to_string(a.total_A2) + " A^2); please report");
  return a;
}

}  // namespace ocular
