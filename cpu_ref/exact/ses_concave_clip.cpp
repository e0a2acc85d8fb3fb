#include "cpu_ref/exact/ses_concave_clip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "cpu_ref/exact/cap_region.h"
#include "common/base/error.h"
#include "common/base/math.h"

namespace ocular {

namespace {

constexpr double kTwoPi = 2 * kPi;

double wrap_2pi(double t) {
  t = std::fmod(t, kTwoPi);
  return t < 0 ? t + kTwoPi : t;
}

// Distance from x to the exposed face of the SAS sphere (center c, radius R); HUGE_VAL where
// it is not below `bound` (then the exposure is not tested) or where the radial projection y
// is covered (`covered(y)`: inside a cutting SAS ball; a point on a circle counts as
// exposed: there the arc gives the same distance).
template <class Covered>
double exposed_face_distance(const Vec3d& c, double R, const Vec3d& x, double bound, Covered covered) {
  const Vec3d dx = x - c;
  const double l = length(dx);
  if (!(l > 0)) return R;
  if (!(std::fabs(l - R) < bound)) return HUGE_VAL;
  return covered(c + dx * (R / l)) ? HUGE_VAL : std::fabs(l - R);
}

// The polygon of a concave patch on its unit sphere: contact directions and inward edge
// normals (the inside is dot(u, m_k) >= 0 for every edge k).
struct Polygon {
  std::vector<Vec3d> d, m;
};

Polygon polygon_from_corners(std::vector<Vec3d> corners) {
  Polygon poly;
  poly.d = std::move(corners);
  const size_t n = poly.d.size();
  for (size_t k = 0; k < n; ++k) poly.m.push_back(normalize(cross(poly.d[k], poly.d[(k + 1) % n])));
  return poly;
}

Polygon polygon_of(const ConcaveClipView& v, const SesConcave& c) {
  std::vector<Vec3d> d;
  for (uint32_t a : c.atoms) d.push_back(normalize(v.centers[a] - c.center));
  return polygon_from_corners(std::move(d));
}

// Cosine of the angular distance from unit vector a to the polygon (1 inside): the
// largest cosine to its points, without an inverse trigonometric function.
double cos_to_polygon(const Polygon& poly, const Vec3d& a) {
  bool inside = true;
  for (const Vec3d& m : poly.m) inside = inside && dot(a, m) >= 0;
  if (inside) return 1;
  double best = -1;
  const size_t n = poly.d.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec3d &d0 = poly.d[k], &d1 = poly.d[(k + 1) % n], &m = poly.m[k];
    const Vec3d f = a - m * dot(a, m);  // toward the nearest point of the edge's great circle
    const double lf = length(f);
    // On the edge iff between d0 and d1 (both cross products along m); cos = |f| there.
    if (lf > 0 && dot(cross(d0, f), m) >= 0 && dot(cross(f, d1), m) >= 0) best = std::max(best, lf);
    best = std::max({best, dot(a, d0), dot(a, d1)});
  }
  return best;
}

// Distance from q + r to the polygon of the probe sphere |x - q| = p (vertex caps ignored):
// by the law of cosines with the polygon's nearest direction.
double polygon_distance(const Polygon& poly, const Vec3d& r, double p) {
  const double d = length(r);
  if (!(d > 0)) return p;
  const double cmax = cos_to_polygon(poly, r / d);
  return std::sqrt(std::max(0.0, d * d + p * p - 2 * d * p * cmax));
}

// Area, moment (in the local frame e1, e2, z) accumulated along meridians.
using Quad = std::array<double, 4>;

Quad add(const Quad& a, const Quad& b, double s = 1) {
  return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]};
}

struct MeridianIntegrator {
  const ConcaveClipFeatures& features;
  const Polygon& poly;
  Vec3d z, e1, e2;
  double p = 0, threshold = 0;
  size_t evaluations = 0;
  std::string atoms_text;
  static constexpr size_t kBudget = 20000000;

  // > 0 where the point is kept by the vertex caps but clipped by an arc or a face.
  double h(const Vec3d& e, double theta) {
    if (++evaluations > kBudget)
      throw InputError("ses: the clipped concave patch of the probe touching atoms " + atoms_text +
                       " did not converge in " + std::to_string(kBudget) + " evaluations");
    const Vec3d x = (z * std::cos(theta) + e * std::sin(theta)) * p;
    return std::min(features.vertex_distance(x) - threshold, threshold - features.moving_distance(x));
  }

