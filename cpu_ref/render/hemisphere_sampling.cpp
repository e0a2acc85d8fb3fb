#include "cpu_ref/render/hemisphere_sampling.h"

#include <cmath>

namespace ocular {

void orthonormal_basis(const Vec3d& n, Vec3d* t, Vec3d* b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  *t = Vec3d{1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  *b = Vec3d{c, sign + n.y * n.y * a, -n.y};
}

Vec3d sample_cosine_hemisphere(double u, double v) {
  constexpr double PI_OVER_4 = 0.78539816339744830962;
  constexpr double PI_OVER_2 = 1.57079632679489661923;
  const double a = 2.0 * u - 1.0;
  const double b = 2.0 * v - 1.0;
  if (a == 0.0 && b == 0.0) return Vec3d{0.0, 0.0, 1.0};
  double r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = PI_OVER_4 * (b / a);
  } else {
    r = b;
    phi = PI_OVER_2 - PI_OVER_4 * (a / b);
  }
  const double x = r * std::cos(phi);
  const double y = r * std::sin(phi);
  // Malley: z = sqrt(1 - rho^2) with rho = |r|, from r itself (not x^2 + y^2) for accuracy.
  const double z = std::sqrt(std::fmax(0.0, (1.0 - r) * (1.0 + r)));
  return Vec3d{x, y, z};
}

Vec3d to_world(const Vec3d& local, const Vec3d& n) {
  Vec3d t, b;
  orthonormal_basis(n, &t, &b);
  return t * local.x + b * local.y + n * local.z;
}

}  // namespace ocular
