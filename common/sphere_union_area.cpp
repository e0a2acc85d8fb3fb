#include "common/sphere_union_area.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/circle_angles.h"
#include "common/error.h"

namespace ocular {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Normals closer than this (|n_j x n_k|^2) are treated as parallel (angle < 1e-12 rad).
constexpr double kParallelCross2 = 1e-24;
// Parallel circles whose plane offsets differ by less than this are the same circle.
constexpr double kSameCircle = 1e-12;

// One cap cut from the unit sphere of the current sphere: {x : x.n > a}.
struct Cap {
  Vec3d n, e1, e2;  // e1, e2 span the circle's plane; e1 x e2 = n
  double a = 0;     // cos of the cap's angular radius, in (-1, 1)
  double s = 0;     // sin of it
  uint32_t index = 0;  // index of the neighbor sphere (for deterministic tie-breaks)
  bool covered = false;  // the whole circle lies inside another cap
};

using circle_angles::Interval;
using circle_angles::pseudo_angle;
using circle_angles::true_angle;

struct Scratch {
  std::vector<uint32_t> neighbors;
  std::vector<Cap> caps;
  std::vector<std::vector<Interval>> intervals;
  std::vector<Interval> merged;
};

// Deterministic candidate directions for the pole S (golden-angle spiral).
std::vector<Vec3d> spiral_points(int count) {
  std::vector<Vec3d> p(static_cast<size_t>(count));
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    double z = 1 - (2 * i + 1) / double(count);
    double rr = std::sqrt(std::max(0.0, 1 - z * z));
    double phi = golden * i;
    p[size_t(i)] = {rr * std::cos(phi), rr * std::sin(phi), z};
  }
  return p;
}

const std::vector<Vec3d>& pole_candidates_coarse() {
  static const std::vector<Vec3d> p = spiral_points(16);
  return p;
}
const std::vector<Vec3d>& pole_candidates_medium() {
  static const std::vector<Vec3d> p = spiral_points(128);
  return p;
}
const std::vector<Vec3d>& pole_candidates_fine() {
  static const std::vector<Vec3d> p = spiral_points(4096);
  return p;
}

// min over caps of |a_j - S.n_j|: how far S is from every circle (in the quantity that
// bounds the integrand: 1/(1 + x.N) <= 2/(a + nu)^2 on circle j).
double pole_clearance(const Vec3d& S, const std::vector<Cap>& caps) {
  double m = HUGE_VAL;
  for (const Cap& c : caps) m = std::min(m, std::fabs(c.a - dot(S, c.n)));
  return m;
}

Vec3d choose_pole(const std::vector<Cap>& caps) {
  Vec3d best{0, 0, 1};
  double best_m = -1;
  for (const Vec3d& S : pole_candidates_coarse()) {
    double m = pole_clearance(S, caps);
    if (m > best_m) { best_m = m; best = S; }
  }
  // Clearance 0.02 bounds the integrand by 2 / 0.02^2 = 5000 (rounding stays ~1e-12).
  if (best_m < 0.02) {
    for (const Vec3d& S : pole_candidates_medium()) {
      double m = pole_clearance(S, caps);
      if (m > best_m) { best_m = m; best = S; }
    }
  }
  if (best_m < 1e-3) {
    for (const Vec3d& S : pole_candidates_fine()) {
      double m = pole_clearance(S, caps);
      if (m > best_m) { best_m = m; best = S; }
    }
  }
  return best;
}

// Unit vector perpendicular to n.
Vec3d any_perpendicular(const Vec3d& n) {
  Vec3d t = std::fabs(n.x) < 0.6 ? Vec3d{1, 0, 0} : (std::fabs(n.y) < 0.6 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1});
  return normalize(cross(n, t));
}


// Adds the interval of circle `c` from point `from` to point `to` (counterclockwise about
// c.n). `long_arc`: the interval is longer than half the circle (decided from the
// geometry, robust where the two points nearly coincide).
void add_interval(Cap& c, std::vector<Interval>& out, const Vec3d& from, const Vec3d& to, bool long_arc) {
  double sx = dot(from, c.e1), sy = dot(from, c.e2), ex = dot(to, c.e1), ey = dot(to, c.e2);
  double p1 = pseudo_angle(sx, sy), p2 = pseudo_angle(ex, ey);
  if (p1 >= 4) p1 = 0;
  double len = p2 - p1;
  if (len < 0) len += 4;
  // The geometry says whether the interval is longer than half the circle; where the two
  // points coincide to rounding this picks (nearly) all or (nearly) none of the circle.
  if (long_arc && len < 1) len = 4;
  if (!long_arc && len > 3) len = 0;
  if (len >= 4) {
    c.covered = true;
    return;
  }
  if (len > 0) out.push_back({p1, p1 + len, sx, sy, ex, ey});
}