  // Integral of sin(theta) (1, u) over the part of the meridian at azimuth phi that the
  // vertex caps keep and an arc or a face clips.
  Quad operator()(double phi) {
    const double cp = std::cos(phi), sp = std::sin(phi);
    const Vec3d e = e1 * cp + e2 * sp;
    double tmax = kPi;
    for (const Vec3d& m : poly.m) tmax = std::min(tmax, std::atan2(dot(m, z), -dot(m, e)));
    Quad out{0, 0, 0, 0};
    auto keep = [&](double a, double b) {
      if (!(b > a)) return;
      const double area = std::cos(a) - std::cos(b);
      const double ie = 0.5 * (b - a) - 0.25 * (std::sin(2 * b) - std::sin(2 * a));  // sin^2
      const double iz = 0.5 * (std::sin(b) * std::sin(b) - std::sin(a) * std::sin(a));  // sin cos
      out = add(out, Quad{area, ie * cp, ie * sp, iz});
    };
    // Crossings of h = 0 on [0, tmax]: a coarse grid, then Lipschitz subdivision
    // (|dh/dtheta| <= p, so [a, b] holds no zero if |h(a)| + |h(b)| >= p (b - a)), down to
    // kMinWidth; a sign change is refined to 1e-14 rad.
    crossings.clear();
    constexpr int kGrid = 16;
    double ta = 0, ha = h(e, 0);
    const bool kept0 = ha >= 0;
    for (int g = 1; g <= kGrid; ++g) {
      const double tb = tmax * g / kGrid, hb = h(e, tb);
      isolate(e, ta, ha, tb, hb, 0);
      ta = tb;
      ha = hb;
    }
    bool kept = kept0;
    double from = 0;
    for (double tc : crossings) {
      if (kept) keep(from, tc);
      from = tc;
      kept = !kept;
    }
    if (kept) keep(from, tmax);
    return out;
  }

  std::vector<double> crossings;
  static constexpr double kMinWidth = 1e-7;

  // Regula falsi with the Illinois modification on a sign change; bisection steps keep it
  // bracketed when it stalls.
  double refine(const Vec3d& e, double a, double ha, double b, double hb) {
    int side = 0;
    for (int it = 0; it < 100 && b - a > 1e-14; ++it) {
      double m = (std::isfinite(ha) && std::isfinite(hb)) ? (a * hb - b * ha) / (hb - ha) : 0.5 * (a + b);
      if (!(m > a && m < b) || it % 8 == 7) m = 0.5 * (a + b);
      const double hm = h(e, m);
      if ((hm >= 0) == (ha >= 0)) {
        a = m;
        ha = hm;
        if (side == -1) hb *= 0.5;
        side = -1;
      } else {
        b = m;
        hb = hm;
        if (side == 1) ha *= 0.5;
        side = 1;
      }
      if (hm == 0) return m;
    }
    return 0.5 * (a + b);
  }

  void isolate(const Vec3d& e, double a, double ha, double b, double hb, int depth) {
    if ((ha >= 0) == (hb >= 0)) {
      // No crossing, or an even number: none if the Lipschitz bound excludes a zero (also
      // where no feature applies, h = +inf); a pair thinner than kMinWidth is not resolved.
      if (std::fabs(ha) + std::fabs(hb) >= p * (b - a) || b - a < kMinWidth || depth >= 60) return;
    } else if (b - a < 1e-3 || depth >= 100) {
      crossings.push_back(refine(e, a, ha, b, hb));
      return;
    }
    const double m = 0.5 * (a + b), hm = h(e, m);
    isolate(e, a, ha, m, hm, depth + 1);
    isolate(e, m, hm, b, hb, depth + 1);
  }
};

// Adaptive Simpson on [a, b] for the 4-vector, error control on all components.
template <class F>
Quad simpson(F& f, double a, double b, const Quad& fa, const Quad& fm, const Quad& fb, const Quad& whole, double tol,
             int depth) {
  // tol is per unit of azimuth: halving the interval halves the allowed error.
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const Quad flm = f(lm), frm = f(rm);
  const double h = (b - a) / 12;
  Quad left, right;
  for (int k = 0; k < 4; ++k) {
    left[k] = h * (fa[k] + 4 * flm[k] + fm[k]);
    right[k] = h * (fm[k] + 4 * frm[k] + fb[k]);
  }
  double err = 0;
  for (int k = 0; k < 4; ++k) err = std::max(err, std::fabs(left[k] + right[k] - whole[k]));
  if (depth <= 0 || err <= 15 * tol * (b - a)) {
    Quad s = add(left, right);
    for (int k = 0; k < 4; ++k) s[k] += (left[k] + right[k] - whole[k]) / 15;
    return s;
  }
  return add(simpson(f, a, m, fa, flm, fm, left, tol, depth - 1),
             simpson(f, m, b, fm, frm, fb, right, tol, depth - 1));
}

}  // namespace

ConcaveClipFeatures::ConcaveClipFeatures(const ConcaveClipView& v, const SesConcave& c)
    : p_(v.patches.probe_A), threshold_(v.patches.probe_A * (1 - kConcaveClipTolerance)) {
  const Vec3d q = c.center;
  for (uint32_t o : c.overlaps) vertices_.push_back(v.patches.concave[o].center - q);
  for (const auto& [s, k] : c.clip_arcs) add_arc(v, q, s, k);
  for (uint32_t a : c.clip_faces) add_face(v, q, a);
}

