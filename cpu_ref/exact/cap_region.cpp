#include "cpu_ref/exact/cap_region.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cpu_ref/exact/circle_angles.h"

namespace ocular {

namespace {

constexpr double kTwoPi = 2 * kPi;
constexpr double kParallelCross2 = 1e-24;  // |n_j x n_k|^2 below this: parallel axes
constexpr double kSameCircle = 1e-12;      // plane offsets closer than this: one circle

using circle_angles::Interval;
using circle_angles::pseudo_angle;
using circle_angles::true_angle;

// One cap's circle: its frame, whether other caps cover all of it, the pseudo-angle
// intervals they cover (split at pseudo-angle 0 = 4, so every interval lies in [0, 4]) and,
// once known, its exposed arcs (true angles) as a range of the work's arc list.
struct Circle {
  Vec3d n, e1, e2;
  double a = 0, s = 0;
  bool covered = false;
  std::vector<Interval> iv;
  size_t arc_begin = 0, arc_end = 0;
};

// Per-thread scratch: the circles' interval lists keep their capacity across calls.
struct Work {
  std::vector<Circle> cs;
  std::vector<uint32_t> order;                    // caps, largest first
  std::vector<std::pair<double, double>> arcs;    // exposed arcs of all circles
};

// Deterministic pole candidates (golden-angle spiral).
std::vector<Vec3d> spiral(int count) {
  std::vector<Vec3d> p(static_cast<size_t>(count));
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    double z = 1 - (2 * i + 1) / double(count);
    double rr = std::sqrt(std::max(0.0, 1 - z * z));
    p[size_t(i)] = {rr * std::cos(golden * i), rr * std::sin(golden * i), z};
  }
  return p;
}

// A pole S off every exposed circle: the first spiral point whose margin min |a - S.n|
// reaches kPoleMargin (the 1-form's antiderivative loses about eps / margin relative: far
// below 1e-9 at 0.01), else the best of all 2048. With tens of circles a margin of 0.01
// is found within a few candidates; demanding more would scan them all for most atoms.
constexpr double kPoleMargin = 0.01;
Vec3d choose_pole(const Circle* cs, size_t m_circles) {
  static const std::vector<Vec3d> fine = spiral(2048);
  Vec3d best{0, 0, 1};
  double best_m = -1;
  for (const Vec3d& S : fine) {
    double m = HUGE_VAL;
    for (size_t k = 0; k < m_circles; ++k)
      if (!cs[k].covered) {
        m = std::min(m, std::fabs(cs[k].a - dot(S, cs[k].n)));
        if (m <= best_m) break;
      }
    if (m > best_m) { best_m = m; best = S; }
    if (best_m >= kPoleMargin) break;
  }
  return best;
}

// Integral of the 1-form w = (x cross dx).N / (1 + x.N) (dw = dA away from -N) along circle
// c for the parameter interval [t1, t2]. On x(t) = a n + s (e1 cos t + e2 sin t), with
// N = nu n + rho (e1 cos t0 + e2 sin t0): integrand -a + (a + nu) / (P + Q cos(t - t0)),
// P = 1 + a nu, Q = s rho, P^2 - Q^2 = (a + nu)^2 (using nu^2 + rho^2 = 1, a^2 + s^2 = 1);
// antiderivative -a t + sign(a + nu) 2 atan(k tan((t - t0) / 2)), k = |a + nu| / (P + Q).
struct OneForm {
  double a, t0, k, sigma;
  OneForm(const Circle& c, const Vec3d& N) {
    a = c.a;
    double nu = dot(N, c.n), m1 = dot(N, c.e1), m2 = dot(N, c.e2);
    t0 = std::atan2(m2, m1);
    double P = 1 + c.a * nu, Q = c.s * std::hypot(m1, m2);
    sigma = c.a + nu >= 0 ? 1.0 : -1.0;
    k = std::fabs(c.a + nu) / (P + Q);
  }
  double H(double u) const {  // 2 atan(k tan(u/2)), continued: H(u + 2 pi) = H(u) + 2 pi
    double m = std::round(u / kTwoPi);
    double w = u - kTwoPi * m;
    return 2 * std::atan2(k * std::sin(0.5 * w), std::cos(0.5 * w)) + kTwoPi * m;
  }
  double F(double t) const { return -a * t + sigma * H(t - t0); }
};

// Circle c is inside the cap from the in-plane direction (fx, fy) to (tx, ty),
// counterclockwise about c.n (any positive scale: pseudo-angles and the true angles taken
// from them do not depend on it); `long_arc`: the geometry says more than half the circle
// is inside (robust where the two points nearly coincide). Intervals are kept sorted by
// their start.
void add_covered(Circle& c, double sx, double sy, double ex, double ey, bool long_arc) {
  double p1 = pseudo_angle(sx, sy), p2 = pseudo_angle(ex, ey);
  if (p1 >= 4) p1 = 0;
  double len = p2 - p1;
  if (len < 0) len += 4;
  if (long_arc && len < 1) len = 4;
  if (!long_arc && len > 3) len = 0;
  if (len >= 4) { c.covered = true; return; }
  if (!(len > 0)) return;
  auto insert = [&c](const Interval& x) {
    auto at = std::upper_bound(c.iv.begin(), c.iv.end(), x.start,
                               [](double v, const Interval& y) { return v < y.start; });
    c.iv.insert(at, x);
  };
  if (p1 + len > 4) {
    insert({p1, 4, sx, sy, 1, 0});
    insert({0, p1 + len - 4, 1, 0, ex, ey});
  } else {
    insert({p1, p1 + len, sx, sy, ex, ey});
  }
}

// Whether the (sorted) covered intervals leave no gap on the circle.
bool no_gap(const std::vector<Interval>& iv) {
  double cur = 0;
  for (const Interval& x : iv) {
    if (x.start > cur) return false;
    cur = std::max(cur, x.end);
  }
  return cur >= 4;
}

// The covered intervals of circle j, from every other cap, largest caps first; stops as
// soon as they cover the whole circle (checked after 2, 4, 8, ... intervals: a subset that
// covers it proves the whole set does). Opposite caps that cover the sphere between them
// are found before (build_region).
//
// In circle j's frame cap k's axis is n_k = g n_j + beta e1 + gamma e2; circle j,
// x(t) = a_j n_j + s_j (e1 cos t + e2 sin t), is inside cap k where
// beta cos t + gamma sin t > A / s_j, A = a_k - a_j g: the directions (beta, gamma)
// rotated by less than theta either way, cos theta = A / B, B = s_j sqrt(beta^2 + gamma^2),
// sin theta = R / B, R = sqrt(B^2 - A^2). Scaled by B the ends are
// (beta A + gamma R, gamma A - beta R) and (beta A - gamma R, gamma A + beta R).
void cover_circle(size_t j, Work& w) {
  Circle* const cs = w.cs.data();
  Circle& cj = cs[j];
  size_t next_check = 2;
  for (uint32_t k : w.order) {
    if (k == j) continue;
    const Circle& ck = cs[k];
    const double g = dot(cj.n, ck.n);
    // Disjoint caps: the axes farther apart than the two angular radii together, which
    // needs those radii to sum to less than pi (a_j + a_k > 0): two caps larger than
    // hemispheres always meet, however opposite their axes (cos is not monotonic past pi).
    if (cj.a + ck.a > 0 && g < cj.a * ck.a - cj.s * ck.s - 1e-12) continue;
    const double beta = dot(ck.n, cj.e1), gamma = dot(ck.n, cj.e2);
    const double rho2 = beta * beta + gamma * gamma;  // |n_j x n_k|^2
    if (rho2 < kParallelCross2) {
      // Parallel axes: one circle (bounded by the lower index), or circle j inside the
      // larger cap k; opposite caps leave circle j alone.
      if (g > 0 && (std::fabs(cj.a - ck.a) <= kSameCircle ? k < j : cj.a > ck.a)) {
        cj.covered = true;
        return;
      }
      continue;
    }
    const double A = ck.a - cj.a * g;
    const double disc = cj.s * cj.s * rho2 - A * A;  // B^2 - A^2
    if (!(disc > 0)) {
      if (A < 0) { cj.covered = true; return; }  // circle j inside cap k
      continue;
    }
    const double R = std::sqrt(disc);
    add_covered(cj, beta * A + gamma * R, gamma * A - beta * R, beta * A - gamma * R, gamma * A + beta * R, A < 0);
    if (cj.covered) return;
    if (cj.iv.size() >= next_check) {
      if (no_gap(cj.iv)) { cj.covered = true; return; }
      next_check *= 2;
    }
  }
  if (no_gap(cj.iv)) cj.covered = true;
}

// The exposed arcs of circle c (its sorted covered intervals' gaps) appended to `arcs`.
void exposed_arcs(Circle& c, std::vector<std::pair<double, double>>& arcs) {
  c.arc_begin = arcs.size();
  double cur = 0, cx = 1, cy = 0;  // end of the covered run so far
  for (const Interval& x : c.iv) {
    if (x.start > cur) {
      double t1 = true_angle(cur, cx, cy), t2 = true_angle(x.start, x.sx, x.sy);
      if (t2 > t1) arcs.push_back({t1, t2});  // rounding in the conversion: drop empty gaps
    }
    if (x.end > cur) { cur = x.end; cx = x.ex; cy = x.ey; }
  }
  if (cur < 4) {
    double t1 = true_angle(cur, cx, cy);
    if (kTwoPi > t1) arcs.push_back({t1, kTwoPi});
  }
  if (arcs.size() - c.arc_begin >= 2 && arcs[c.arc_begin].first == 0 && arcs.back().second == kTwoPi &&
      !c.iv.empty()) {
    arcs.back().second = kTwoPi + arcs[c.arc_begin].second;  // one arc across t = 0
    arcs.erase(arcs.begin() + long(c.arc_begin));
  }
  c.arc_end = arcs.size();
}

// The circles of the caps with their covered state and exposed arcs in w; returns false
// where the caps cover the whole sphere (no exposed arc anywhere, area 0).
bool build_region(const std::vector<SphereCap>& caps, Work& w) {
  const size_t m = caps.size();
  if (w.cs.size() < m) w.cs.resize(m);
  Circle* const cs = w.cs.data();
  for (size_t j = 0; j < m; ++j) {
    Circle& c = cs[j];
    c.covered = false;
    c.iv.clear();
    c.n = caps[j].n;
    c.a = caps[j].a;
    c.s = std::sqrt((1 - caps[j].a) * (1 + caps[j].a));
    c.e1 = cap_frame_e1(caps[j].n);
    c.e2 = cross(c.n, c.e1);
  }
  w.order.resize(m);
  for (size_t j = 0; j < m; ++j) w.order[j] = uint32_t(j);
  std::sort(w.order.begin(), w.order.end(), [&](uint32_t x, uint32_t y) {
    return cs[x].a != cs[y].a ? cs[x].a < cs[y].a : x < y;
  });
  // Opposite caps that overlap or complement cover the whole sphere. Only caps whose
  // offsets sum to <= kSameCircle can: a prefix of the size order for each cap.
  for (size_t x = 0; x < m && 2 * cs[w.order[x]].a <= kSameCircle; ++x) {
    const Circle& cx = cs[w.order[x]];
    for (size_t y = x + 1; y < m && cx.a + cs[w.order[y]].a <= kSameCircle; ++y) {
      const Circle& cy = cs[w.order[y]];
      if (dot(cx.n, cy.n) < 0 && length2(cross(cx.n, cy.n)) < kParallelCross2) return false;
    }
  }
  bool all_covered = true;
  for (size_t j = 0; j < m; ++j) {
    cover_circle(j, w);
    all_covered = all_covered && cs[j].covered;
  }
  if (all_covered) return false;
  w.arcs.clear();
  for (size_t j = 0; j < m; ++j)
    if (!cs[j].covered) exposed_arcs(cs[j], w.arcs);
  return true;
}

Work& work() {
  thread_local Work w;
  return w;
}

// Area by Stokes with one global 1-form (pole S far from every exposed circle). Each
// exposed interval is traversed from t2 to t1 (the cap on the right, the region on the
// left).
double region_area(const Work& w, size_t m) {
  const Circle* const cs = w.cs.data();
  const Vec3d S = choose_pole(cs, m);
  const Vec3d N = -S;
  double sum = 0;
  for (size_t j = 0; j < m; ++j) {
    const Circle& c = cs[j];
    if (c.covered) continue;
    OneForm f(c, N);
    for (size_t g = c.arc_begin; g < c.arc_end; ++g) sum -= f.F(w.arcs[g].second) - f.F(w.arcs[g].first);
  }
  bool pole_exposed = true;
  for (size_t j = 0; j < m; ++j)
    if (!(dot(S, cs[j].n) < cs[j].a)) { pole_exposed = false; break; }
  return std::clamp(sum + (pole_exposed ? 4 * kPi : 0.0), 0.0, 4 * kPi);
}

}  // namespace

