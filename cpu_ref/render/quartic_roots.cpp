#include "cpu_ref/render/quartic_roots.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ocular {

namespace {

double eval(const double* c, int degree, double t) {
  double v = c[degree];
  for (int k = degree - 1; k >= 0; --k) v = v * t + c[k];
  return v;
}

double eval_derivative(const double* c, int degree, double t) {
  double v = degree * c[degree];
  for (int k = degree - 1; k >= 1; --k) v = v * t + k * c[k];
  return v;
}

// The root of a monotone piece [a, b] with fa, fb of opposite signs.
double bracketed_root(const double* c, int degree, double a, double b, double fa) {
  double x = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    double fx = eval(c, degree, x);
    if (fx == 0) return x;
    if ((fx < 0) == (fa < 0)) { a = x; fa = fx; } else { b = x; }
    double d = eval_derivative(c, degree, x);
    double nx = d != 0 ? x - fx / d : 0.5 * (a + b);
    if (!(nx > a && nx < b)) nx = 0.5 * (a + b);  // Newton left the bracket: bisect
    if (nx == x || b - a <= 4 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b)))
      return nx;
    x = nx;
  }
  return x;
}

}  // namespace

int polynomial_roots_in(const double* c, int degree, double lo, double hi, double roots[4]) {
  while (degree > 0 && c[degree] == 0) --degree;
  if (!(lo <= hi) || degree <= 0) return 0;
  if (degree == 1) {
    double t = -c[0] / c[1];
    if (t >= lo && t <= hi) { roots[0] = t; return 1; }
    return 0;
  }
  if (degree == 2) {
    double disc = c[1] * c[1] - 4 * c[2] * c[0];
    if (disc < 0) return 0;
    double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
    double r[2] = {q / c[2], q != 0 ? c[0] / q : -c[1] / (2 * c[2])};
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    int n = 0;
    for (double t : r)
      if (t >= lo && t <= hi && (n == 0 || t != roots[n - 1])) roots[n++] = t;
    return n;
  }
  // Critical points split [lo, hi] into monotone pieces.
  double d[4];
  for (int k = 1; k <= degree; ++k) d[k - 1] = k * c[k];
  double crit[4];
  int nc = polynomial_roots_in(d, degree - 1, lo, hi, crit);
  double ends[6];
  int ne = 0;
  ends[ne++] = lo;
  for (int k = 0; k < nc; ++k)
    if (crit[k] > ends[ne - 1] && crit[k] < hi) ends[ne++] = crit[k];
  ends[ne++] = hi;
  int n = 0;
  double fa = eval(c, degree, ends[0]);
  if (fa == 0) roots[n++] = ends[0];
  for (int k = 0; k + 1 < ne && n < 4; ++k) {
    double a = ends[k], b = ends[k + 1];
    double fb = eval(c, degree, b);
    if (fb == 0) {
      if (n == 0 || roots[n - 1] != b) roots[n++] = b;
    } else if (fa != 0 && (fa < 0) != (fb < 0)) {
      double t = bracketed_root(c, degree, a, b, fa);
      if (n == 0 || roots[n - 1] != t) roots[n++] = t;
    }
    fa = fb;
  }
  return n;
}

namespace {

// The largest real root of y^3 + a y^2 + b y + c.
double largest_cubic_root(double a, double b, double c) {
  const double Q = (a * a - 3 * b) / 9, R = (2 * a * a * a - 9 * a * b + 27 * c) / 54;
  const double Q3 = Q * Q * Q;
  if (R * R < Q3) {
    double th = std::acos(std::clamp(R / std::sqrt(Q3), -1.0, 1.0));
    return -2 * std::sqrt(Q) * std::cos((th - 2 * kPi) / 3) - a / 3;
  }
  double A = -std::copysign(std::cbrt(std::fabs(R) + std::sqrt(R * R - Q3)), R);
  double B = A != 0 ? Q / A : 0;
  return A + B - a / 3;
}

}  // namespace

int ferrari_quartic_roots(const double c[5], double roots[4], int newton_steps) {
  if (c[4] == 0) return 0;
  const double a = c[3] / c[4], b = c[2] / c[4], cc = c[1] / c[4], d = c[0] / c[4];
  // t = y - a/4: y^4 + P y^2 + Q y + R = 0.
  const double a2 = a * a;
  const double P = b - 3 * a2 / 8, Q = cc - a * b / 2 + a2 * a / 8,
               R = d - a * cc / 4 + a2 * b / 16 - 3 * a2 * a2 / 256;
  // Resolvent: (y^2 + P/2 + m)^2 = 2m y^2 - Q y + (m^2 + m P + P^2/4 - R); a perfect square
  // when Q^2 = 8 m (m^2 + m P + P^2/4 - R): m^3 + P m^2 + (P^2/4 - R) m - Q^2/8 = 0.
  const double m = largest_cubic_root(P, P * P / 4 - R, -Q * Q / 8);
  double y[4];
  int n = 0;
  auto quad = [&](double B, double C) {  // y^2 + B y + C = 0
    double disc = B * B - 4 * C;
    if (disc < 0) return;
    double s = std::sqrt(disc);
    double q = -0.5 * (B + std::copysign(s, B));
    y[n++] = q;
    y[n++] = q != 0 ? C / q : -B / 2;
  };
  if (m > 0) {
    const double s = std::sqrt(2 * m);
    quad(-s, P / 2 + m + Q / (2 * s));
    quad(s, P / 2 + m - Q / (2 * s));
  } else {  // Q = 0: biquadratic in y
    double disc = P * P - 4 * R;
    if (disc >= 0) {
      double sq = std::sqrt(disc);
      for (double z : {(-P - sq) / 2, (-P + sq) / 2})
        if (z >= 0) { y[n++] = -std::sqrt(z); y[n++] = std::sqrt(z); }
    }
  }
  for (int k = 0; k < n; ++k) {
    double t = y[k] - a / 4;
    for (int s = 0; s < newton_steps; ++s) {
      double dv = eval_derivative(c, 4, t);
      if (dv == 0) break;
      t -= eval(c, 4, t) / dv;
    }
    roots[k] = t;
  }
  std::sort(roots, roots + n);
  return n;
}

}  // namespace ocular
