// The rt backend's AO approximations on known answers: object-space AO of an isolated
// sphere is exactly 1 (its own volume is taken out), and below 1 where two spheres
// touch; screen-space AO and depth darkening leave an isolated sphere's interior at ~1;
// on crambin the methods give visibly different AO planes; `none` gives exactly 1.
// The density volume is built here on the CPU on ao_volume_layout's grid with the rules
// of gpu/layout/ao_volume.h (each primitive's volume in the voxel that holds its center,
// divided by the voxel volume), so most tests do not depend on the OpenCL builder; the
// last ones repeat the known answers with the OpenCL builder's volume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/render/camera.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "gpu/layout/ao_volume.h"
#include "gpu/compute/ao_volume_builder.h"
#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "gpu/raster/rt_ao_passes.h"
#include "gpu/raster/rt_renderer.h"
#include "tests/support/cl_test_support.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

using rt::AoVolume;
using rt::RtRenderer;

RtRenderer& renderer() { return test::shared_rt_renderer(); }

constexpr double kPi = 3.14159265358979323846;

// gpu/layout/ao_volume.h's rules on the CPU, on ao_volume_layout's grid (bounds padded by one
// voxel, cubic voxels of longest extent / resolution): each primitive's volume
// (4/3 pi r^3 or pi r^2 L, at the sphere center / cylinder midpoint) added to voxel
// floor((c - origin) / voxel), divided by the voxel volume; summed in double.
AoVolume cpu_ao_volume(const SceneGeometry& g, int resolution) {
  rt::AoVolumeParams params;
  params.resolution = resolution;
  AoVolume v = rt::ao_volume_layout(g.bounds(), params);
  std::vector<double> acc(v.voxel_count(), 0.0);
  const double voxel3 = v.voxel_A * v.voxel_A * v.voxel_A;
  auto add = [&](const Vec3d& c, double volume) {
    const Vec3d rel = (c - v.origin) / v.voxel_A;
    const int n[3] = {v.nx, v.ny, v.nz};
    int ix[3];
    for (int a = 0; a < 3; ++a) ix[a] = std::clamp(int(std::floor(rel[a])), 0, n[a] - 1);
    acc[size_t(ix[0]) + size_t(v.nx) * (size_t(ix[1]) + size_t(v.ny) * size_t(ix[2]))] += volume / voxel3;
  };
  for (const auto& s : g.spheres) add(s.center, 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius);
  for (const auto& c : g.cylinders) add((c.p0 + c.p1) * 0.5, kPi * c.radius * c.radius * length(c.p1 - c.p0));
  v.density.assign(acc.begin(), acc.end());
  return v;
}

Scene settings_for(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  return s;
}

struct AoSummary {
  size_t covered = 0;
  double mean = 0, min = 1, max = 0;
};

AoSummary summarize(const Frame& f) {
  AoSummary s;
  double sum = 0;
  for (size_t p = 0; p < f.pixel_count(); ++p) {
    if (f.atom_id[p] < 0) {
      EXPECT_EQ(f.ao[p], 1.0f) << "background AO must be 1";
      continue;
    }
    ++s.covered;
    sum += f.ao[p];
    s.min = std::min(s.min, double(f.ao[p]));
    s.max = std::max(s.max, double(f.ao[p]));
  }
  s.mean = s.covered ? sum / s.covered : 1.0;
  return s;
}

// Minimum AO over the pixels whose center ray passes within `fraction` of the sphere's
// radius of its center (the interior, away from the silhouette).
double interior_min(const Frame& f, const Camera& cam, const Vec3d& c, double r, double fraction) {
  double m = 1;
  for (int j = 0; j < f.height; ++j)
    for (int i = 0; i < f.width; ++i) {
      const Ray ray = cam.generate_ray(i + 0.5, j + 0.5);
      const Vec3d oc = c - ray.origin;
      const Vec3d perp = oc - ray.dir * dot(oc, ray.dir);
      if (length(perp) > fraction * r) continue;
      m = std::min(m, double(f.ao[size_t(j) * f.width + i]));
    }
  return m;
}