// The 1-form integral along circle c, per unit parameter: F(t) below. Precomputed per
// circle for the chosen pole N = -S.
struct ArcIntegral {
  double a, t0, k, sigma;
  explicit ArcIntegral(const Cap& c, const Vec3d& N) {
    a = c.a;
    double nu = dot(N, c.n), m1 = dot(N, c.e1), m2 = dot(N, c.e2);
    double rho = std::hypot(m1, m2);
    t0 = std::atan2(m2, m1);
    double P = 1 + c.a * nu, Q = c.s * rho;
    double apn = c.a + nu;
    sigma = apn >= 0 ? 1.0 : -1.0;
    k = std::fabs(apn) / (P + Q);
  }
  // H(u) = 2 atan(k tan(u/2)), continued across the branches of tan so that it is
  // continuous and H(u + 2 pi) = H(u) + 2 pi.
  double H(double u) const {
    double m = std::round(u / kTwoPi);
    double w = u - kTwoPi * m;
    return 2 * std::atan2(k * std::sin(0.5 * w), std::cos(0.5 * w)) + kTwoPi * m;
  }
  double F(double t) const { return -a * t + sigma * H(t - t0); }
  // Contribution of the exposed interval [t1, t2], traversed with the cap on the right.
  double exposed(double t1, double t2) const { return -(F(t2) - F(t1)); }
};