void ConcaveClipFeatures::add_arc(const ConcaveClipView& v, const Vec3d& q, uint32_t saddle, uint32_t arc) {
  const SesSaddle& s = v.patches.saddles[saddle];
  const double t1 = s.arcs[arc].first, t2 = s.arcs[arc].second;
  arcs_.push_back({s.ring_center - q, s.axis, s.e1, s.e2, s.ring_radius, t1, t2,
                   s.e1 * std::cos(t1) + s.e2 * std::sin(t1), s.e1 * std::cos(t2) + s.e2 * std::sin(t2)});
}

void ConcaveClipFeatures::add_face(const ConcaveClipView& v, const Vec3d& q, uint32_t a) {
  const SesPatches& P = v.patches;
  Face f{v.centers[a] - q, v.sas_radii[a], uint32_t(cutting_.size()), 0};
  for (uint32_t k = P.cutting_begin[a]; k < P.cutting_begin[a + 1]; ++k) {
    const uint32_t b = P.cutting[k];
    cutting_.push_back({v.centers[b] - q, v.sas_radii[b] * v.sas_radii[b]});
  }
  f.cut_end = uint32_t(cutting_.size());
  faces_.push_back(f);
}

// Distance to the probe path of one exposed ring arc; HUGE_VAL where the nearest point of
// the ring lies outside the arc (then an end, a vertex, is nearer).
double ConcaveClipFeatures::arc_distance(const Arc& a, const Vec3d& x, double bound) const {
  const Vec3d rel = x - a.center;
  const double z = dot(rel, a.axis);
  const Vec3d pr = rel - a.axis * z;
  const double sr = length(pr);
  if (!(sr > 0)) return std::sqrt(z * z + a.rho * a.rho);  // on the axis: every ring point is nearest
  const double d2 = z * z + (sr - a.rho) * (sr - a.rho);  // to the whole ring
  if (!(d2 < bound * bound)) return HUGE_VAL;  // no nearer than the bound: the azimuth is not needed
  // Within the arc's azimuths [t1, t2] (e1, e2, axis right-handed: sin(psi - t) is the
  // axis component of u(t) x pr), by signs instead of an angle: an arc of at most pi holds
  // the directions after its start and before its end; a longer one all but those strictly
  // inside its complement (shorter than pi).
  const double len = a.t2 - a.t1;
  const double after_start = dot(cross(a.u1, pr), a.axis), before_end = dot(cross(pr, a.u2), a.axis);
  const bool inside = len >= kTwoPi ? true
                      : len <= kPi  ? after_start >= 0 && before_end >= 0
                                    : !(after_start < 0 && before_end < 0);
  return inside ? std::sqrt(d2) : HUGE_VAL;
}

double ConcaveClipFeatures::face_distance(const Face& f, const Vec3d& x, double bound) const {
  return exposed_face_distance(f.center, f.R, x, bound, [&](const Vec3d& y) {
    for (uint32_t k = f.cut_begin; k < f.cut_end; ++k)
      if (length2(y - cutting_[k].first) < cutting_[k].second) return true;
    return false;
  });
}

double ConcaveClipFeatures::vertex_distance(const Vec3d& x) const {
  double best = HUGE_VAL;
  for (const Vec3d& o : vertices_) best = std::min(best, length(x - o));
  return best;
}

double ConcaveClipFeatures::moving_distance(const Vec3d& x, double bound) const {
  double best = bound;
  for (const Arc& a : arcs_) best = std::min(best, arc_distance(a, x, best));
  for (const Face& f : faces_) best = std::min(best, face_distance(f, x, best));
  return best < bound ? best : HUGE_VAL;
}

std::vector<std::pair<Vec3d, double>> ConcaveClipFeatures::moving_support() const {
  std::vector<std::pair<Vec3d, double>> caps;
  const double p = p_;
  // A ball of radius b about y (|y| = D from q) meets the sphere |x| = p in the cap about
  // y / D of cosine (D^2 + p^2 - b^2) / (2 p D).
  auto add_ball = [&](const Vec3d& y, double b) {
    const double D = length(y);
    if (!(D < p + b)) return;
    if (!(D > 0) || D + p <= b) { caps.push_back({Vec3d{0, 0, 1}, kPi}); return; }
    const double cs = (D * D + p * p - b * b) / (2 * p * D);
    caps.push_back({y / D, std::acos(std::clamp(cs, -1.0, 1.0))});
  };
  for (const Face& f : faces_) add_ball(f.center, f.R + p);  // |x - c| < R + p
  for (const Arc& a : arcs_) {
    // Samples dt apart: every probe position lies within rho dt / 2 of one of them.
    const double len = a.t2 - a.t1;
    const int n = std::max(1, int(std::ceil(len * a.rho / (0.1 * p))));
    const double dt = len / n;
    for (int k = 0; k <= n; ++k) {
      const double t = a.t1 + dt * k;
      add_ball(a.center + (a.e1 * std::cos(t) + a.e2 * std::sin(t)) * a.rho, p + 0.5 * a.rho * dt);
    }
  }
  return caps;
}

std::vector<SphereCap> concave_vertex_caps(const ConcaveClipView& v, const SesConcave& c) {
  const double p = v.patches.probe_A;
  std::vector<SphereCap> caps;
  for (uint32_t o : c.overlaps) {
    const Vec3d D = v.patches.concave[o].center - c.center;
    const double d = length(D);
    caps.push_back({D / d, d / (2 * p)});
  }
  return caps;
}