TEST(RtAo, ObjectSpaceIsolatedSphereIsExactlyOne) {
  REQUIRE_GL();
  for (Projection proj : {Projection::Perspective, Projection::Orthographic})
    for (int res : {1, 2, 3, 8, 32, 64}) {
      for (const Vec3d& c : {Vec3d{0, 0, 0}, Vec3d{3.3, -1.7, 12.1}, Vec3d{1e5, 2e4, -3e4}}) {
        SceneGeometry g;
        g.spheres.push_back({c, 1.7, Rgb(0.8f, 0.8f, 0.8f), 0});
        const AoVolume vol = cpu_ao_volume(g, res);
        CameraSpec spec;
        spec.projection = proj;
        spec.view_direction = Vec3d{0.3, -0.2, -1};
        const Camera cam = frame_sphere(c, 1.7, spec, 96, 80);
        Scene s = settings_for(96, 80);
        s.ao.density_scale_g = 5.0;  // any remaining self-occlusion would show
        const Frame f = renderer().render(g, cam, s, AoMethod::Object, &vol);
        const AoSummary a = summarize(f);
        ASSERT_GT(a.covered, 1000u);
        for (size_t p = 0; p < f.pixel_count(); ++p)
          ASSERT_EQ(f.ao[p], 1.0f) << "resolution " << res << " pixel " << p;
      }
    }
}

TEST(RtAo, ObjectSpaceTouchingSpheresAreOccluded) {
  REQUIRE_GL();
  SceneGeometry g;
  g.spheres.push_back({Vec3d{-1.7, 0, 0}, 1.7, Rgb(0.8f, 0.8f, 0.8f), 0});
  g.spheres.push_back({Vec3d{1.7, 0, 0}, 1.7, Rgb(0.8f, 0.8f, 0.8f), 1});
  CameraSpec spec;
  spec.view_direction = Vec3d{0, -0.3, -1};
  const Camera cam = frame_sphere(Vec3d{0, 0, 0}, 3.6, spec, 160, 120);
  const Scene s = settings_for(160, 120);
  // The sample at p + lambda n sees only the voxels next to the surface point: the
  // contact shows where the other sphere's center voxel is adjacent, i.e. for voxels
  // not much smaller than the spheres (at 4 voxels across, 1.7 A voxels, it no longer does).
  for (int res : {2, 3}) {
    const AoVolume vol = cpu_ao_volume(g, res);
    const Frame f = renderer().render(g, cam, s, AoMethod::Object, &vol);
    const AoSummary a = summarize(f);
    // Where the other sphere's voxel is within reach of the sample, AO drops; pixels far
    // from the contact keep 1.
    size_t occluded = 0;
    for (size_t p = 0; p < f.pixel_count(); ++p) occluded += f.atom_id[p] >= 0 && f.ao[p] < 0.99f;
    std::printf("[ao] object-space, touching spheres, resolution %d (voxel %.2f A): min %.4f mean %.4f, %zu of %zu "
                "covered pixels < 0.99\n",
                res, vol.voxel_A, a.min, a.mean, occluded, a.covered);
    EXPECT_LT(a.min, 0.99) << res;
    EXPECT_GT(occluded, 50u) << res;
    EXPECT_EQ(a.max, 1.0) << res;
  }
}

TEST(RtAo, ScreenSpaceAndDarkeningLeaveIsolatedSphereAtOne) {
  REQUIRE_GL();
  const Vec3d c{2, -3, 5};
  const double r = 3.0;
  SceneGeometry g;
  g.spheres.push_back({c, r, Rgb(0.8f, 0.8f, 0.8f), 0});
  for (Projection proj : {Projection::Perspective, Projection::Orthographic}) {
    CameraSpec spec;
    spec.projection = proj;
    spec.margin = 1.6;  // background all around
    const Camera cam = frame_sphere(c, r, spec, 200, 160);
    Scene s = settings_for(200, 160);
    for (AoMethod m : {AoMethod::Screen, AoMethod::Darkening}) {
      const Frame f = renderer().render(g, cam, s, m, nullptr);
      const AoSummary all = summarize(f);
      const double in90 = interior_min(f, cam, c, r, 0.9), in70 = interior_min(f, cam, c, r, 0.7);
      std::printf("[ao] isolated sphere, %s, %s: interior (0.7 r) min %.7f, (0.9 r) min %.7f, all covered min %.7f\n",
                  to_string(m), proj == Projection::Perspective ? "persp" : "ortho", in70, in90, all.min);
      // Measured: exactly 1 on every covered pixel, rim included (a convex surface never
      // lies in front of its own normal-oriented hemisphere samples, and the Gaussian of
      // a convex depth is >= the depth); asserted with a float-rounding margin.
      EXPECT_GE(in70, 1.0 - 1e-6) << to_string(m);
      EXPECT_GE(in90, 1.0 - 1e-6) << to_string(m);
    }
  }
}

