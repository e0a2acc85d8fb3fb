#include "cpu_ref/exact/cap_region.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>

#include "cpu_ref/exact/circle_angles.h"

namespace ocular {

namespace {

constexpr double kTwoPi = 2 * kPi;
constexpr double kParallelCross2 = 1e-24;  // |n_j x n_k|^2 below this: parallel axes
constexpr double kSameCircle = 1e-12;      // plane offsets closer than this: one circle

using circle_angles::Interval;
using circle_angles::pseudo_angle;
using circle_angles::true_angle;

struct Circle {
  Vec3d n, e1, e2;
  double a = 0, s = 0;
  bool covered = false;
  std::vector<Interval> covered_iv;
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

}  // namespace

Vec3d cap_frame_e1(const Vec3d& n) {
  Vec3d t = std::fabs(n.x) < 0.6 ? Vec3d{1, 0, 0} : (std::fabs(n.y) < 0.6 ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1});
  return normalize(cross(n, t));
}

CapRegion exposed_region(const std::vector<SphereCap>& caps) {
  CapRegion out;
  const size_t m = caps.size();
  out.arcs.assign(m, {});
  if (m == 0) {
    out.area = 4 * kPi;
    return out;
  }
  // Per-thread scratch: the circles' interval lists keep their capacity across atoms.
  thread_local std::vector<Circle> scratch;
  if (scratch.size() < m) scratch.resize(m);
  Circle* const cs = scratch.data();
  for (size_t j = 0; j < m; ++j) {
    cs[j].covered = false;
    cs[j].covered_iv.clear();
    cs[j].n = caps[j].n;
    cs[j].a = caps[j].a;
    cs[j].s = std::sqrt((1 - caps[j].a) * (1 + caps[j].a));
    cs[j].e1 = cap_frame_e1(caps[j].n);
    cs[j].e2 = cross(cs[j].n, cs[j].e1);
  }
  auto add = [](Circle& c, const Vec3d& from, const Vec3d& to, bool long_arc) {
    double sx = dot(from, c.e1), sy = dot(from, c.e2), ex = dot(to, c.e1), ey = dot(to, c.e2);
    double p1 = pseudo_angle(sx, sy), p2 = pseudo_angle(ex, ey);
    if (p1 >= 4) p1 = 0;
    double len = p2 - p1;
    if (len < 0) len += 4;
    // The geometry decides whether more than half the circle is covered (robust where the
    // two crossing points nearly coincide).
    if (long_arc && len < 1) len = 4;
    if (!long_arc && len > 3) len = 0;
    if (len >= 4) { c.covered = true; return; }
    if (len > 0) c.covered_iv.push_back({p1, p1 + len, sx, sy, ex, ey});
  };
  // Pass 0: circles wholly inside another cap (no crossing points needed). Pass 1:
  // crossing points, only where at least one of the two circles is still exposed.
  bool everything = false;
  for (int pass = 0; pass < 2 && !everything; ++pass) {
    for (size_t j = 0; j < m; ++j) {
      for (size_t k = j + 1; k < m; ++k) {
        Circle &cj = cs[j], &ck = cs[k];
        if (pass == 1 && cj.covered && ck.covered) continue;
        double g = dot(cj.n, ck.n);
        if (g < cj.a * ck.a - cj.s * ck.s - 1e-12) continue;  // disjoint caps
        Vec3d w = cross(cj.n, ck.n);
        double W2 = length2(w);
        if (W2 < kParallelCross2) {
          if (pass == 1) continue;
          if (g > 0) {
            if (std::fabs(cj.a - ck.a) <= kSameCircle) ck.covered = true;  // one circle, bounded by j
            else if (cj.a > ck.a) cj.covered = true;
            else ck.covered = true;
          } else if (cj.a + ck.a <= kSameCircle) {
            everything = true;  // opposite caps that overlap or complement: the whole sphere
          }
          continue;
        }
        Vec3d u = ck.n * cj.a - cj.n * ck.a;
        double disc = W2 - length2(u);
        if (!(disc > 0)) {
          if (pass == 0) {
            if (cj.a * g > ck.a) cj.covered = true;
            if (ck.a * g > cj.a) ck.covered = true;
          }
          continue;
        }
        if (pass == 0) continue;
        double root = std::sqrt(disc);
        Vec3d base = cross(u, w);
        Vec3d pm = (base - w * root) / W2, pp = (base + w * root) / W2;
        // Counterclockwise about n_j, circle j enters cap k at pm and leaves at pp; about
        // n_k, circle k enters cap j at pp and leaves at pm.
        if (!cj.covered) add(cj, pm, pp, ck.a < cj.a * g);
        if (!ck.covered) add(ck, pp, pm, cj.a < ck.a * g);
      }
    }
  }
  bool all_covered = true;
  for (size_t j = 0; j < m; ++j) all_covered = all_covered && cs[j].covered;
  if (everything || all_covered) return out;  // union of caps = sphere: area 0

  // Exposed arcs per circle: the gaps of the covered intervals.
  thread_local std::vector<Interval> iv;
  for (size_t j = 0; j < m; ++j) {
    Circle& c = cs[j];
    if (c.covered) continue;
    iv.clear();
    for (const Interval& x : c.covered_iv) {
      if (x.end > 4) {
        iv.push_back({x.start, 4, x.sx, x.sy, 1, 0});
        iv.push_back({0, x.end - 4, 1, 0, x.ex, x.ey});
      } else {
        iv.push_back(x);
      }
    }
    std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) { return a.start < b.start; });
    std::vector<std::pair<double, double>>& gaps = out.arcs[j];
    double cur = 0, cx = 1, cy = 0;  // end of the covered run so far
    for (const Interval& x : iv) {
      if (x.start > cur) gaps.push_back({true_angle(cur, cx, cy), true_angle(x.start, x.sx, x.sy)});
      if (x.end > cur) { cur = x.end; cx = x.ex; cy = x.ey; }
    }
    if (cur < 4) gaps.push_back({true_angle(cur, cx, cy), kTwoPi});
    for (size_t g = 0; g < gaps.size();)  // rounding in the conversion: drop empty gaps
      if (!(gaps[g].second > gaps[g].first)) gaps.erase(gaps.begin() + long(g)); else ++g;
    if (gaps.size() >= 2 && gaps.front().first == 0 && gaps.back().second == kTwoPi && !iv.empty()) {
      gaps.back().second = kTwoPi + gaps.front().second;  // one arc across t = 0
      gaps.erase(gaps.begin());
    }
  }
  // Area by Stokes with one global 1-form (pole S far from every circle), moment by
  // integral of x dA = 1/2 boundary integral of x cross dx. Each exposed interval is
  // traversed from t2 to t1 (the cap on the right, the region on the left). On circle c:
  // x cross x' = s^2 n - a s (e1 cos t + e2 sin t), so the integral over [t1, t2] is
  // s^2 n (t2 - t1) - a s (e1 (sin t2 - sin t1) - e2 (cos t2 - cos t1)).
  const Vec3d S = choose_pole(cs, m);
  const Vec3d N = -S;
  double sum = 0;
  Vec3d mom{0, 0, 0};
  for (size_t j = 0; j < m; ++j) {
    const Circle& c = cs[j];
    if (c.covered) continue;
    OneForm f(c, N);
    for (auto& g : out.arcs[j]) {
      sum -= f.F(g.second) - f.F(g.first);
      Vec3d v = c.n * (c.s * c.s * (g.second - g.first)) -
                (c.e1 * (std::sin(g.second) - std::sin(g.first)) - c.e2 * (std::cos(g.second) - std::cos(g.first))) *
                    (c.a * c.s);
      mom -= v * 0.5;
    }
  }
  bool pole_exposed = true;
  for (size_t j = 0; j < m; ++j)
    if (!(dot(S, cs[j].n) < cs[j].a)) { pole_exposed = false; break; }
  out.area = std::clamp(sum + (pole_exposed ? 4 * kPi : 0.0), 0.0, 4 * kPi);
  out.moment = mom;
  return out;
}

}  // namespace ocular