std::vector<SphereCap> concave_region_caps(const ConcaveClipView& v, const SesConcave& c) {
  std::vector<SphereCap> caps;
  for (const Vec3d& m : polygon_of(v, c).m) caps.push_back({-m, 0.0});
  for (const SphereCap& vc : concave_vertex_caps(v, c)) caps.push_back(vc);
  return caps;
}

ConcaveIntegral clipped_concave_integral(const ConcaveClipView& v, const SesConcave& c) {
  const Polygon poly = polygon_of(v, c);
  const double p = v.patches.probe_A;
  // The polygon minus the vertex caps, exactly (as for a regular patch).
  const CapRegion closed = exposed_region(concave_region_caps(v, c));
  Vec3d zs{0, 0, 0};
  for (const Vec3d& d : poly.d) zs += d;
  const ConcaveClipFeatures features(v, c);
  MeridianIntegrator f{features, poly, normalize(zs), {}, {}, p, p * (1 - kConcaveClipTolerance), 0, {}, {}};
  for (size_t k = 0; k < c.atoms.size(); ++k) f.atoms_text += (k ? ", " : "") + std::to_string(c.atoms[k]);
  f.e1 = cap_frame_e1(f.z);
  f.e2 = cross(f.z, f.e1);
  // The azimuths the clip can reach: the union of the support caps' azimuth ranges.
  std::vector<std::pair<double, double>> ranges;
  bool full = false;
  for (const auto& [axis, rad] : features.moving_support()) {
    const double th = std::acos(std::clamp(dot(axis, f.z), -1.0, 1.0));
    if (th <= rad || th >= kPi - rad) { full = true; break; }
    const double half = std::asin(std::min(1.0, std::sin(rad) / std::sin(th)));
    const double mid = std::atan2(dot(axis, f.e2), dot(axis, f.e1));
    double lo = wrap_2pi(mid - half);
    double hi = lo + 2 * half;
    if (hi > kTwoPi) { ranges.push_back({0, hi - kTwoPi}); hi = kTwoPi; }
    ranges.push_back({lo, hi});
  }
  if (full) ranges.assign(1, {0, kTwoPi});
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& r : ranges)
    if (!merged.empty() && r.first <= merged.back().second) merged.back().second = std::max(merged.back().second, r.second);
    else merged.push_back(r);
  // The vertices' azimuths split the ranges: the meridian's end moves to another edge there.
  std::vector<double> cuts;
  for (const Vec3d& d : poly.d) cuts.push_back(wrap_2pi(std::atan2(dot(d, f.e2), dot(d, f.e1))));
  constexpr double kTol = 1e-11;  // of the unit sphere's area, per patch
  Quad removed{0, 0, 0, 0};
  for (const auto& [lo, hi] : merged) {
    std::vector<double> pts{lo, hi};
    for (double t : cuts)
      if (t > lo && t < hi) pts.push_back(t);
    std::sort(pts.begin(), pts.end());
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      // Eight pieces first, so that a clip between the samples of one Simpson step is seen.
      constexpr int kPieces = 8;
      const double a = pts[k], b = pts[k + 1];
      if (!(b > a)) continue;
      for (int j = 0; j < kPieces; ++j) {
        const double pa = a + (b - a) * j / kPieces, pb = a + (b - a) * (j + 1) / kPieces;
        const Quad fa = f(pa), fb = f(pb), fm = f(0.5 * (pa + pb));
        Quad whole;
        for (int q = 0; q < 4; ++q) whole[q] = (pb - pa) / 6 * (fa[q] + 4 * fm[q] + fb[q]);
        removed = add(removed, simpson(f, pa, pb, fa, fm, fb, whole, kTol / kTwoPi, 30));
      }
    }
  }
  ConcaveIntegral out;
  out.unit_area = std::max(0.0, closed.area - removed[0]);
  out.unit_moment = closed.moment - (f.e1 * removed[1] + f.e2 * removed[2] + f.z * removed[3]);
  out.evaluations = f.evaluations;
  return out;
}