// Exposed area of sphere i on the unit sphere (multiply by r^2).
double unit_exposed_area(uint32_t i, const std::vector<Vec3d>& centers, const std::vector<double>& radii,
                         Scratch& sc) {
  const double r = radii[i];
  const Vec3d ci = centers[i];
  sc.caps.clear();
  for (uint32_t j : sc.neighbors) {
    if (j == i) continue;
    Vec3d D = centers[j] - ci;
    double rj = radii[j];
    double d2 = length2(D);
    if (!(d2 < (r + rj) * (r + rj))) continue;  // apart or externally tangent
    if (d2 == 0) {
      if (rj > r || (rj == r && j < i)) return 0;  // inside j, or the higher of two coincident
      continue;
    }
    double d = std::sqrt(d2);
    // r^2 - rj^2 + d^2, grouped so that the large terms cancel exactly (d - rj is exact
    // where a small sphere sits on a big one's surface).
    double num = rj > r ? r * r + (d - rj) * (d + rj) : (r - rj) * (r + rj) + d2;
    double a = num / (2 * r * d);
    if (a <= -1) return 0;  // sphere i inside sphere j
    if (a >= 1) continue;   // sphere j inside sphere i (or internally tangent): no cut
    Cap c;
    c.n = D / d;
    c.a = a;
    c.s = std::sqrt((1 - a) * (1 + a));
    c.e1 = any_perpendicular(c.n);
    c.e2 = cross(c.n, c.e1);
    c.index = j;
    sc.caps.push_back(c);
  }
  const size_t m = sc.caps.size();
  if (m == 0) return 4 * kPi;

  if (sc.intervals.size() < m) sc.intervals.resize(m);
  for (size_t j = 0; j < m; ++j) sc.intervals[j].clear();

  // Pass 1: circles that lie wholly inside one other cap (cheap; no crossing points).
  // Pass 2: crossing points and covered intervals, only for circles still exposed.
  for (int pass = 0; pass < 2; ++pass) {
  if (pass == 1) {
    bool all_covered = true;
    for (const Cap& c : sc.caps) all_covered = all_covered && c.covered;
    if (all_covered) return 0;  // see below
  }
  for (size_t j = 0; j < m; ++j) {
    Cap& cj = sc.caps[j];
    if (pass == 1 && cj.covered) {
      bool any = false;
      for (size_t k = j + 1; k < m && !any; ++k) any = !sc.caps[k].covered;
      if (!any) continue;
    }
    for (size_t k = j + 1; k < m; ++k) {
      Cap& ck = sc.caps[k];
      if (cj.covered && ck.covered) continue;
      double g = dot(cj.n, ck.n);
      // Axes farther apart than the sum of the angular radii: disjoint caps, nothing to do
      // (cos(theta_j + theta_k) = a_j a_k - s_j s_k; a margin keeps tangent pairs in).
      if (g < cj.a * ck.a - cj.s * ck.s - 1e-12) continue;
      Vec3d w = cross(cj.n, ck.n);
      double W2 = length2(w);
      if (W2 < kParallelCross2) {
        if (pass == 1) continue;
        if (g > 0) {
          if (std::fabs(cj.a - ck.a) <= kSameCircle) {
            (cj.index < ck.index ? ck : cj).covered = true;  // one circle, bounded once
          } else if (cj.a > ck.a) {
            cj.covered = true;  // smaller cap's circle lies inside the larger cap
          } else {
            ck.covered = true;
          }
        } else if (cj.a + ck.a <= kSameCircle) {
          cj.covered = ck.covered = true;  // opposite caps that overlap or complement: all covered
        }
        continue;
      }
      Vec3d u = ck.n * cj.a - cj.n * ck.a;
      double disc = W2 - length2(u);
      if (!(disc > 0)) {
        // The circles do not cross: each lies wholly inside or outside the other's cap.
        if (pass == 0) {
          if (cj.a * g > ck.a) cj.covered = true;
          if (ck.a * g > cj.a) ck.covered = true;
        }
        continue;
      }
      if (pass == 0) continue;
      double root = std::sqrt(disc);
      Vec3d base = cross(u, w);
      Vec3d p_minus = (base - w * root) / W2;
      Vec3d p_plus = (base + w * root) / W2;
      // Counterclockwise about n_j, circle j enters cap k at p_minus and leaves at p_plus;
      // about n_k, circle k enters cap j at p_plus and leaves at p_minus.
      if (!cj.covered) add_interval(cj, sc.intervals[j], p_minus, p_plus, ck.a < cj.a * g);
      if (!ck.covered) add_interval(ck, sc.intervals[k], p_plus, p_minus, cj.a < ck.a * g);
    }
  }
  }

  bool all_covered = true;
  for (const Cap& c : sc.caps) all_covered = all_covered && c.covered;
  // Every circle inside another cap: the caps' union has no boundary, so it is the sphere.
  if (all_covered) return 0;

  const Vec3d S = choose_pole(sc.caps);
  const Vec3d N = -S;
  double sum = 0;
  for (size_t j = 0; j < m; ++j) {
    const Cap& c = sc.caps[j];
    if (c.covered) continue;
    ArcIntegral f(c, N);
    std::vector<Interval>& iv = sc.intervals[j];
    if (iv.empty()) {
      sum += f.exposed(0, kTwoPi);
      continue;
    }
    sc.merged.clear();
    for (const Interval& x : iv) {
      if (x.end > 4) {
        sc.merged.push_back({x.start, 4, x.sx, x.sy, 1, 0});
        sc.merged.push_back({0, x.end - 4, 1, 0, x.ex, x.ey});
      } else {
        sc.merged.push_back(x);
      }
    }
    std::sort(sc.merged.begin(), sc.merged.end(),
              [](const Interval& p, const Interval& q) { return p.start < q.start; });
    double cur = 0, cur_x = 1, cur_y = 0;  // end of the covered run so far
    for (const Interval& x : sc.merged) {
      if (x.start > cur)
        sum += f.exposed(true_angle(cur, cur_x, cur_y), true_angle(x.start, x.sx, x.sy));
      if (x.end > cur) {
        cur = x.end;
        cur_x = x.ex;
        cur_y = x.ey;
      }
    }
    if (cur < 4) sum += f.exposed(true_angle(cur, cur_x, cur_y), kTwoPi);
  }
  bool pole_exposed = true;
  for (const Cap& c : sc.caps)
    if (!(dot(S, c.n) < c.a)) { pole_exposed = false; break; }
  double area = sum + (pole_exposed ? 4 * kPi : 0.0);
  return std::clamp(area, 0.0, 4 * kPi);
}

// Uniform grid over the centers: atoms sorted by cell key.
struct Grid {
  Vec3d lo;
  double cell = 1;
  int64_t dim[3] = {1, 1, 1};
  std::vector<uint64_t> keys;     // sorted cell keys
  std::vector<uint32_t> atoms;    // atom of each sorted entry

