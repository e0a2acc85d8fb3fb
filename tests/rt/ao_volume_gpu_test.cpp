// The AO density volume (gpu/layout/ao_volume.h, gpu/compute/ao_volume_builder.h) against hand-computed
// voxel sums and a plain CPU loop. Layout tests need no device; the others run on PoCL in
// CI (label gpu) and skip where there is no OpenCL platform unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "common/base/error.h"
#include "gpu/layout/ao_volume.h"
#include "gpu/compute/ao_volume_builder.h"
#include "gpu/compute/cl_context.h"
#include "gpu/layout/ao_volume_shared.h"
#include "tests/support/gpu_test_support.h"

using namespace ocular;
using namespace ocular::rt;

namespace {

const double kPi = 3.14159265358979323846;
const double kUnit = 1.0 / 65536.0;   // one fixed-point unit, in voxel volumes

SpherePrim sphere(double x, double y, double z, double r) {
  SpherePrim s{};
  s.center = {x, y, z};
  s.radius = r;
  s.atom_id = 0;
  return s;
}

CylinderPrim cylinder(Vec3d p0, Vec3d p1, double r) {
  CylinderPrim c{};
  c.p0 = p0;
  c.p1 = p1;
  c.radius = r;
  return c;
}

// Zero-volume spheres at (0,0,0) and (s,s,s): they fix the bounds (so with resolution s
// the voxels are 1 A and the origin is (-1,-1,-1)) and add nothing to any voxel.
SceneGeometry anchored(double s) {
  SceneGeometry g;
  g.spheres.push_back(sphere(0, 0, 0, 0));
  g.spheres.push_back(sphere(s, s, s, 0));
  return g;
}

size_t index_of(const AoVolume& v, int x, int y, int z) { return size_t(x) + size_t(v.nx) * (size_t(y) + size_t(v.ny) * size_t(z)); }

// Checks that every voxel but `at` is zero; returns the value at `at`.
double only_voxel(const AoVolume& v, size_t at) {
  for (size_t i = 0; i < v.density.size(); ++i)
    if (i != at) {
      EXPECT_EQ(v.density[i], 0.0f) << "voxel " << i;
    }
  return v.density.at(at);
}

// The straightforward CPU version, in double: each primitive's volume over the voxel
// volume, added to the voxel floor((p - origin) / voxel) (clamped). count[] = primitives.
void cpu_volume(const SceneGeometry& g, const AoVolume& layout, std::vector<double>* sum, std::vector<int>* count) {
  sum->assign(layout.voxel_count(), 0.0);
  count->assign(layout.voxel_count(), 0);
  const double v3 = layout.voxel_A * layout.voxel_A * layout.voxel_A;
  auto add = [&](const Vec3d& p, double volume) {
    int idx[3];
    const int n[3] = {layout.nx, layout.ny, layout.nz};
    for (int a = 0; a < 3; ++a) {
      double f = std::floor((p[a] - layout.origin[a]) / layout.voxel_A);
      idx[a] = int(std::min(std::max(f, 0.0), double(n[a] - 1)));
    }
    size_t i = index_of(layout, idx[0], idx[1], idx[2]);
    (*sum)[i] += volume / v3;
    (*count)[i] += 1;
  };
  for (const auto& s : g.spheres) add(s.center, 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius);
  for (const auto& c : g.cylinders) add((c.p0 + c.p1) * 0.5, kPi * c.radius * c.radius * length(c.p1 - c.p0));
}

// Random spheres and cylinders with coordinates on a 1/1024 A grid (so that adding 1e5
// is exact), inside [0, 64]^3 anchored at both corners (voxel 2 A at resolution 32).
SceneGeometry random_set(int spheres, int cylinders, unsigned seed) {
  std::mt19937 rng(seed);
  auto q = [&](double lo, double hi) {
    return std::round(std::uniform_real_distribution<double>(lo, hi)(rng) * 1024.0) / 1024.0;
  };
  SceneGeometry g = anchored(64);
  for (int i = 0; i < spheres; ++i) g.spheres.push_back(sphere(q(3, 61), q(3, 61), q(3, 61), q(1.0, 2.0)));
  for (int i = 0; i < cylinders; ++i) {
    Vec3d a{q(3, 59), q(3, 59), q(3, 59)};
    Vec3d b = a + Vec3d{q(-1.5, 1.5), q(-1.5, 1.5), q(-1.5, 1.5)};
    g.cylinders.push_back(cylinder(a, b, q(0.1, 0.3)));
  }
  return g;
}

class AoVolumeGpu : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (ClContext::available(&why_)) {
      cl_ = std::make_unique<ClContext>();
      builder_ = std::make_unique<AoVolumeBuilder>(*cl_);
    }
  }
  static void TearDownTestSuite() {
    builder_.reset();
    cl_.reset();
  }
  void SetUp() override { OCULAR_REQUIRE_DEVICE(cl_ != nullptr, why_); }
  static AoVolume build(const SceneGeometry& g, int resolution, AoVolumeTimings* t = nullptr) {
    AoVolumeParams p;
    p.resolution = resolution;
    return builder_->build(g, p, t);
  }

  static inline std::string why_;
  static inline std::unique_ptr<ClContext> cl_;
  static inline std::unique_ptr<AoVolumeBuilder> builder_;
};

}  // namespace