struct CrambinScene {
  Scene scene;
  SceneGeometry geometry;
  Camera camera;
};

CrambinScene crambin(int w, int h) {
  CrambinScene c;
  c.scene = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Spacefill);
  load_scene_structures(c.scene);
  c.scene.image.width = w;
  c.scene.image.height = h;
  c.geometry = build_geometry(c.scene);
  c.camera = make_camera(c.scene, c.geometry);
  return c;
}

TEST(RtAo, MethodsDifferOnCrambinAndNoneIsOne) {
  REQUIRE_GL();
  CrambinScene c = crambin(320, 240);
  const AoVolume vol = cpu_ao_volume(c.geometry, c.scene.ao.volume_resolution);
  std::vector<std::pair<AoMethod, AoSummary>> results;
  std::vector<Frame> frames;
  for (AoMethod m : {AoMethod::Object, AoMethod::Screen, AoMethod::Darkening, AoMethod::None}) {
    const Frame f = renderer().render(c.geometry, c.camera, c.scene, m, m == AoMethod::Object ? &vol : nullptr);
    const AoSummary a = summarize(f);
    std::printf("[ao] crambin spacefill %s: mean %.4f min %.4f max %.4f over %zu covered pixels\n", to_string(m),
                a.mean, a.min, a.max, a.covered);
    EXPECT_GE(a.min, 0.0);
    EXPECT_LE(a.max, 1.0);
    EXPECT_EQ(f.metadata.at("ocular:ao_method"), to_string(m));
    results.push_back({m, a});
    frames.push_back(f);
  }
  for (size_t p = 0; p < frames[3].pixel_count(); ++p) ASSERT_EQ(frames[3].ao[p], 1.0f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(results[k].second.mean, 1.0) << to_string(results[k].first);
    EXPECT_LT(results[k].second.min, 0.8) << to_string(results[k].first);
    for (int l = k + 1; l < 3; ++l) {
      double diff = 0;  // mean |AO_k - AO_l| over covered pixels
      size_t n = 0;
      for (size_t p = 0; p < frames[k].pixel_count(); ++p)
        if (frames[k].atom_id[p] >= 0) {
          diff += std::fabs(frames[k].ao[p] - frames[l].ao[p]);
          ++n;
        }
      diff /= double(n);
      std::printf("[ao] crambin mean |AO(%s) - AO(%s)| = %.4f\n", to_string(results[k].first),
                  to_string(results[l].first), diff);
      EXPECT_GT(diff, 0.02);
    }
  }
  // Object-space AO depends on the volume's resolution: at the default (32 voxels across
  // crambin, ~1.1 A voxels, smaller than the atoms) the sample reaches few neighbours.
  for (int res : {4, 8, 16, 32, 64}) {
    const AoVolume v = cpu_ao_volume(c.geometry, res);
    const AoSummary a = summarize(renderer().render(c.geometry, c.camera, c.scene, AoMethod::Object, &v));
    std::printf("[ao] crambin object-space, resolution %d (voxel %.2f A): mean %.4f min %.4f\n", res, v.voxel_A, a.mean,
                a.min);
  }
  // AO darkens the color: same image with AO none is brighter everywhere.
  for (size_t p = 0; p < frames[0].pixel_count(); ++p)
    if (frames[0].atom_id[p] >= 0) {
      ASSERT_LE(frames[0].rgba[4 * p], frames[3].rgba[4 * p] + 1e-6f);
    }
}


struct ClBuilder {
  rt::ClContext cl;
  rt::AoVolumeBuilder builder{cl};
  AoVolume build(const SceneGeometry& g, int resolution) {
    rt::AoVolumeParams p;
    p.resolution = resolution;
    return builder.build(g, p);
  }
};

ClBuilder& cl_builder() {
  static std::unique_ptr<ClBuilder> b = std::make_unique<ClBuilder>();
  return *b;
}