  int64_t coord(double v, int axis) const {
    int64_t c = int64_t(std::floor((v - lo[axis]) / cell));
    return std::clamp<int64_t>(c, 0, dim[axis] - 1);
  }
  uint64_t key(int64_t x, int64_t y, int64_t z) const {
    return (uint64_t(z) * uint64_t(dim[1]) + uint64_t(y)) * uint64_t(dim[0]) + uint64_t(x);
  }
};

Grid build_grid(const std::vector<Vec3d>& centers, double r_max) {
  Grid g;
  Bounds3d b;
  for (const Vec3d& c : centers) b.add(c);
  g.lo = b.lo;
  Vec3d ext = b.extent();
  double ext_max = std::max({ext.x, ext.y, ext.z});
  // Cell >= 2 r_max: every overlapping pair is in the same or adjacent cells. At most 2^20
  // cells per axis (bigger cells are still correct, only slower).
  g.cell = std::max({2 * r_max, ext_max / double(1 << 20), 1e-300});
  for (int a = 0; a < 3; ++a) g.dim[a] = std::max<int64_t>(1, int64_t(std::floor(ext[a] / g.cell)) + 1);
  const size_t n = centers.size();
  std::vector<std::pair<uint64_t, uint32_t>> e(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3d& c = centers[i];
    e[i] = {g.key(g.coord(c.x, 0), g.coord(c.y, 1), g.coord(c.z, 2)), uint32_t(i)};
  }
  std::sort(e.begin(), e.end());
  g.keys.resize(n);
  g.atoms.resize(n);
  for (size_t i = 0; i < n; ++i) {
    g.keys[i] = e[i].first;
    g.atoms[i] = e[i].second;
  }
  return g;
}

void find_neighbors(const Grid& g, const Vec3d& c, std::vector<uint32_t>& out) {
  out.clear();
  int64_t cx = g.coord(c.x, 0), cy = g.coord(c.y, 1), cz = g.coord(c.z, 2);
  for (int64_t z = std::max<int64_t>(0, cz - 1); z <= std::min(g.dim[2] - 1, cz + 1); ++z)
    for (int64_t y = std::max<int64_t>(0, cy - 1); y <= std::min(g.dim[1] - 1, cy + 1); ++y) {
      // Cells x-1..x+1 of one row are consecutive keys.
      int64_t x0 = std::max<int64_t>(0, cx - 1), x1 = std::min(g.dim[0] - 1, cx + 1);
      auto lo = std::lower_bound(g.keys.begin(), g.keys.end(), g.key(x0, y, z));
      auto hi = std::upper_bound(lo, g.keys.end(), g.key(x1, y, z));
      for (auto it = lo; it != hi; ++it) out.push_back(g.atoms[size_t(it - g.keys.begin())]);
    }
  std::sort(out.begin(), out.end());
}

}  // namespace

SphereUnionArea sphere_union_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii) {
  if (centers.size() != radii.size())
    throw InputError("sphere_union_area: " + std::to_string(centers.size()) + " centers but " +
                     std::to_string(radii.size()) + " radii");
  if (centers.size() > size_t(UINT32_MAX)) throw InputError("sphere_union_area: too many spheres");
  const size_t n = centers.size();
  double r_max = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!is_finite(centers[i]))
      throw InputError("sphere " + std::to_string(i) + ": center is not finite");
    if (!std::isfinite(radii[i]) || !(radii[i] > 0))
      throw InputError("sphere " + std::to_string(i) + ": radius must be finite and > 0 (got " +
                       std::to_string(radii[i]) + ")");
    r_max = std::max(r_max, radii[i]);
  }
  SphereUnionArea out;
  out.per_sphere_A2.assign(n, 0.0);
  if (n == 0) return out;
  const Grid grid = build_grid(centers, r_max);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 32), [&](const tbb::blocked_range<size_t>& range) {
    Scratch sc;
    for (size_t i = range.begin(); i != range.end(); ++i) {
      find_neighbors(grid, centers[i], sc.neighbors);
      double unit = unit_exposed_area(uint32_t(i), centers, radii, sc);
      out.per_sphere_A2[i] = unit * radii[i] * radii[i];
    }
  });
  double total = 0;
  for (double a : out.per_sphere_A2) total += a;
  out.total_A2 = total;
  return out;
}

}  // namespace ocular