// ---- layout (host only) ----

TEST(AoVolumeLayout, DimsOriginPadding) {
  Bounds3d b;
  b.add(Vec3d{0, 0, 0});
  b.add(Vec3d{32, 16, 8});
  AoVolumeParams p;
  p.resolution = 32;
  AoVolume v = ao_volume_layout(b, p);
  EXPECT_DOUBLE_EQ(v.voxel_A, 1.0);
  EXPECT_EQ(v.nx, 34);
  EXPECT_EQ(v.ny, 18);
  EXPECT_EQ(v.nz, 10);
  EXPECT_EQ(v.origin, (Vec3d{-1, -1, -1}));
  EXPECT_EQ(v.voxel_count(), size_t(34 * 18 * 10));

  // Extents that are not whole voxels round up: voxel 2.5, y 3.3/2.5 -> 2, z flat -> 0.
  Bounds3d c;
  c.add(Vec3d{10, 20, 30});
  c.add(Vec3d{20, 23.3, 30});
  p.resolution = 4;
  v = ao_volume_layout(c, p);
  EXPECT_DOUBLE_EQ(v.voxel_A, 2.5);
  EXPECT_EQ(v.nx, 6);
  EXPECT_EQ(v.ny, 4);
  EXPECT_EQ(v.nz, 2);
  EXPECT_NEAR(v.origin.x, 7.5, 1e-12);
  EXPECT_NEAR(v.origin.y, 17.5, 1e-12);
  EXPECT_NEAR(v.origin.z, 27.5, 1e-12);

  // An extent that divides into exactly `resolution` voxels does not gain one.
  Bounds3d d;
  d.add(Vec3d{0, 0, 0});
  d.add(Vec3d{0.3, 0.1, 0.2});
  p.resolution = 3;
  v = ao_volume_layout(d, p);
  EXPECT_EQ(v.nx, 5);
  EXPECT_EQ(v.ny, 3);
  EXPECT_EQ(v.nz, 4);
}

TEST(AoVolumeLayout, RejectsBadResolutionAndHugeVolumes) {
  Bounds3d b;
  b.add(Vec3d{0, 0, 0});
  b.add(Vec3d{1, 1, 1});
  AoVolumeParams p;
  p.resolution = 0;
  EXPECT_THROW(ao_volume_layout(b, p), InputError);
  p.resolution = 510;  // 512^3 exactly: allowed
  EXPECT_EQ(ao_volume_layout(b, p).nx, 512);
  p.resolution = 511;
  try {
    ao_volume_layout(b, p);
    FAIL() << "513^3 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("513x513x513"), std::string::npos) << e.what();
  }
}

TEST(AoVolumeLayout, EmptyAndVoxelOf) {
  AoVolume e = ao_volume_layout(Bounds3d{}, AoVolumeParams{});
  EXPECT_EQ(e.voxel_count(), 1u);
  Bounds3d b;
  b.add(Vec3d{0, 0, 0});
  b.add(Vec3d{8, 8, 8});
  AoVolumeParams p;
  p.resolution = 8;
  AoVolume v = ao_volume_layout(b, p);  // voxel 1, origin -1, 10^3
  int x, y, z;
  v.voxel_of(Vec3d{2.0, 2.5, 2.999}, &x, &y, &z);  // on a boundary: the voxel above (floor)
  EXPECT_EQ(x, 3);
  EXPECT_EQ(y, 3);
  EXPECT_EQ(z, 3);
  v.voxel_of(Vec3d{-50, 100, 8.0}, &x, &y, &z);  // clamped; the upper bound is inside
  EXPECT_EQ(x, 0);
  EXPECT_EQ(y, 9);
  EXPECT_EQ(z, 9);
}

// ---- builds (OpenCL) ----