namespace {

bool window_may_reach(const Vec3d& ring_center, const Vec3d& e1, const Vec3d& e2, double rho, double lo, double hi,
                      const Polygon& poly, double p) {
  // h(psi): the distance from the probe at psi to the polygon, minus p; rho-Lipschitz in psi
  // (the distance is 1-Lipschitz in the position, which moves at speed rho). On [a, b] its
  // minimum is at least (h(a) + h(b) - rho (b - a)) / 2.
  auto h = [&](double psi) {
    const Vec3d r = ring_center + (e1 * std::cos(psi) + e2 * std::sin(psi)) * rho;
    return length(r) > 0 ? polygon_distance(poly, r, p) - p : -p;
  };
  const double margin = 1e-9 * p;
  struct Span { double a, b, ha, hb; int depth; };
  Span stack[64];
  int top = 0;
  stack[top++] = {lo, hi, h(lo), h(hi), 0};
  if (!(stack[0].ha > margin && stack[0].hb > margin)) return true;
  while (top > 0) {
    const Span sp = stack[--top];
    if ((sp.ha + sp.hb - rho * (sp.b - sp.a)) / 2 > margin) continue;  // proven on this span
    if (sp.depth >= 24 || top + 2 > 64) return true;
    const double mid = 0.5 * (sp.a + sp.b), hm = h(mid);
    if (!(hm > margin)) return true;
    stack[top++] = {sp.a, mid, sp.ha, hm, sp.depth + 1};
    stack[top++] = {mid, sp.b, hm, sp.hb, sp.depth + 1};
  }
  return false;
}

// The barycentric grid of a polygon (fan triangles from corner 0, N = 8), its corners
// left out (contacts), on the unit sphere; `visit(u)` for each point.
template <class Visit>
void polygon_grid(const Polygon& poly, Visit visit) {
  constexpr int N = 8;
  for (size_t fan = 1; fan + 1 < poly.d.size(); ++fan)
    for (int a = 0; a <= N; ++a)
      for (int b = 0; a + b <= N; ++b) {
        const int w = N - a - b;
        if (a == N || b == N || w == N) continue;
        visit(normalize(poly.d[0] * double(a) + poly.d[fan] * double(b) + poly.d[fan + 1] * double(w)));
      }
}

// The patch of probe q touching three atoms, in the system of those three atoms alone:
// whether no point of its boundary (their SAS union's) comes within p of the polygon but q
// itself. Every SAS point of the whole molecule lies outside the three SAS balls, so it is
// at least as far from a polygon point inside their union as that union's boundary is:
// when this holds, nothing of the molecule clips the patch. The boundary's features:
//  - the other point q' where the three SAS spheres meet (q mirrored through the plane of
//    the centers): the polygon's nearest point to it, exactly;
//  - the three ring arcs, each from q to q' outside the third ball: when every polygon point
//    lies, about the ring's axis, in the wedge that the third ball covers (tested exactly
//    below), the distance along the exposed arc is least at its ends q and q';
//  - the three faces: at the polygon grid (the detection's), a point whose radial
//    projection onto an own SAS sphere lies within p must have it covered by one of the
//    other two balls, and every grid point must lie inside the union.
// False where any of these fails (then the molecule's own features decide), and for
// collinear or cocircular atoms.
bool unclipped_by_own_atoms(const ConcaveClipView& v, const SesConcave& c, const Polygon& poly,
                            const std::vector<SphereCap>& vcaps) {
  if (c.atoms.size() != 3) return false;
  const double p = v.patches.probe_A;
  const Vec3d q = c.center;
  Vec3d C[3];
  double R[3];
  for (int l = 0; l < 3; ++l) C[l] = v.centers[c.atoms[l]] - q, R[l] = v.sas_radii[c.atoms[l]];  // relative to q
  const Vec3d nrm = cross(C[1] - C[0], C[2] - C[0]);
  const double ln = length(nrm);
  if (!(ln > 1e-12)) return false;
  const Vec3d n = nrm / ln;
  const Vec3d qp = n * (2 * dot(C[0], n));  // q' - q: q mirrored through the plane of the centers
  const double D = length(qp);
  if (!(D > 1e-9 * p)) return false;  // q in the plane: q' = q
  // q' within p of the polygon: fine where it is one of the fixed probes whose caps the
  // patch loses anyway (the polygon outside its cap is at least p from it).
  bool qp_is_a_vertex = false;
  for (uint32_t o : c.overlaps)
    qp_is_a_vertex = qp_is_a_vertex || length(v.patches.concave[o].center - q - qp) <= 1e-9 * p;
  if (!qp_is_a_vertex && !(polygon_distance(poly, qp, p) > p * (1 + 1e-9))) return false;
  // Each ring (atoms a, b; third t): the polygon within the wedge about the axis that ball t
  // covers, from the half-plane of q to that of q' through the third center. A plane through
  // the axis with unit normal w (toward the third atom) has the polygon's point q + p u on
  // its inner side iff u.w >= -(q - o).w / p, i.e. iff the polygon's largest cosine to -w
  // is at most (q - o).w / p. The polygon is on the inner side of q's plane (its corners
  // toward the pair lie in it, the third's toward the third center); a wedge wider than pi
  // then holds it whole (the exposed wedge, under pi, lies beyond q's plane); a narrower one
  // needs it on the inner side of the plane of q' too.
  for (int l = 0; l < 3; ++l) {
    const Vec3d &a = C[l], &b = C[(l + 1) % 3], &t = C[(l + 2) % 3];
    const Vec3d ax = normalize(b - a);
    auto perp = [&](const Vec3d& w) { return w - ax * dot(w, ax); };
    const Vec3d sq = perp(-a), sq2 = perp(qp - a), sk = perp(t - a);  // q, q', c_t about the axis
    const double turn = dot(cross(sq, sq2), ax);
    if (!(std::fabs(turn) > 1e-12 * length2(sq))) return false;  // q, q' opposite (or q on the axis)
    const double sgn = turn > 0 ? 1 : -1;
    const bool narrow = sgn * dot(cross(sq, sk), ax) > 0 && sgn * dot(cross(sk, sq2), ax) > 0;  // under pi
    Vec3d w1 = normalize(cross(ax, sq));
    if (dot(w1, sk) < 0) w1 = -w1;
    if (!(cos_to_polygon(poly, -w1) <= 1e-9)) return false;  // q's own plane: (q - o).w1 = 0
    if (narrow) {
      Vec3d w2 = normalize(cross(ax, sq2));
      if (dot(w2, sk) < 0) w2 = -w2;
      if (!(cos_to_polygon(poly, -w2) < dot(sq, w2) / p * (1 - 1e-9))) return false;
    }
  }
  bool ok = true;
  polygon_grid(poly, [&](const Vec3d& u) {
    if (!ok) return;
    for (const SphereCap& vc : vcaps)
      if (dot(u, vc.n) > vc.a) return;  // removed by another fixed probe anyway
    const Vec3d x = u * p;
    double d2[3];
    bool inside = false;
    for (int l = 0; l < 3; ++l) {
      d2[l] = length2(x - C[l]);
      inside = inside || d2[l] < R[l] * R[l];
    }
    if (!inside) {
      ok = false;
      return;
    }
    for (int l = 0; l < 3 && ok; ++l) {
      const double dl = std::sqrt(d2[l]);
      if (!(std::fabs(dl - R[l]) < p * (1 - 1e-7)) || !(dl > 0)) continue;
      const Vec3d y = C[l] + (x - C[l]) * (R[l] / dl);
      const int m1 = (l + 1) % 3, m2 = (l + 2) % 3;
      ok = length2(y - C[m1]) < R[m1] * R[m1] || length2(y - C[m2]) < R[m2] * R[m2];
    }
  });
  return ok;
}

}  // namespace

