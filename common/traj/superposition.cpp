#include "common/traj/superposition.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/base/error.h"

namespace ocular {

namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

// Eigenvector of the largest eigenvalue of the symmetric 4x4 matrix `a` (cyclic Jacobi
// rotations: converges quadratically; 4x4 needs a handful of sweeps).
std::array<double, 4> top_eigenvector(Mat4 a) {
  Mat4 v{};
  for (int i = 0; i < 4; ++i) v[i][i] = 1;
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0, diag = 0;
    for (int p = 0; p < 4; ++p) {
      diag += a[p][p] * a[p][p];
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    }
    if (off <= 1e-32 * diag || off == 0) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {  // A <- A J (columns p, q)
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {  // A <- J^T A (rows p, q)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i][i] > a[best][best]) best = i;
  std::array<double, 4> q{v[0][best], v[1][best], v[2][best], v[3][best]};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& x : q) x /= n;
  if (q[0] < 0)
    for (double& x : q) x = -x;  // one sign for the same rotation (deterministic output)
  return q;
}

Vec3d rotate(const std::array<double, 4>& q, const Vec3d& p) {
  const Vec3d u{q[1], q[2], q[3]};
  const double w = q[0];
  const Vec3d t = cross(u, p) * 2.0;
  return p + t * w + cross(u, t);
}

}  // namespace

Vec3d Superposition::apply(const Vec3d& p) const { return rotate(rotation, p - mobile_center) + reference_center; }

Superposition superpose(const std::vector<Vec3d>& mobile, const std::vector<Vec3d>& reference,
                        const std::vector<double>& weights) {
  const size_t n = mobile.size();
  if (n != reference.size())
    throw InputError("superposition: " + std::to_string(n) + " mobile points but " +
                     std::to_string(reference.size()) + " reference points");
  if (n == 0) throw InputError("superposition: no points to fit (the fit selection matches no atom)");
  if (!weights.empty() && weights.size() != n) throw InputError("superposition: one weight a point is needed");
  double wsum = 0;
  Vec3d cm{0, 0, 0}, cr{0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!std::isfinite(w) || w < 0) throw InputError("superposition: weights must be finite and >= 0");
    if (!is_finite(mobile[i]) || !is_finite(reference[i]))
      throw InputError("superposition: point " + std::to_string(i) + " is not finite");
    wsum += w;
    cm += mobile[i] * w;
    cr += reference[i] * w;
  }
  if (!(wsum > 0)) throw InputError("superposition: the weights sum to 0");
  cm = cm / wsum;
  cr = cr / wsum;
  double s[3][3] = {};
  for (size_t i = 0; i < n; ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    const Vec3d m = mobile[i] - cm, r = reference[i] - cr;
    const double mv[3] = {m.x, m.y, m.z}, rv[3] = {r.x, r.y, r.z};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s[a][b] += w * mv[a] * rv[b];
  }
  const double sxx = s[0][0], sxy = s[0][1], sxz = s[0][2], syx = s[1][0], syy = s[1][1], syz = s[1][2],
               szx = s[2][0], szy = s[2][1], szz = s[2][2];
  const Mat4 key{{{sxx + syy + szz, syz - szy, szx - sxz, sxy - syx},
                  {syz - szy, sxx - syy - szz, sxy + syx, szx + sxz},
                  {szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy},
                  {sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz}}};
  Superposition out;
  out.rotation = top_eigenvector(key);
  out.mobile_center = cm;
  out.reference_center = cr;
  // (E0 - 2 lambda) / n loses the RMSD to cancellation near 0 (about sqrt(eps) times the
  // sets' radius); the residual of the fitted points is exact to rounding.
  double sum = 0;
  for (size_t i = 0; i < n; ++i)
    sum += (weights.empty() ? 1.0 : weights[i]) * length2(out.apply(mobile[i]) - reference[i]);
  out.rmsd_A = std::sqrt(sum / wsum);
  return out;
}

double rmsd_A(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
  if (a.size() != b.size() || a.empty()) throw InputError("rmsd: the point sets differ in size or are empty");
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += length2(a[i] - b[i]);
  return std::sqrt(sum / double(a.size()));
}

}  // namespace ocular