TEST_F(AoVolumeGpu, OneSphere) {
  SceneGeometry g = anchored(32);
  g.spheres.push_back(sphere(5.5, 6.5, 7.5, 0.5));
  AoVolume v = build(g, 32);
  ASSERT_EQ(v.nx, 34);
  ASSERT_EQ(v.density.size(), v.voxel_count());
  const double expected = 4.0 / 3.0 * kPi * 0.125;  // voxel volume 1
  EXPECT_NEAR(only_voxel(v, index_of(v, 6, 7, 8)), expected, kUnit);
  // A larger voxel: the same sphere at resolution 16 (voxel 2 A, origin -2).
  v = build(g, 16);
  EXPECT_NEAR(only_voxel(v, index_of(v, 3, 4, 4)), expected / 8.0, kUnit);
}

TEST_F(AoVolumeGpu, TwoSpheresInOneVoxelAdd) {
  SceneGeometry g = anchored(32);
  g.spheres.push_back(sphere(5.2, 5.2, 5.2, 0.5));
  g.spheres.push_back(sphere(5.8, 5.7, 5.6, 0.7));
  AoVolume v = build(g, 32);
  const double expected = 4.0 / 3.0 * kPi * (0.125 + 0.343);
  EXPECT_NEAR(only_voxel(v, index_of(v, 6, 6, 6)), expected, 2 * kUnit);
}

TEST_F(AoVolumeGpu, BoundaryCentersGoToTheVoxelAbove) {
  const double vol = 4.0 / 3.0 * kPi * 0.001;  // r = 0.1
  struct Case { Vec3d c; int x, y, z; };
  // origin -1, voxel 1: world 5 is grid 6.0 exactly; the corners are grid 1 and 33 (= n-1).
  for (const Case& k : {Case{{5, 5, 5}, 6, 6, 6}, Case{{5, 5.5, 7}, 6, 6, 8}, Case{{0.1, 0.1, 0.1}, 1, 1, 1},
                        Case{{31.9, 31.9, 31.9}, 32, 32, 32}}) {
    SceneGeometry g = anchored(32);
    g.spheres.push_back(sphere(k.c.x, k.c.y, k.c.z, 0.1));
    AoVolume v = build(g, 32);
    EXPECT_NEAR(only_voxel(v, index_of(v, k.x, k.y, k.z)), vol, kUnit) << k.c.x << " " << k.c.y << " " << k.c.z;
    int x, y, z;
    v.voxel_of(k.c, &x, &y, &z);
    EXPECT_EQ(index_of(v, x, y, z), index_of(v, k.x, k.y, k.z)) << "host voxel_of agrees";
  }
}

TEST_F(AoVolumeGpu, CylinderAtItsMidpoint) {
  SceneGeometry g = anchored(32);
  g.cylinders.push_back(cylinder({10.25, 10.25, 10.25}, {13.25, 14.25, 10.25}, 0.5));  // length 5
  AoVolume v = build(g, 32);
  // Midpoint (11.75, 12.25, 10.25) -> grid (12.75, 13.25, 11.25).
  EXPECT_NEAR(only_voxel(v, index_of(v, 12, 13, 11)), kPi * 0.25 * 5.0, kUnit);
}

TEST_F(AoVolumeGpu, RandomSetMatchesCpuLoop) {
  SceneGeometry g = random_set(1000, 300, 12345);
  for (int res : {32, 17}) {
    AoVolume v = build(g, res);
    AoVolumeParams p;
    p.resolution = res;
    const AoVolume layout = ao_volume_layout(g.bounds(), p);
    EXPECT_EQ(v.origin, layout.origin);
    EXPECT_EQ(v.voxel_A, layout.voxel_A);
    EXPECT_EQ(v.voxel_count(), layout.voxel_count());
    std::vector<double> sum;
    std::vector<int> count;
    cpu_volume(g, v, &sum, &count);
    ASSERT_EQ(v.density.size(), sum.size());
    double total_gpu = 0, total_cpu = 0;
    int nonzero = 0;
    for (size_t i = 0; i < sum.size(); ++i) {
      // Per primitive: half a unit of rounding, and float arithmetic (~1e-6 relative).
      const double tol = count[i] * 0.5 * kUnit + 2e-6 * sum[i] + 1e-9;
      ASSERT_NEAR(v.density[i], sum[i], tol) << "voxel " << i << " of " << count[i] << " primitives, res " << res;
      total_gpu += v.density[i];
      total_cpu += sum[i];
      nonzero += sum[i] > 0;
    }
    EXPECT_GT(nonzero, 100);
    EXPECT_NEAR(total_gpu, total_cpu, 1e-5 * total_cpu);
  }
}