Vec3d cap_frame_e1(const Vec3d& n) {
  Vec3d t = std::fabs(n.x) < 0.6 ? Vec3d{1, 0, 0} : (std::fabs(n.y) < 0.6 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1});
  return normalize(cross(n, t));
}

double exposed_area(const std::vector<SphereCap>& caps) {
  if (caps.empty()) return 4 * kPi;
  Work& w = work();
  if (!build_region(caps, w)) return 0;
  return region_area(w, caps.size());
}

CapRegion exposed_region(const std::vector<SphereCap>& caps) {
  CapRegion out;
  const size_t m = caps.size();
  out.arcs.assign(m, {});
  if (m == 0) {
    out.area = 4 * kPi;
    return out;
  }
  Work& w = work();
  if (!build_region(caps, w)) return out;  // union of caps = sphere: area 0
  out.area = region_area(w, m);
  // Moment: integral of x dA = 1/2 boundary integral of x cross dx. On circle c:
  // x cross x' = s^2 n - a s (e1 cos t + e2 sin t), so the integral over [t1, t2] is
  // s^2 n (t2 - t1) - a s (e1 (sin t2 - sin t1) - e2 (cos t2 - cos t1)).
  Vec3d mom{0, 0, 0};
  for (size_t j = 0; j < m; ++j) {
    const Circle& c = w.cs[j];
    if (c.covered) continue;
    out.arcs[j].assign(w.arcs.begin() + long(c.arc_begin), w.arcs.begin() + long(c.arc_end));
    for (const auto& g : out.arcs[j]) {
      Vec3d v = c.n * (c.s * c.s * (g.second - g.first)) -
                (c.e1 * (std::sin(g.second) - std::sin(g.first)) - c.e2 * (std::cos(g.second) - std::cos(g.first))) *
                    (c.a * c.s);
      mom -= v * 0.5;
    }
  }
  out.moment = mom;
  return out;
}

}  // namespace ocular
