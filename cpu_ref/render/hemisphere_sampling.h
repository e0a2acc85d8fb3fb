// Cosine-weighted hemisphere sampling for the reference AO estimator, in double precision.
#pragma once
#include "common/base/vec3.h"

namespace ocular {

// Right-handed orthonormal basis (t, b, n) around the unit vector n, t x b = n
// (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"): branchless and robust for
// every unit n, including n = +-z and n.z = -0.0.
void orthonormal_basis(const Vec3d& n, Vec3d* t, Vec3d* b);

// Cosine-weighted direction in the local frame (z = normal) from (u, v) in [0,1)^2;
// pdf = cos(theta) / pi. Shirley-Chiu concentric square-to-disk mapping followed by
// Malley's method (lift the disk point to the hemisphere). The mapping is continuous and
// area-preserving, so stratified (u, v) give stratified directions.
Vec3d sample_cosine_hemisphere(double u, double v);

// Local (z = n) to world, using orthonormal_basis(n).
Vec3d to_world(const Vec3d& local, const Vec3d& n);

}  // namespace ocular
