// An independent volume integration of the SES body for the tests (no code shared with the
// library): a midpoint grid over space, where a point belongs to the body iff no probe
// position is closer than p, computed from the exposed points of the SAS surface by brute
// force. O(n^3) triple points and O(n^2) per grid point: small clusters only.
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

#include "common/base/vec3.h"

namespace ocular::test {

// x is in the SES body iff the open ball B(x, p) holds no accessible probe center, i.e.
// iff x lies inside the union U of the SAS balls and its distance to the exposed SAS
// surface is >= p. The nearest exposed point is one of: the radial projection onto an SAS
// sphere (if not inside another SAS ball), the nearest point of an SAS circle (if not
// inside a third SAS ball), or a point where three SAS spheres meet.
struct BruteSes {
  std::vector<Vec3d> c;
  std::vector<double> R;
  double p;
  std::vector<Vec3d> triple;
  bool inside_other(const Vec3d& y, size_t a, size_t b) const {
    for (size_t k = 0; k < c.size(); ++k)
      if (k != a && k != b && length(y - c[k]) < R[k] * (1 - 1e-12)) return true;
    return false;
  }
  BruteSes(const std::vector<Vec3d>& cc, const std::vector<double>& r, double pp) : c(cc), p(pp) {
    for (double x : r) R.push_back(x + p);
    // Triple points by solving the three sphere equations.
    for (size_t i = 0; i < c.size(); ++i)
      for (size_t j = i + 1; j < c.size(); ++j)
        for (size_t k = j + 1; k < c.size(); ++k) {
          Vec3d ex = normalize(c[j] - c[i]);
          double ii = dot(ex, c[k] - c[i]);
          Vec3d ey = normalize(c[k] - c[i] - ex * ii);
          Vec3d ez = cross(ex, ey);
          double dd = length(c[j] - c[i]), jj = dot(ey, c[k] - c[i]);
          double x = (R[i] * R[i] - R[j] * R[j] + dd * dd) / (2 * dd);
          double y = (R[i] * R[i] - R[k] * R[k] + ii * ii + jj * jj) / (2 * jj) - ii / jj * x;
          double z2 = R[i] * R[i] - x * x - y * y;
          if (z2 < 0) continue;
          for (int s = -1; s <= 1; s += 2) {
            Vec3d q = c[i] + ex * x + ey * y + ez * (s * std::sqrt(z2));
            bool ok = true;
            for (size_t l = 0; l < c.size(); ++l)
              if (l != i && l != j && l != k && length(q - c[l]) < R[l]) ok = false;
            if (ok) triple.push_back(q);
          }
        }
  }
  bool in_body(const Vec3d& x) const {
    bool in_union = false;
    for (size_t i = 0; i < c.size(); ++i) in_union = in_union || length(x - c[i]) < R[i];
    if (!in_union) return false;
    double best = HUGE_VAL;
    for (size_t i = 0; i < c.size(); ++i) {
      Vec3d v = x - c[i];
      double l = length(v);
      if (l == 0) continue;
      Vec3d y = c[i] + v * (R[i] / l);
      if (!inside_other(y, i, i)) best = std::min(best, length(y - x));
    }
    for (size_t i = 0; i < c.size(); ++i)
      for (size_t j = i + 1; j < c.size(); ++j) {
        double d = length(c[j] - c[i]);
        if (d >= R[i] + R[j] || d <= std::fabs(R[i] - R[j])) continue;
        Vec3d n = (c[j] - c[i]) / d;
        double xq = (R[i] * R[i] + d * d - R[j] * R[j]) / (2 * d);
        Vec3d m = c[i] + n * xq;
        double rho = std::sqrt(R[i] * R[i] - xq * xq);
        Vec3d w = x - m - n * dot(x - m, n);
        double lw = length(w);
        if (lw == 0) { best = std::min(best, std::hypot(dot(x - m, n), rho)); continue; }
        Vec3d y = m + w * (rho / lw);
        if (!inside_other(y, i, j)) best = std::min(best, length(y - x));
      }
    for (const Vec3d& q : triple) best = std::min(best, length(q - x));
    return best >= p;
  }
  // Midpoint rule on an n^3 grid over the bounding box of the vdW spheres.
  double volume(int n) const {
    Bounds3d b;
    for (size_t i = 0; i < c.size(); ++i) b.add_sphere(c[i], R[i] - p);
    Vec3d e = b.extent();
    Vec3d h = e / double(n);
    size_t count = 0;
    for (int ix = 0; ix < n; ++ix)
      for (int iy = 0; iy < n; ++iy)
        for (int iz = 0; iz < n; ++iz)
          count += in_body(b.lo + Vec3d{(ix + 0.5) * h.x, (iy + 0.5) * h.y, (iz + 0.5) * h.z});
    return double(count) * h.x * h.y * h.z;
  }
};

}  // namespace ocular::test