TEST(RtAoOpenCl, IsolatedSphereIsExactlyOneWithTheBuildersVolume) {
  REQUIRE_GL();
  REQUIRE_CL();
  for (int res : {1, 2, 5, 32, 100}) {
    for (const Vec3d& c : {Vec3d{0, 0, 0}, Vec3d{3.3, -1.7, 12.1}, Vec3d{1e5, 2e4, -3e4}}) {
      for (double r : {0.4, 1.7, 6.0}) {
        SceneGeometry g;
        g.spheres.push_back({c, r, Rgb(0.8f, 0.8f, 0.8f), 0});
        const AoVolume vol = cl_builder().build(g, res);
        const Camera cam = frame_sphere(c, r, CameraSpec{}, 64, 48);
        Scene s = settings_for(64, 48);
        s.ao.density_scale_g = 5.0;
        const Frame f = renderer().render(g, cam, s, AoMethod::Object, &vol);
        ASSERT_GT(summarize(f).covered, 500u);
        for (size_t p = 0; p < f.pixel_count(); ++p)
          ASSERT_EQ(f.ao[p], 1.0f) << "resolution " << res << " r " << r << " pixel " << p;
      }
    }
  }
  // A lone cylinder (its volume at the midpoint) is unoccluded too.
  SceneGeometry g;
  g.cylinders.push_back({Vec3d{-2, 1, 0}, Vec3d{3, -1, 1}, 0.5, Rgb(1, 1, 1), 0, true, true});
  const AoVolume vol = cl_builder().build(g, 3);
  const Camera cam = frame_sphere(Vec3d{0.5, 0, 0.5}, 3.0, CameraSpec{}, 64, 48);
  const Frame f = renderer().render(g, cam, settings_for(64, 48), AoMethod::Object, &vol);
  ASSERT_GT(summarize(f).covered, 200u);
  for (size_t p = 0; p < f.pixel_count(); ++p) ASSERT_EQ(f.ao[p], 1.0f) << p;
}

TEST(RtAoOpenCl, CrambinMatchesTheCpuVolume) {
  REQUIRE_GL();
  REQUIRE_CL();
  CrambinScene c = crambin(320, 240);
  for (int res : {8, 32}) {
    const AoVolume cpu = cpu_ao_volume(c.geometry, res), gpu_vol = cl_builder().build(c.geometry, res);
    const Frame a = renderer().render(c.geometry, c.camera, c.scene, AoMethod::Object, &cpu);
    const Frame b = renderer().render(c.geometry, c.camera, c.scene, AoMethod::Object, &gpu_vol);
    double worst = 0;
    for (size_t p = 0; p < a.pixel_count(); ++p) worst = std::max(worst, double(std::fabs(a.ao[p] - b.ao[p])));
    std::printf("[ao] crambin object-space, resolution %d: max |AO(CPU volume) - AO(OpenCL volume)| = %.2e\n", res,
                worst);
    EXPECT_LT(worst, 1e-3) << res;
  }
}

TEST(RtAo, ParametersAreValidated) {
  REQUIRE_GL();
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0});
  Camera cam(Projection::Perspective, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 10, 16, 16);
  Scene s = settings_for(16, 16);
  s.ao.ssao_samples = 0;
  EXPECT_THROW(renderer().render(g, cam, s, AoMethod::Screen, nullptr), InputError);
  s = settings_for(16, 16);
  s.ao.darkening_sigma_px = -1;
  EXPECT_THROW(renderer().render(g, cam, s, AoMethod::Darkening, nullptr), InputError);
  AoVolume bad;
  bad.nx = bad.ny = bad.nz = 2;  // no densities
  EXPECT_THROW(renderer().render(g, cam, settings_for(16, 16), AoMethod::Object, &bad), InputError);
}

TEST(RtAo, KernelAndWeights) {
  const std::vector<float> k = rt::ssao_kernel(16);
  ASSERT_EQ(k.size(), 64u);
  for (int i = 0; i < 16; ++i) {
    const double len = std::sqrt(k[4 * i] * k[4 * i] + k[4 * i + 1] * k[4 * i + 1] + k[4 * i + 2] * k[4 * i + 2]);
    EXPECT_GT(k[4 * i + 2], 0.0f);
    EXPECT_LE(len, 1.0 + 1e-6);
    EXPECT_GE(len, 0.1 - 1e-6);
  }
  const std::vector<float> w = rt::darkening_weights(8.0);
  ASSERT_EQ(w.size(), 25u);  // ceil(3 sigma) + 1
  double sum = w[0];
  for (size_t i = 1; i < w.size(); ++i) sum += 2 * w[i];
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_EQ(rt::darkening_weights(0.0).size(), 1u);
}

}  // namespace
}  // namespace ocular