TEST_F(AoVolumeGpu, FarFromTheOriginGivesTheSameGrid) {
  SceneGeometry g = random_set(1000, 100, 777);
  SceneGeometry far = g;
  const Vec3d off{1e5, -1e5, 1e5};
  for (auto& s : far.spheres) s.center += off;
  for (auto& c : far.cylinders) { c.p0 += off; c.p1 += off; }
  AoVolume a = build(g, 32), b = build(far, 32);
  ASSERT_EQ(a.voxel_count(), b.voxel_count());
  EXPECT_EQ(b.origin - a.origin, off);
  EXPECT_EQ(a.voxel_A, b.voxel_A);
  ASSERT_EQ(a.density.size(), b.density.size());
  for (size_t i = 0; i < a.density.size(); ++i) ASSERT_EQ(a.density[i], b.density[i]) << "voxel " << i;
}

TEST_F(AoVolumeGpu, EmptyGeometryIsAllZero) {
  AoVolume v = build(SceneGeometry{}, 32);
  ASSERT_EQ(v.density.size(), 1u);
  EXPECT_EQ(v.density[0], 0.0f);
  // Only zero-volume primitives: a grid of zeros.
  v = build(anchored(10), 10);
  ASSERT_EQ(v.density.size(), 12u * 12u * 12u);
  for (float d : v.density) ASSERT_EQ(d, 0.0f);
}

TEST_F(AoVolumeGpu, BitIdenticalBuilds) {
  SceneGeometry g = random_set(1000, 300, 4242);
  AoVolume a = build(g, 32), b = build(g, 32);
  AoVolumeBuilder fresh(*cl_);
  AoVolumeParams p;
  p.resolution = 32;
  AoVolume c = fresh.build(g, p);
  ASSERT_EQ(a.density.size(), b.density.size());
  EXPECT_EQ(0, std::memcmp(a.density.data(), b.density.data(), a.density.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.density.data(), c.density.data(), a.density.size() * sizeof(float)));
}

TEST_F(AoVolumeGpu, RepeatedBuildsReuseBuffersAndProgram) {
  SceneGeometry big = random_set(1000, 300, 1), small = random_set(200, 10, 2);
  AoVolumeBuilder b(*cl_);
  const int programs = cl_->program_builds();
  AoVolumeParams p;
  p.resolution = 48;
  AoVolume v;
  b.build(big, p, &v);
  const int allocations = b.buffer_allocations();
  EXPECT_GE(allocations, 4);  // grid, mask, density, spheres, cylinders
  const float* storage = v.density.data();
  for (int i = 0; i < 3; ++i) {
    b.build(big, p, &v);
    b.build(small, p, &v);  // fewer primitives, same grid: fits the buffers
  }
  EXPECT_EQ(b.buffer_allocations(), allocations);
  EXPECT_EQ(v.density.data(), storage) << "host storage reused too";
  EXPECT_EQ(cl_->program_builds(), programs) << "the kernels are compiled once per context";
  // The result after all that is still the right one (the grid was re-zeroed each time).
  AoVolume fresh = builder_->build(small, p);
  EXPECT_EQ(0, std::memcmp(fresh.density.data(), v.density.data(), v.density.size() * sizeof(float)));
}

TEST_F(AoVolumeGpu, SaturatesInsteadOfWrapping) {
  // Voxel 0.01 A: one sphere of r 0.45 is ~3.8e5 voxel volumes (> 2^32 units by itself);
  // two of r 0.2 are 33510 each: their sum (67021) passes 2^32 units only when added.
  SceneGeometry g = anchored(1);
  g.spheres.push_back(sphere(0.505, 0.505, 0.505, 0.45));
  g.spheres.push_back(sphere(0.2505, 0.2505, 0.2505, 0.2));
  g.spheres.push_back(sphere(0.2505, 0.2505, 0.2505, 0.2));
  g.spheres.push_back(sphere(0.7505, 0.7505, 0.7505, 0.2));  // alone: below saturation
  AoVolume v = build(g, 100);
  ASSERT_EQ(v.nx, 102);
  EXPECT_EQ(v.density[index_of(v, 51, 51, 51)], OCULAR_AO_SATURATED_FILL);
  EXPECT_EQ(v.density[index_of(v, 26, 26, 26)], OCULAR_AO_SATURATED_FILL);
  EXPECT_NEAR(v.density[index_of(v, 76, 76, 76)], 4.0 / 3.0 * kPi * 0.008 * 1e6, 0.05);
}

TEST_F(AoVolumeGpu, TimingsAndBadParams) {
  AoVolumeTimings t;
  build(random_set(1000, 0, 3), 32, &t);
  for (double s : {t.upload_s, t.kernel_s, t.readback_s}) {
    EXPECT_GE(s, 0.0);
    EXPECT_LT(s, 10.0);
  }
  EXPECT_GT(t.upload_s + t.kernel_s + t.readback_s, 0.0);
  EXPECT_THROW(build(random_set(10, 0, 3), 0), InputError);
  // The builder still works after a rejected build.
  EXPECT_EQ(build(anchored(4), 4).voxel_count(), 216u);
}