bool concave_unclipped_by_own_atoms(const ConcaveClipView& v, const SesConcave& c) {
  return unclipped_by_own_atoms(v, c, polygon_of(v, c), concave_vertex_caps(v, c));
}

bool ring_window_may_reach_polygon(const Vec3d& ring_center, const Vec3d& e1, const Vec3d& e2, double rho, double lo,
                                   double hi, const std::vector<Vec3d>& corners, double p) {
  return window_may_reach(ring_center, e1, e2, rho, lo, hi, polygon_from_corners(corners), p);
}

void find_concave_clips(const ConcaveClipView& v, const std::vector<uint32_t>& near_saddles,
                        const std::vector<uint32_t>& near_atoms, SesConcave& c) {
  const SesPatches& P = v.patches;
  const double p = P.probe_A;
  const Vec3d q = c.center;
  const Polygon poly = polygon_of(v, c);
  const size_t m = poly.d.size();
  auto own = [&](uint32_t a) { return std::find(c.atoms.begin(), c.atoms.end(), a) != c.atoms.end(); };
  const std::vector<SphereCap> vcaps = concave_vertex_caps(v, c);

  // Every point within p of the polygon lies in the ball B(mc, rc): the polygon lies in the
  // cap of its unit sphere about u (the mean of its corners) of angular radius g, so in the
  // ball of center q + p cos(g) u and radius p sin(g); add p. (g near 90 degrees: B(q, 2 p).)
  Vec3d mc = q;
  double rc = 2 * p;
  {
    Vec3d u{0, 0, 0};
    for (const Vec3d& d : poly.d) u += d;
    const double lu = length(u);
    if (lu > 0) {
      u = u / lu;
      double cg = 1;
      for (const Vec3d& d : poly.d) cg = std::min(cg, dot(u, d));
      if (cg > 1e-3) {
        mc = q + u * (p * cg);
        rc = std::min(2 * p, p * (1 + std::sqrt((1 - cg) * (1 + cg))) * (1 + 1e-9));
      }
    }
  }
  // Candidate arcs: rings that come within rc of mc, the parts of their arcs that do, except
  // the arcs of this probe's own rings that end at q.
  std::vector<std::pair<uint32_t, uint32_t>> arcs;
  std::vector<std::pair<double, double>> windows;  // azimuth windows of the candidate arcs
  std::vector<size_t> window_arc;                  // the candidate arc of each window
  for (uint32_t si : near_saddles) {
    const SesSaddle& s = P.saddles[si];
    const Vec3d qr = mc - s.ring_center;
    const double zq = dot(qr, s.axis);
    const double sq = std::sqrt(std::max(0.0, length2(qr) - zq * zq));
    if (zq * zq + (sq - s.ring_radius) * (sq - s.ring_radius) >= rc * rc) continue;
    const double tq = wrap_2pi(std::atan2(dot(qr, s.e2), dot(qr, s.e1)));
    const double K = sq > 0 ? (zq * zq + sq * sq + s.ring_radius * s.ring_radius - rc * rc) / (2 * sq * s.ring_radius)
                            : -2.0;
    const double omega = K <= -1 ? kPi : std::acos(std::min(1.0, K));
    const bool own_ring = own(s.i) && own(s.j);
    const Vec3d qo = q - s.ring_center;
    const double t_own = own_ring ? wrap_2pi(std::atan2(dot(qo, s.e2), dot(qo, s.e1))) : 0.0;
    for (uint32_t k = 0; k < s.arcs.size(); ++k) {
      const auto& arc = s.arcs[k];
      if (own_ring) {
        const double e1 = std::fabs(std::remainder(arc.first - t_own, kTwoPi));
        const double e2 = std::fabs(std::remainder(arc.second - t_own, kTwoPi));
        if (std::min(e1, e2) < 1e-7) continue;  // ends here: its far end's cap covers it
      }
      // The parts of the arc inside the window (tq - omega, tq + omega): up to two.
      const double len = arc.second - arc.first;
      size_t before = windows.size();
      if (omega >= kPi) {
        windows.push_back({arc.first, arc.second});
      } else {
        const double off = wrap_2pi(arc.first - (tq - omega));  // arc start from the window start
        if (off < 2 * omega) windows.push_back({arc.first, arc.first + std::min(len, 2 * omega - off)});
        const double back = kTwoPi - off;  // window start from the arc start
        if (back < len) windows.push_back({arc.first + back, arc.first + std::min(len, back + 2 * omega)});
      }
      if (windows.size() > before) arcs.push_back({si, k});
      while (window_arc.size() < windows.size()) window_arc.push_back(arcs.size() - 1);
    }
  }
  // Every arc entering B(mc, rc) is kept for the choice of faces (a face bounded by a near
  // arc is a candidate); only the windows that may clip go to the tests.
  const std::vector<std::pair<uint32_t, uint32_t>> near_arcs = arcs;
  {
    std::vector<std::pair<uint32_t, uint32_t>> kept_arcs;
    std::vector<std::pair<double, double>> kept_windows;
    std::vector<size_t> kept_window_arc;
    size_t last_arc = SIZE_MAX;
    for (size_t wi = 0; wi < windows.size(); ++wi) {
      const SesSaddle& s = P.saddles[arcs[window_arc[wi]].first];
      if (!window_may_reach(s.ring_center - q, s.e1, s.e2, s.ring_radius, windows[wi].first, windows[wi].second, poly,
                            p))
        continue;
      if (window_arc[wi] != last_arc) {
        kept_arcs.push_back(arcs[window_arc[wi]]);
        last_arc = window_arc[wi];
      }
      kept_windows.push_back(windows[wi]);
      kept_window_arc.push_back(kept_arcs.size() - 1);
    }
    arcs = std::move(kept_arcs);
    windows = std::move(kept_windows);
    window_arc = std::move(kept_window_arc);
  }
  // The balls that may cover a point of sphere a inside B(mc, rc) (where every radial
  // projection the grid below tests lies: within p of a point of the polygon): the
  // touching atoms' first, then a's cutting balls; the others cannot (their caps on the
  // sphere miss that one), so scanning these alone gives the same answer.
  auto balls_near = [&](uint32_t a, std::vector<uint32_t>* out) {
    out->clear();
    const Vec3d ca = v.centers[a], dm = mc - ca;
    const double Ra = v.sas_radii[a], e = length(dm);
    const double am = e > 0 ? (Ra * Ra + e * e - rc * rc) / (2 * Ra * e) : -2.0;
    auto meets = [&](uint32_t b) {
      const Vec3d db = v.centers[b] - ca;
      const double d = length(db), Rb = v.sas_radii[b];
      if (!(d > 0) || !(e > 0) || am <= -1) return true;
      const double ab = (Ra * Ra + d * d - Rb * Rb) / (2 * Ra * d);
      if (ab <= -1) return true;
      if (ab >= 1 || am >= 1) return false;
      const double g = dot(db, dm) / (d * e);
      return !(ab + am > 0 && g < ab * am - std::sqrt((1 - ab) * (1 + ab) * (1 - am) * (1 + am)) - 1e-12);
    };
    for (uint32_t b : c.atoms)
      if (b != a && meets(b)) out->push_back(b);
    for (uint32_t k = P.cutting_begin[a]; k < P.cutting_begin[a + 1]; ++k)
      if (meets(P.cutting[k])) out->push_back(P.cutting[k]);
  };
  // Distance from x (absolute) to the exposed face of atom a, HUGE_VAL unless below the
  // bound (ConcaveClipFeatures::face_distance's rule on the patches' own arrays), the
  // exposure decided by `balls` (balls_near's list for a: x's projection lies in the ball).
  auto face_dist_near = [&](uint32_t a, const Vec3d& x, double bound, const std::vector<uint32_t>& balls) {
    return exposed_face_distance(v.centers[a], v.sas_radii[a], x, bound, [&](const Vec3d& y) {
      for (uint32_t b : balls)
        if (length2(y - v.centers[b]) < v.sas_radii[b] * v.sas_radii[b]) return true;
      return false;
    });
  };
  // Candidate faces: atoms (not this probe's) whose exposed face may come within p of the
  // polygon, each with its balls_near list.
  std::vector<uint32_t> faces;
  std::vector<std::vector<uint32_t>> face_balls;
  std::vector<uint32_t> balls;
  ConcaveClipFeatures cand;
  cand.p_ = p;
  for (const auto& [si, k] : arcs) cand.add_arc(v, q, si, k);
  for (uint32_t a : near_atoms) {
    if (P.buried[a] || own(a)) continue;
    // The face can come within p of the polygon only inside the cap of its sphere that
    // B(mc, rc) cuts out, and only if the polygon's nearest point comes within R + p of the
    // center (rigorous, vertex caps ignored).
    const Vec3d ca = v.centers[a] - q;
    const double R = v.sas_radii[a], D = length(ca), Dm = length(v.centers[a] - mc);
    if (!(D < R + 2 * p) || !(Dm < R + rc) || !(Dm > R - rc)) continue;  // (all its rings are in near_saddles)
    if (D > 0 && polygon_distance(poly, ca, p) > R + p) continue;
    // That cap meets the face iff one of the face's arcs enters the ball (a near arc), or the
    // cap lies in the face: then its center, the projection of mc, is exposed.
    bool near = false;
    for (const auto& [si, k] : near_arcs) near = near || P.saddles[si].i == a || P.saddles[si].j == a;
    balls_near(a, &balls);  // the projection of mc lies within rc of it (|Dm - R| < rc)
    if (near || face_dist_near(a, mc, HUGE_VAL, balls) < HUGE_VAL) {
      faces.push_back(a);
      face_balls.push_back(balls);
    }
  }
  bool clipped = false;
  // (1) Probe positions sampled along each candidate arc: the clip cap of each, against
  // the polygon (exactly) and the vertex caps.
  std::vector<SphereCap> region;
  for (size_t wi = 0; wi < windows.size() && !clipped; ++wi) {
    const SesSaddle& s = P.saddles[arcs[window_arc[wi]].first];
    const auto [lo, hi] = windows[wi];
    constexpr int kSamples = 8;
    for (int j = 0; j <= kSamples && !clipped; ++j) {
      const double psi = lo + (hi - lo) * j / kSamples;
      const Vec3d y = s.ring_center + (s.e1 * std::cos(psi) + s.e2 * std::sin(psi)) * s.ring_radius;
      const double dy = length(y - q);
      if (!(dy < 2 * p) || !(dy > 0)) continue;
      const Vec3d ax = (y - q) / dy;
      const double cr = std::min(1.0, dy / (2 * p)), sr = std::sqrt((1 - cr) * (1 + cr));
      if (cos_to_polygon(poly, ax) <= cr) continue;  // the clip cap misses the polygon
      // Inside one vertex cap (axis angle <= R - r, R >= r): cos(angle) >= cos(R - r).
      bool covered = false;
      for (const SphereCap& vc : vcaps) {
        const double sR = std::sqrt((1 - vc.a) * (1 + vc.a));
        covered = covered || (vc.a <= cr && dot(ax, vc.n) >= vc.a * cr + sR * sr - 1e-12);
      }
      if (covered) continue;
      // Exact: the area of polygon ∩ clip cap outside every vertex cap.
      region.clear();
      for (const Vec3d& mm : poly.m) region.push_back({-mm, 0.0});
      region.insert(region.end(), vcaps.begin(), vcaps.end());
      region.push_back({-ax, -cr});
      clipped = exposed_area(region) > 1e-10;  // above the rounding of coordinates far from the origin
    }
  }
  // (2) A barycentric grid of the polygon outside the vertex caps, against every
  // candidate arc and face, and against the faces of the touching atoms.
  std::vector<uint32_t> own_hit;
  std::vector<std::vector<uint32_t>> own_balls(m);
  for (size_t o = 0; o < m; ++o) balls_near(c.atoms[o], &own_balls[o]);
  polygon_grid(poly, [&](const Vec3d& u) {
    for (const SphereCap& vc : vcaps)
      if (dot(u, vc.n) > vc.a) return;  // removed by another fixed probe anyway
    const Vec3d x = u * p;  // relative to q
    const Vec3d xa = q + x;
    clipped = clipped || cand.moving_distance(x, p * (1 - 1e-9)) < HUGE_VAL;
    for (size_t fi = 0; fi < faces.size() && !clipped; ++fi)
      clipped = face_dist_near(faces[fi], xa, p * (1 - 1e-9), face_balls[fi]) < HUGE_VAL;
    for (size_t o = 0; o < m; ++o)
      if (std::find(own_hit.begin(), own_hit.end(), c.atoms[o]) == own_hit.end() &&
          face_dist_near(c.atoms[o], xa, p * (1 - 1e-7), own_balls[o]) < HUGE_VAL)
        own_hit.push_back(c.atoms[o]);
  });
  if (!clipped && own_hit.empty()) return;
  c.clip_arcs = std::move(arcs);
  c.clip_faces = std::move(faces);
  c.clip_faces.insert(c.clip_faces.end(), own_hit.begin(), own_hit.end());
}

}  // namespace ocular
