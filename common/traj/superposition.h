// Optimal rigid superposition of one set of points onto another (least-squares RMSD):
// the quaternion method (Horn 1987; Coutsias, Seok and Dill 2004): the rotation is the
// eigenvector of the largest eigenvalue of the symmetric 4x4 key matrix built from the
// correlation of the centred sets; the RMSD is the residual of the fitted points (not
// (E0 - 2 lambda_max) / n, which cancels near 0). Double precision; a proper rotation
// always (never a reflection).
#pragma once
#include <array>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

struct Superposition {
  double rmsd_A = 0;                    // after the fit
  std::array<double, 4> rotation{1, 0, 0, 0};  // unit quaternion (w, x, y, z)
  Vec3d mobile_center, reference_center;       // centroids (weighted where weights are given)
  // The fitted position of a mobile point: R (p - mobile_center) + reference_center.
  Vec3d apply(const Vec3d& p) const;
};

// Superposes `mobile` onto `reference` (same size, >= 1 point; weights, if not empty, one
// per point, >= 0 with a positive sum). InputError for mismatched sizes, no points, bad
// weights or non-finite coordinates.
Superposition superpose(const std::vector<Vec3d>& mobile, const std::vector<Vec3d>& reference,
                        const std::vector<double>& weights = {});

// The RMSD of two point sets as they are (no fit).
double rmsd_A(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b);

}  // namespace ocular
