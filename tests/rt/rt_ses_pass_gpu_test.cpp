// The rt backend's SES pass (gpu/raster/rt_ses_pass.h) against closed forms, through RtRenderer
// with patch buffers converted from the reference's Contour-Buildup
// (tests/support/ses_patches_from_cpu.h). The reference image of a small cluster is ray marched in
// double precision on the exact SES solid {x : dist(x, exterior of the SAS union) >= p},
// the distance to the union's boundary taken over its faces (radial projections), edges
// (nearest points of the intersection circles) and vertices: coverage, depth, normals and
// atom ids are compared pixel by pixel, and every pixel of each patch kind drawn alone
// must lie on that SES. One atom (a sphere), two atoms (torus; thin and fat tubes), three
// atoms (concave patches, overlapping fixed probes), a spindle torus, orthographic views,
// far from the origin; crambin at three probe radii (no NaN/inf, no holes the exact SES
// covers, vdW silhouette covered, depth between the SAS and vdW hits, hits on the exact
// SES, nothing of the SES in front of them); then through Backend with the OpenCL
// Contour-Buildup (same image as the CPU patches, every AO method) and object-space AO's
// self-occlusion correction for SES atoms. Skips without EGL (and OpenCL, for Backend)
// unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/render/camera.h"
#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "gpu/rt_backend.h"
#include "gpu/raster/rt_view.h"
#include "tests/support/rt_test_support.h"
#include "tests/support/ses_patches_from_cpu.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Z tolerance against the exact SES (A): llvmpipe gives <= 5e-5 with the stabilized
// quartic and Newton polishing; the naive Ferrari factorization without polishing gives 7e-4.
constexpr double kDepthTol = 2.5e-4;

// The exact SES by its distance function (double precision, brute force over the atoms
// near the point: only boundary parts within p of x matter for dist >= p).
struct SesReference {
  std::vector<Vec3d> c;
  std::vector<double> R;  // SAS radii
  double p = 0;
  double R_max = 0;
  const std::vector<size_t>* subset = nullptr;  // if set: the only atoms near() looks at

  // Restricts near() to the atoms whose SAS sphere comes within p of the ray's line (every
  // later query lies on that ray); `storage` must outlive the queries.
  void restrict_to_ray(const Ray& r, std::vector<size_t>* storage) {
    storage->clear();
    for (size_t k = 0; k < c.size(); ++k) {
      const Vec3d oc = c[k] - r.origin;
      const Vec3d perp = oc - r.dir * dot(oc, r.dir);
      const double lim = R[k] + p + 1e-3;
      if (dot(perp, perp) < lim * lim) storage->push_back(k);
    }
    subset = storage;
  }

  void finish() {
    R_max = 0;
    for (double r : R) R_max = std::max(R_max, r);
  }
  // Atoms whose SAS sphere comes within `reach` of x.
  void near(const Vec3d& x, double reach, std::vector<size_t>* out) const {
    out->clear();
    const size_t n = subset ? subset->size() : c.size();
    for (size_t s = 0; s < n; ++s) {
      const size_t k = subset ? (*subset)[s] : s;
      const Vec3d v = x - c[k];
      const double lim = R[k] + reach;
      if (dot(v, v) < lim * lim) out->push_back(k);
    }
  }
  bool in_ball(const Vec3d& y, const std::vector<size_t>& nb, size_t s0, size_t s1, size_t s2) const {
    for (size_t k : nb) {
      if (k == s0 || k == s1 || k == s2) continue;
      if (length(y - c[k]) < R[k] - 1e-12) return true;
    }
    return false;
  }
  // Distance from x to the boundary of the SAS union (exact when it is below the reach
  // the neighbour list was made with) and the nearest boundary point.
  double boundary_distance(const Vec3d& x, const std::vector<size_t>& nb, Vec3d* nearest) const {
    const size_t none = size_t(-1);
    double best = kInf;
    auto consider = [&](const Vec3d& y) {
      const double d = length(x - y);
      if (d < best) {
        best = d;
        *nearest = y;
      }
    };
    for (size_t i : nb) {
      const Vec3d v = x - c[i];
      const double L = length(v);
      if (L == 0) continue;
      const Vec3d y = c[i] + v * (R[i] / L);
      if (!in_ball(y, nb, i, none, none)) consider(y);
    }
    for (size_t ii = 0; ii < nb.size(); ++ii)
      for (size_t jj = ii + 1; jj < nb.size(); ++jj) {
        const size_t i = nb[ii], j = nb[jj];
        const Vec3d D = c[j] - c[i];
        const double d = length(D);
        if (!(d < R[i] + R[j]) || d <= std::fabs(R[i] - R[j])) continue;
        const double a = (R[i] * R[i] + d * d - R[j] * R[j]) / (2 * d);
        const double h = std::sqrt(std::max(R[i] * R[i] - a * a, 0.0));
        const Vec3d nn = D / d, m = c[i] + nn * a;
        Vec3d w = x - m;
        w = w - nn * dot(w, nn);
        if (length(w) < 1e-12) w = cap_frame_e1(nn);
        const Vec3d y = m + normalize(w) * h;
        if (length(x - y) < best && !in_ball(y, nb, i, j, none)) consider(y);
        for (size_t kk = jj + 1; kk < nb.size(); ++kk) {
          const size_t k = nb[kk];
          const Vec3d ck = c[k] - c[i];
          const double ix = dot(nn, ck);
          Vec3d ey = ck - nn * ix;
          const double jl = length(ey);
          if (jl < 1e-12) continue;
          ey = ey / jl;
          const Vec3d ez = cross(nn, ey);
          const double px = (R[i] * R[i] - R[j] * R[j] + d * d) / (2 * d);
          const double py = (R[i] * R[i] - R[k] * R[k] + ix * ix + jl * jl) / (2 * jl) - ix / jl * px;
          const double pz2 = R[i] * R[i] - px * px - py * py;
          if (pz2 < 0) continue;
          for (double sg : {-1.0, 1.0}) {
            const Vec3d y3 = c[i] + nn * px + ey * py + ez * (sg * std::sqrt(pz2));
            if (length(x - y3) < best && !in_ball(y3, nb, i, j, k)) consider(y3);
          }
        }
      }
    return best;
  }
  bool in_union(const Vec3d& x, const std::vector<size_t>& nb) const {
    for (size_t k : nb)
      if (length(x - c[k]) < R[k]) return true;
    return false;
  }
  // x - (distance of x to the SES solid's complement... ) : dist(x, exterior of the SAS
  // union) - p: >= 0 inside the SES solid, 0 on the SES; -p outside the SAS union.
  double excess(const Vec3d& x, Vec3d* nearest = nullptr) const {
    thread_local std::vector<size_t> nb;
    near(x, p + 1e-6, &nb);
    if (!in_union(x, nb)) return -p;
    Vec3d y;
    const double d = boundary_distance(x, nb, &y);
    if (nearest) *nearest = y;
    return std::min(d, 2 * p + 1.0) - p;
  }
  bool inside(const Vec3d& x) const { return excess(x) >= 0; }
  // First hit of the ray with the SES solid: t, outward normal (toward the probe).
  bool hit(const Ray& r, double* t_out, Vec3d* normal) const {
    double t0 = kInf, t1 = -kInf;
    for (size_t k = 0; k < c.size(); ++k) {
      const Vec3d oc = r.origin - c[k];
      const double b = dot(oc, r.dir), disc = b * b - (dot(oc, oc) - R[k] * R[k]);
      if (disc < 0) continue;
      t0 = std::min(t0, -b - std::sqrt(disc));
      t1 = std::max(t1, -b + std::sqrt(disc));
    }
    if (!(t1 > t0)) return false;
    const double step = 0.01;
    double prev = std::max(t0, 0.0);
    for (double t = prev + step; t <= t1 + step; t += step) {
      if (!inside(r.origin + r.dir * t)) {
        prev = t;
        continue;
      }
      double lo = prev, hi = t;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(r.origin + r.dir * mid) ? hi : lo) = mid;
      }
      *t_out = hi;
      const Vec3d x = r.origin + r.dir * hi;
      Vec3d y = x;
      excess(x, &y);
      Vec3d nrm = y - x;
      if (length(nrm) < 1e-9) {  // p = 0: the normal of the nearest sphere
        double bestd = kInf;
        for (size_t k = 0; k < c.size(); ++k) {
          const double e = std::fabs(length(x - c[k]) - R[k]);
          if (e < bestd) { bestd = e; nrm = x - c[k]; }
        }
      }
      *normal = normalize(nrm);
      if (dot(*normal, r.dir) > 0) *normal = -*normal;
      return true;
    }
    return false;
  }
};

SesSurfacePrim make_prim(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe) {
  SesSurfacePrim s;
  s.probe_A = probe;
  for (size_t k = 0; k < centers.size(); ++k)
    s.atoms.push_back({centers[k], radii[k], Rgb(0.3f + 0.2f * float(k), 0.5f, 0.7f), int32_t(10 + k)});
  return s;
}

SesReference make_reference(const SesSurfacePrim& s) {
  SesReference r;
  r.p = s.probe_A;
  for (const SesAtom& a : s.atoms) {
    r.c.push_back(a.center);
    r.R.push_back(a.radius_A + s.probe_A);
  }
  r.finish();
  return r;
}

Scene settings(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  s.image.background = Rgb(0.2f, 0.3f, 0.4f);
  s.aovs.depth = s.aovs.normal = s.aovs.albedo = s.aovs.atom_id = true;
  return s;
}

struct Rendered {
  Frame frame;
  rt::RtStats stats;
  rt::SesPatchBuffers patches;
  SesPatches cpu;
};

enum class Only { All, Convex, Saddle, Concave };

// One kind of patch only: the others emptied (convex patches off by flagging every atom buried).
rt::SesPatchBuffers only(rt::SesPatchBuffers b, Only which) {
  if (which == Only::All) return b;
  if (which != Only::Convex)
    for (rt::SesAtomGpu& a : b.atoms) a.ids[3] |= 1;
  if (which != Only::Saddle) b.tori.clear();
  if (which != Only::Concave) b.probes.clear();
  return b;
}

Frame render_buffers(const SesSurfacePrim& surf, const rt::SesPatchBuffers& b, const Vec3d& local, const Camera& cam,
                     rt::RtStats* st, AoMethod method = AoMethod::None) {
  SceneGeometry g;
  g.ses_surfaces.push_back(surf);  // for the view's bounds only: RtRenderer draws RtMeshInput
  rt::RtMeshInput in;
  in.ses.push_back({&b, local, 0});
  constexpr double kPi = 3.14159265358979323846;
  for (const SesAtom& a : surf.atoms) in.proxies.push_back({a.center, 4.0 / 3.0 * kPi * std::pow(a.radius_A, 3)});
  const Scene s = settings(cam.width(), cam.height());
  return test::shared_rt_renderer().render(g, cam, s, method, nullptr, &in, st);
}

Vec3d view_origin(const SesSurfacePrim& surf, const Camera& cam) {
  SceneGeometry g;
  g.ses_surfaces.push_back(surf);
  return rt::make_rt_view(cam, g.bounds()).local_origin;
}

// Renders `surf` with rt (SES pass only), buffers relative to `origin` (default: the view's).
Rendered render_ses(const SesSurfacePrim& surf, const Camera& cam, std::optional<Vec3d> origin = std::nullopt,
                    AoMethod method = AoMethod::None) {
  const Vec3d local = origin ? *origin : view_origin(surf, cam);
  Rendered r;
  r.patches = test::ses_patches_from_cpu(surf, local, &r.cpu);
  r.frame = render_buffers(surf, r.patches, local, cam, &r.stats, method);
  return r;
}

// Covered pixels whose hit (eye + z dir) is not on the exact SES (|excess| > tol), every
// `stride`-th pixel in x and y.
size_t off_surface_pixels(const Frame& f, const Camera& cam, SesReference ref, double tol, int stride,
                          size_t* checked, double* worst) {
  std::vector<size_t> on_ray;
  size_t off = 0;
  *checked = 0;
  *worst = 0;
  for (int j = 0; j < cam.height(); j += stride)
    for (int i = 0; i < cam.width(); i += stride) {
      const size_t q = size_t(j) * cam.width() + i;
      if (f.atom_id[q] < 0) continue;
      const Ray r = cam.generate_ray(i + 0.5, j + 0.5);
      ref.restrict_to_ray(r, &on_ray);
      const double e = std::fabs(ref.excess(r.origin + r.dir * double(f.z[q])));
      ++*checked;
      *worst = std::max(*worst, e);
      off += e > tol;
    }
  return off;
}

struct Comparison {
  size_t ref_px = 0, rt_px = 0, compared = 0;
  size_t interior_missing = 0;  // reference interior pixel (4 neighbours covered) not covered by rt
  size_t interior_extra = 0;    // rt covered where the reference and its 4 neighbours are not
  double depth_max = 0, normal_max_deg = 0;
  std::vector<double> ref_t;
  std::vector<Vec3d> ref_x;
};

Comparison compare_with_reference(const Frame& f, const Camera& cam, const SesReference& ref) {
  const int W = cam.width(), H = cam.height();
  Comparison c;
  c.ref_t.assign(size_t(W) * H, kInf);
  c.ref_x.assign(size_t(W) * H, Vec3d{0, 0, 0});
  std::vector<Vec3d> ref_n(size_t(W) * H);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Ray r = cam.generate_ray(i + 0.5, j + 0.5);
      double t;
      Vec3d nrm;
      const size_t q = size_t(j) * W + i;
      if (ref.hit(r, &t, &nrm)) {
        c.ref_t[q] = t;
        c.ref_x[q] = r.origin + r.dir * t;
        ref_n[q] = nrm;
      }
    }
  auto ref_cov = [&](int i, int j) { return i >= 0 && j >= 0 && i < W && j < H && std::isfinite(c.ref_t[size_t(j) * W + i]); };
  auto rt_cov = [&](int i, int j) { return i >= 0 && j >= 0 && i < W && j < H && f.atom_id[size_t(j) * W + i] >= 0; };
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t q = size_t(j) * W + i;
      const bool a = ref_cov(i, j), b = rt_cov(i, j);
      c.ref_px += a;
      c.rt_px += b;
      const bool ref_interior = a && ref_cov(i - 1, j) && ref_cov(i + 1, j) && ref_cov(i, j - 1) && ref_cov(i, j + 1);
      const bool ref_exterior = !a && !ref_cov(i - 1, j) && !ref_cov(i + 1, j) && !ref_cov(i, j - 1) && !ref_cov(i, j + 1);
      if (ref_interior && !b) ++c.interior_missing;
      if (ref_exterior && b) ++c.interior_extra;
      if (!(ref_interior && b)) continue;
      ++c.compared;
      c.depth_max = std::max(c.depth_max, std::fabs(double(f.z[q]) - c.ref_t[q]));
      const Vec3d n{f.normal[3 * q], f.normal[3 * q + 1], f.normal[3 * q + 2]};
      const double cosang = std::clamp(dot(n, ref_n[q]) / std::max(length(n), 1e-30), -1.0, 1.0);
      c.normal_max_deg = std::max(c.normal_max_deg, std::acos(cosang) * 180.0 / 3.14159265358979323846);
    }
  return c;
}

// Uncovered pixels whose four neighbours are all covered.
size_t hole_pixels(const Frame& f) {
  size_t holes = 0;
  const int W = f.width, H = f.height;
  auto cov = [&](int i, int j) { return f.atom_id[size_t(j) * W + i] >= 0; };
  for (int j = 1; j + 1 < H; ++j)
    for (int i = 1; i + 1 < W; ++i)
      if (!cov(i, j) && cov(i - 1, j) && cov(i + 1, j) && cov(i, j - 1) && cov(i, j + 1)) ++holes;
  return holes;
}

Camera camera_looking_at(Vec3d target, Vec3d offset, int w = 160, int h = 120, double fov = 30) {
  return Camera(Projection::Perspective, target + offset, target, {0, 1, 0}, fov, 10.0, w, h);
}

Camera ortho_looking_at(Vec3d target, Vec3d offset, double height_A = 10.0) {
  return Camera(Projection::Orthographic, target + offset, target, {0, 1, 0}, 30.0, height_A, 160, 120);
}

void expect_matches_reference(const SesSurfacePrim& surf, const Camera& cam, double depth_tol, const char* what,
                              size_t* compared_out = nullptr) {
  SCOPED_TRACE(what);
  const Rendered r = render_ses(surf, cam);
  const Comparison c = compare_with_reference(r.frame, cam, make_reference(surf));
  std::printf("[%s] ref %zu px, rt %zu px, compared %zu, missing %zu, extra %zu, depth max %.2e A, normal max %.3f deg\n",
              what, c.ref_px, c.rt_px, c.compared, c.interior_missing, c.interior_extra, c.depth_max, c.normal_max_deg);
  EXPECT_GT(c.ref_px, 500u);
  EXPECT_EQ(c.interior_missing, 0u);
  EXPECT_EQ(c.interior_extra, 0u);
  EXPECT_GT(c.compared, c.ref_px * 8 / 10);
  EXPECT_LT(c.depth_max, depth_tol);
  EXPECT_LT(c.normal_max_deg, 1.0);
  EXPECT_EQ(hole_pixels(r.frame), 0u);
  if (compared_out) *compared_out = c.compared;
  // Each kind of patch alone (hidden parts included) lies on the exact SES.
  const SesReference ref = make_reference(surf);
  const Vec3d local = view_origin(surf, cam);
  for (Only w : {Only::All, Only::Convex, Only::Saddle, Only::Concave}) {
    rt::RtStats st;
    const Frame f = render_buffers(surf, only(r.patches, w), local, cam, &st);
    size_t checked = 0;
    double worst = 0;
    const size_t off = off_surface_pixels(f, cam, ref, kDepthTol, 1, &checked, &worst);
    EXPECT_EQ(off, 0u) << "patch kind " << int(w) << ": " << checked << " px, worst |excess| " << worst;
  }
}

TEST(RtSesPassGpu, OneAtomIsItsSphere) {
  REQUIRE_GL();
  for (Vec3d c : {Vec3d{0.3, -0.2, 0.1}, Vec3d{1e5, -1e5, 1e5}}) {
    SCOPED_TRACE("center x " + std::to_string(c.x));
    const SesSurfacePrim s = make_prim({c}, {1.7}, 1.4);
    const Camera cam = camera_looking_at(c, {3, 4, 12});
    const Rendered r = render_ses(s, cam);
    EXPECT_EQ(r.stats.ses_convex, 1u);
    EXPECT_EQ(r.stats.ses_tori, 0u);
    EXPECT_EQ(r.stats.ses_probes, 0u);
    // Analytic sphere.
    size_t both = 0, mismatch_interior = 0;
    double dmax = 0;
    const int W = cam.width(), H = cam.height();
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const Ray ray = cam.generate_ray(i + 0.5, j + 0.5);
        const Vec3d oc = ray.origin - c;
        const double b = dot(oc, ray.dir), disc = b * b - (dot(oc, oc) - 1.7 * 1.7);
        const size_t q = size_t(j) * W + i;
        const bool covered = r.frame.atom_id[q] >= 0;
        const double margin = 0.02 * 1.7;  // |disc| small: silhouette pixels
        if (disc > margin && !covered) ++mismatch_interior;
        if (disc < -margin && covered) ++mismatch_interior;
        if (disc > margin && covered) {
          ++both;
          dmax = std::max(dmax, std::fabs(double(r.frame.z[q]) - (-b - std::sqrt(disc))));
          EXPECT_EQ(r.frame.atom_id[q], 10);
        }
      }
    EXPECT_GT(both, 2000u);
    EXPECT_EQ(mismatch_interior, 0u);
    EXPECT_LT(dmax, kDepthTol);
    expect_matches_reference(s, cam, kDepthTol, "one atom");
  }
}

TEST(RtSesPassGpu, OriginOfTheBuffersIsShiftedToTheView) {
  REQUIRE_GL();
  const Vec3d c{200.0, -50.0, 30.0};
  const SesSurfacePrim s = make_prim({c, c + Vec3d{3.0, 0, 0}}, {1.6, 1.6}, 1.4);
  const Camera cam = camera_looking_at(c + Vec3d{1.5, 0, 0}, {2, 5, 12});
  const Rendered a = render_ses(s, cam);
  const Rendered b = render_ses(s, cam, c + Vec3d{0.7, -0.3, 0.2});  // another origin
  size_t diff = 0, covered = 0;
  for (size_t q = 0; q < a.frame.pixel_count(); ++q) {
    covered += a.frame.atom_id[q] >= 0;
    if ((a.frame.atom_id[q] >= 0) != (b.frame.atom_id[q] >= 0)) ++diff;
    else if (a.frame.atom_id[q] >= 0 && std::fabs(a.frame.z[q] - b.frame.z[q]) > 1e-3) ++diff;
  }
  EXPECT_GT(covered, 2000u);
  EXPECT_LE(diff, covered / 200);
}

TEST(RtSesPassGpu, TwoAtomsSaddleIsTheTorus) {
  REQUIRE_GL();
  const Vec3d c0{0.1, 0.2, -0.3}, c1 = c0 + Vec3d{3.0, 0.4, -0.2};
  const SesSurfacePrim s = make_prim({c0, c1}, {1.6, 1.6}, 1.4);
  const Vec3d mid = (c0 + c1) * 0.5;
  {
    const Rendered r = render_ses(s, camera_looking_at(mid, {0.5, 3, 11}));
    EXPECT_EQ(r.stats.ses_tori, 1u);
    EXPECT_EQ(r.stats.ses_convex, 2u);
    ASSERT_EQ(r.cpu.saddles.size(), 1u);
    // Atom ids: the side of the ring's plane (equal radii: the mid plane).
    const Camera cam = camera_looking_at(mid, {0.5, 3, 11});
    const Comparison c = compare_with_reference(r.frame, cam, make_reference(s));
    const Vec3d axis = normalize(c1 - c0);
    size_t wrong = 0, checked = 0;
    for (size_t q = 0; q < r.frame.pixel_count(); ++q) {
      if (!std::isfinite(c.ref_t[q]) || r.frame.atom_id[q] < 0) continue;
      const double side = dot(c.ref_x[q] - mid, axis);
      if (std::fabs(side) < 0.02) continue;
      ++checked;
      wrong += r.frame.atom_id[q] != (side < 0 ? 10 : 11);
    }
    EXPECT_GT(checked, 2000u);
    EXPECT_EQ(wrong, 0u);
  }
  expect_matches_reference(s, camera_looking_at(mid, {0.5, 3, 11}), kDepthTol, "two atoms, side");
  expect_matches_reference(s, camera_looking_at(mid, {9, 1, 5}), kDepthTol, "two atoms, oblique");
  expect_matches_reference(s, camera_looking_at(mid, {11.5, 0.3, 0.6}), kDepthTol, "two atoms, along the axis");
  expect_matches_reference(s, ortho_looking_at(mid, {4, 3, 11}), kDepthTol, "two atoms, orthographic");
  // Thin and fat tubes: the quartic's coefficients span more orders of magnitude.
  expect_matches_reference(make_prim({c0, c1}, {1.6, 1.6}, 0.2), camera_looking_at(mid, {1, 4, 10}), kDepthTol, "two atoms, probe 0.2");
  expect_matches_reference(make_prim({c0, c1}, {1.6, 1.6}, 6.0), camera_looking_at(mid, {1, 4, 10}), kDepthTol, "two atoms, probe 6");
  // Unequal radii, a torus seen from inside its hole direction.
  const SesSurfacePrim u = make_prim({c0, c0 + Vec3d{0, 0, 3.2}}, {1.2, 1.9}, 1.4);
  expect_matches_reference(u, camera_looking_at(c0 + Vec3d{0, 0, 1.6}, {0.3, 10, 5}), kDepthTol, "two atoms, unequal");
}

TEST(RtSesPassGpu, SpindleTorusIsCutAtTheAxis) {
  REQUIRE_GL();
  // r = 1, d = 4, p = 1.4: rho = sqrt(2.4^2 - 2^2) = 1.33 < p.
  const Vec3d c0{-2.0, 0.1, 0.0}, c1{2.0, 0.1, 0.0};
  const SesSurfacePrim s = make_prim({c0, c1}, {1.0, 1.0}, 1.4);
  const Rendered r = render_ses(s, camera_looking_at({0, 0.1, 0}, {0.5, 2, 10}));
  ASSERT_EQ(r.cpu.saddles.size(), 1u);
  EXPECT_LT(r.cpu.saddles[0].ring_radius, 1.4);
  EXPECT_EQ(r.cpu.spindle_saddles, 1u);
  expect_matches_reference(s, camera_looking_at({0, 0.1, 0}, {0.5, 2, 10}), kDepthTol, "spindle, side");
  expect_matches_reference(s, camera_looking_at({0, 0.1, 0}, {7, 1, 5}), kDepthTol, "spindle, oblique");
  expect_matches_reference(s, ortho_looking_at({0, 0.1, 0}, {1, 9, 3}, 8.0), kDepthTol, "spindle, orthographic from above");
}

TEST(RtSesPassGpu, ThreeAtomsHaveConcavePatchesAndNoHoles) {
  REQUIRE_GL();
  const double a = 3.4;
  const Vec3d c0{0, 0, 0}, c1{a, 0, 0}, c2{a / 2, a * std::sqrt(3.0) / 2, 0};
  const SesSurfacePrim s = make_prim({c0, c1, c2}, {1.6, 1.6, 1.6}, 1.4);
  const Vec3d ctr = (c0 + c1 + c2) / 3.0;
  const Rendered r = render_ses(s, camera_looking_at(ctr, {0.4, 0.3, 12}));
  EXPECT_EQ(r.stats.ses_probes, 2u);
  EXPECT_EQ(r.stats.ses_tori, 3u);
  // Looking down the 3-fold axis: the concave patch around the center is what is seen there.
  const Camera cam = camera_looking_at(ctr, {0.4, 0.3, 12});
  const int W = cam.width(), H = cam.height();
  const size_t q = size_t(H / 2) * W + W / 2;
  ASSERT_GE(r.frame.atom_id[q], 10);
  expect_matches_reference(s, cam, kDepthTol, "three atoms, down the axis");
  expect_matches_reference(s, camera_looking_at(ctr, {6, 5, 9}), kDepthTol, "three atoms, oblique");
  expect_matches_reference(s, camera_looking_at(ctr, {2, 11, 1}), kDepthTol, "three atoms, edge on");
  expect_matches_reference(s, ortho_looking_at(ctr, {-3, 4, 10}), kDepthTol, "three atoms, orthographic");
  {
    const Vec3d far{1e4, -2e4, 5e3};
    const SesSurfacePrim sf = make_prim({c0 + far, c1 + far, c2 + far}, {1.6, 1.6, 1.6}, 1.4);
    expect_matches_reference(sf, camera_looking_at(ctr + far, {6, 5, 9}), kDepthTol, "three atoms, far from the origin");
  }
  // Unequal radii, larger probe: concave patches cut by each other's balls? (probes closer than 2p)
  const SesSurfacePrim t = make_prim({c0, c1 + Vec3d{0.3, 0, 0}, c2}, {1.5, 1.8, 1.3}, 2.5);
  const Rendered rt = render_ses(t, camera_looking_at(ctr, {1, 2, 13}));
  EXPECT_GE(rt.stats.ses_probes, 2u);
  expect_matches_reference(t, camera_looking_at(ctr, {1, 2, 13}), kDepthTol, "three atoms, probe 2.5");
  expect_matches_reference(t, camera_looking_at(ctr, {8, 1, 6}), kDepthTol, "three atoms, probe 2.5 oblique");
  // Far apart atoms: the two fixed probes sit 2 h = 1.7 A apart (< 2 p), each ball cutting
  // the other's concave patch.
  const double b = 4.8;
  const SesSurfacePrim o = make_prim({c0, {b, 0, 0}, {b / 2, b * std::sqrt(3.0) / 2, 0}}, {1.5, 1.5, 1.5}, 1.4);
  const Vec3d octr{b / 2, b / (2 * std::sqrt(3.0)), 0};
  const Rendered ro = render_ses(o, camera_looking_at(octr, {0.3, 0.2, 12}));
  ASSERT_EQ(ro.cpu.concave.size(), 2u);
  EXPECT_EQ(ro.patches.probe_overlaps.size(), 8u) << "each probe lists the other";
  expect_matches_reference(o, camera_looking_at(octr, {0.3, 0.2, 12}), kDepthTol, "overlapping probes, down the axis");
  expect_matches_reference(o, camera_looking_at(octr, {5, 6, 8}), kDepthTol, "overlapping probes, oblique");
}

// Crambin with probe `probe`, W x H: checks and (`timed`) the frame time.
void check_crambin(double probe, int W, int H, bool timed, const std::string& file = "1crn.pdb",
                   size_t min_atoms = 300) {
  SCOPED_TRACE(file + " probe " + std::to_string(probe));
  auto t_lap = std::chrono::steady_clock::now();
  auto lap = [&](const char* what) {
    const auto now = std::chrono::steady_clock::now();
    std::printf("[crambin]   %s: %.2f s\n", what, std::chrono::duration<double>(now - t_lap).count());
    t_lap = now;
  };
  Scene scene = scene_for_structure(test::scenes_dir() + "/structures/" + file, ReprType::Ses);
  for (Representation& r : scene.representations) r.probe_radius_A = probe;
  load_scene_structures(scene);
  scene.image.width = W;
  scene.image.height = H;
  SceneGeometry g = build_geometry(scene);
  ASSERT_EQ(g.ses_surfaces.size(), 1u);
  const SesSurfacePrim& surf = g.ses_surfaces[0];
  ASSERT_GT(surf.atoms.size(), min_atoms);
  const Camera cam = make_camera(scene, g);
  const Vec3d local = rt::make_rt_view(cam, g.bounds()).local_origin;
  SesPatches cpu;
  const rt::SesPatchBuffers patches = test::ses_patches_from_cpu(surf, local, &cpu);
  rt::RtMeshInput in;
  in.ses.push_back({&patches, local, 0});
  for (const SesAtom& a : surf.atoms) in.proxies.push_back({a.center, 4.18879020478639 * a.radius_A * a.radius_A * a.radius_A});
  Scene s = settings(W, H);
  s.lights = scene.lights;
  s.material = scene.material;
  SceneGeometry bounds_only;
  bounds_only.ses_surfaces = g.ses_surfaces;
  rt::RtStats st;
  Frame f = test::shared_rt_renderer().render(bounds_only, cam, s, AoMethod::None, nullptr, &in, &st);
  double best = kInf, best_geometry_all = kInf;
  double best_cpu_all = kInf;
  for (int k = 0; k < (timed ? 5 : 1); ++k) {
    const std::clock_t c0 = std::clock();
    f = test::shared_rt_renderer().render(bounds_only, cam, s, AoMethod::None, nullptr, &in, &st);
    best_cpu_all = std::min(best_cpu_all, double(std::clock() - c0) / CLOCKS_PER_SEC);
    best = std::min(best, st.total_s);
    best_geometry_all = std::min(best_geometry_all, st.geometry_s);
  }
  std::printf("[crambin p=%.1f] %zu atoms: %zu convex, %zu tori, %zu probes; rt %dx%d frame %.1f ms (geometry %.1f ms) on %s\n",
              probe, surf.atoms.size(), st.ses_convex, st.ses_tori, st.ses_probes, W, H, best * 1e3, best_geometry_all * 1e3,
              st.gl_renderer.c_str());
  lap("decomposition + renders");
  EXPECT_GT(st.ses_tori, 300u);
  EXPECT_GT(st.ses_probes, 100u);
  size_t covered = 0, nonfinite = 0, vdw_missing = 0, outside_sas = 0, depth_out = 0, vdw_px = 0;
  const double p = surf.probe_A;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t q = size_t(j) * W + i;
      const Ray r = cam.generate_ray(i + 0.5, j + 0.5);
      double t_vdw = kInf, t_sas = kInf;
      for (const SesAtom& a : surf.atoms) {
        const Vec3d oc = r.origin - a.center;
        const double b = dot(oc, r.dir), cc = dot(oc, oc);
        const double dv = b * b - (cc - a.radius_A * a.radius_A);
        if (dv > 0) t_vdw = std::min(t_vdw, -b - std::sqrt(dv));
        const double R = a.radius_A + p, ds = b * b - (cc - R * R);
        if (ds > 0) t_sas = std::min(t_sas, -b - std::sqrt(ds));
      }
      const bool cov = f.atom_id[q] >= 0;
      covered += cov;
      // Skip rays near a silhouette of the vdW / SAS unions (within ~1 pixel).
      if (cov) {
        const float z = f.z[q];
        const float n0 = f.normal[3 * q], n1 = f.normal[3 * q + 1], n2 = f.normal[3 * q + 2];
        if (!std::isfinite(z) || !std::isfinite(n0) || !std::isfinite(n1) || !std::isfinite(n2) ||
            std::fabs(std::sqrt(n0 * n0 + n1 * n1 + n2 * n2) - 1.0f) > 1e-3f)
          ++nonfinite;
        if (!std::isfinite(t_sas)) ++outside_sas;
        else if (z < t_sas - 1e-3 || z > t_vdw + 1e-3) ++depth_out;
      }
      if (std::isfinite(t_vdw)) {
        ++vdw_px;
        if (!cov) ++vdw_missing;
      }
    }
  lap("vdW / SAS checks");
  // Hit points on the exact SES: the full image and each kind of patch alone.
  SesReference ref = make_reference(surf);
  std::vector<size_t> on_ray;
  for (Only w : {Only::All, Only::Convex, Only::Saddle, Only::Concave}) {
    rt::RtStats st2;
    Frame fw = f;
    double best_geometry = w == Only::All ? best_geometry_all : kInf, best_cpu = w == Only::All ? best_cpu_all : kInf;
    if (w != Only::All) {
      const rt::SesPatchBuffers part = only(patches, w);
      for (int k = 0; k < (timed ? 3 : 1); ++k) {
        const std::clock_t c0 = std::clock();
        fw = render_buffers(bounds_only.ses_surfaces[0], part, local, cam, &st2);
        best_cpu = std::min(best_cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
        best_geometry = std::min(best_geometry, st2.geometry_s);
      }
    }
    size_t checked = 0;
    double worst = 0;
    const size_t off = off_surface_pixels(fw, cam, ref, kDepthTol, 3, &checked, &worst);
    std::printf("[crambin] patch kind %d: %zu px checked, %zu off the SES, worst |excess| %.2e A (geometry pass %.1f ms, frame CPU time %.1f ms)\n",
                int(w), checked, off, worst, best_geometry * 1e3, best_cpu * 1e3);
    EXPECT_GT(checked, size_t(W) * H / 200);
    EXPECT_LE(off, checked / 5000) << "patch kind " << int(w);
  }
  lap("on-surface checks");
  // Nothing in front of the hit: the ray from the SAS entry to just before it stays outside the SES solid.
  size_t marched = 0, in_front = 0;
  for (int j = 0; j < H; j += 8)
    for (int i = 0; i < W; i += 8) {
      const size_t q = size_t(j) * W + i;
      if (f.atom_id[q] < 0) continue;
      const Ray r = cam.generate_ray(i + 0.5, j + 0.5);
      double t_sas = kInf;
      for (const SesAtom& a : surf.atoms) {
        const Vec3d oc = r.origin - a.center;
        const double b = dot(oc, r.dir), R = a.radius_A + p, ds = b * b - (dot(oc, oc) - R * R);
        if (ds > 0) t_sas = std::min(t_sas, -b - std::sqrt(ds));
      }
      ++marched;
      ref.restrict_to_ray(r, &on_ray);
      for (double t = t_sas; t < double(f.z[q]) - 0.01; t += 0.05)
        if (ref.inside(r.origin + r.dir * t)) {
          ++in_front;
          break;
        }
    }
  std::printf("[crambin] %zu rays marched, %zu with SES solid in front of the hit\n", marched, in_front);
  EXPECT_GT(marched, size_t(W) * H / 400);
  EXPECT_LE(in_front, marched / 500);
  lap("march");
  const size_t holes = hole_pixels(f);
  size_t false_holes = 0;  // holes the exact SES covers
  {  // Where the holes are: does the exact SES cover them?
    int shown = 0;
    auto cv = [&](int i, int j) { return f.atom_id[size_t(j) * W + i] >= 0; };
    for (int j = 1; j + 1 < H && shown < 50; ++j)
      for (int i = 1; i + 1 < W && shown < 50; ++i)
        if (!cv(i, j) && cv(i - 1, j) && cv(i + 1, j) && cv(i, j - 1) && cv(i, j + 1)) {
          ++shown;
          double t = -1;
          Vec3d nrm;
          ref.restrict_to_ray(cam.generate_ray(i + 0.5, j + 0.5), &on_ray);
          const bool hit = ref.hit(cam.generate_ray(i + 0.5, j + 0.5), &t, &nrm);
          false_holes += hit;
          if (shown <= 5)
            std::printf("[crambin] hole at (%d, %d): exact SES %s (t %.4f A; neighbours' z %.4f %.4f)\n", i, j,
                      hit ? "hit" : "missed", t, f.z[size_t(j) * W + i - 1], f.z[size_t(j) * W + i + 1]);
        }
  }
  std::printf("[crambin] covered %zu, vdW silhouette %zu, vdW missing %zu, outside SAS %zu, depth out of [SAS, vdW] %zu, "
              "non-finite %zu, holes %zu\n",
              covered, vdw_px, vdw_missing, outside_sas, depth_out, nonfinite, holes);
  EXPECT_GT(covered, size_t(W) * H / 10);
  EXPECT_EQ(nonfinite, 0u);
  EXPECT_LE(vdw_missing, 5u);
  EXPECT_LE(outside_sas, 5u);
  EXPECT_LE(depth_out, covered / 2000);
  EXPECT_LE(holes, 5u);
  EXPECT_EQ(false_holes, 0u) << "uncovered pixels where the exact SES is hit";
}

TEST(RtSesPassGpu, CrambinHasNoHolesAndLiesBetweenItsVdwAndSasSurfaces) {
  REQUIRE_GL();
  check_crambin(1.4, 640, 480, true);
  check_crambin(0.5, 320, 240, false);
  check_crambin(2.0, 320, 240, false);
}

// With its hydrogens (issue 12: once refused at some probes, now every probe): the same
// checks on the rt pass against the exact SES.
TEST(RtSesPassGpu, ProtonatedCrambinHasNoHolesEither) {
  REQUIRE_GL();
  check_crambin(1.4, 320, 240, false, "1crn_h.pdb", 600);
  check_crambin(2.0, 320, 240, false, "1crn_h.pdb", 600);
}

// Through Backend: the OpenCL Contour-Buildup's patches drawn by the same pass agree
// with the CPU decomposition's (coverage, depth, atom ids), and object-space AO runs with
// the SES atoms as proxies.
TEST(RtSesPassGpu, BackendBuildsThePatchesWithOpenCl) {
  std::string why;
  bool ok = rt::ClContext::available(&why);
  if (ok) ok = rt::EglContext::available(&why);
  OCULAR_REQUIRE_DEVICE(ok, why);
  static rt::Backend backend;
  Scene scene = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Ses);
  load_scene_structures(scene);
  scene.image.width = 640;
  scene.image.height = 480;
  SceneGeometry crambin = build_geometry(scene);
  ASSERT_EQ(crambin.ses_surfaces.size(), 1u);
  const double a = 3.4;
  SceneGeometry three;
  three.ses_surfaces.push_back(make_prim({{0, 0, 0}, {a, 0, 0}, {a / 2, a * std::sqrt(3.0) / 2, 0}}, {1.6, 1.6, 1.6}, 1.4));
  struct Case {
    const char* name;
    const SceneGeometry* g;
    Camera cam;
  } cases[] = {{"three atoms", &three, camera_looking_at({a / 2, 1.0, 0}, {3, 4, 11}, 160, 120)},
               {"crambin", &crambin, make_camera(scene, crambin)}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Scene s = settings(c.cam.width(), c.cam.height());
    s.aovs.ao = true;
    const SesSurfacePrim& surf = c.g->ses_surfaces[0];
    rt::RtStats cpu_st;
    const rt::SesPatchBuffers cpu_patches = test::ses_patches_from_cpu(surf, view_origin(surf, c.cam));
    const Frame want = render_buffers(surf, cpu_patches, view_origin(surf, c.cam), c.cam, &cpu_st);
    for (AoMethod m : {AoMethod::None, AoMethod::Object, AoMethod::Screen, AoMethod::Darkening}) {
      rt::RtStats st;
      backend.clear_kept();  // each frame builds its SES (as over a trajectory)
      Frame got = backend.render(*c.g, c.cam, test::with_ao(s, m), s.render, &st);
      double best_total = st.total_s, best_geometry = st.geometry_s, best_build = st.ses_build_s;
      for (int k = 0; k < 2; ++k) {  // steady state: the best of a few frames
        backend.clear_kept();
        got = backend.render(*c.g, c.cam, test::with_ao(s, m), s.render, &st);
        EXPECT_EQ(st.ses_reused, 0u);
        best_total = std::min(best_total, st.total_s);
        best_geometry = std::min(best_geometry, st.geometry_s);
        best_build = std::min(best_build, st.ses_build_s);
      }
      EXPECT_GT(st.ses_build_s, 0.0);
      EXPECT_EQ(st.ses_tori, cpu_st.ses_tori);
      EXPECT_EQ(st.ses_probes, cpu_st.ses_probes);
      EXPECT_EQ(st.ses_convex, cpu_st.ses_convex);
      size_t cov = 0, cov_diff = 0, id_diff = 0, depth_bad = 0, ao_bad = 0;
      for (size_t q = 0; q < got.pixel_count(); ++q) {
        const bool g = got.atom_id[q] >= 0, w = want.atom_id[q] >= 0;
        cov += w;
        if (g != w) {
          ++cov_diff;
          continue;
        }
        if (!g) continue;
        id_diff += got.atom_id[q] != want.atom_id[q];
        depth_bad += !(std::fabs(got.z[q] - want.z[q]) < 1e-3);
        ao_bad += !(got.ao[q] >= 0.0f && got.ao[q] <= 1.0f);
      }
      std::printf("[backend %s %dx%d, ao %s] %zu px covered, %zu coverage / %zu id / %zu depth differences; "
                  "best of 3: SES build %.1f ms, geometry pass %.1f ms, frame %.1f ms\n",
                  c.name, c.cam.width(), c.cam.height(), to_string(m), cov, cov_diff, id_diff, depth_bad,
                  best_build * 1e3, best_geometry * 1e3, best_total * 1e3);
      EXPECT_GT(cov, 2000u);
      EXPECT_LE(cov_diff, cov / 1000 + 2);
      EXPECT_LE(id_diff, cov / 200 + 2);
      EXPECT_LE(depth_bad, cov / 1000 + 2);
      EXPECT_EQ(ao_bad, 0u);
      EXPECT_EQ(hole_pixels(got), 0u);
      EXPECT_NE(got.metadata.count("ocular:ses_surface"), 0u);
    }
  }
}

// Object-space AO: an isolated SES atom (its surface is its sphere) gets the AO of a
// spacefill sphere of the same radius, also with glyphs before it in the primitive order
// (its fragments' primitive index must name its own proxy for the self-occlusion correction).
TEST(RtSesPassGpu, ObjectAoTreatsSesAtomsAsTheirProxies) {
  std::string why;
  bool ok = rt::ClContext::available(&why);
  if (ok) ok = rt::EglContext::available(&why);
  OCULAR_REQUIRE_DEVICE(ok, why);
  static rt::Backend backend;
  const Vec3d c{0.3, -0.2, 0.1};
  const Rgb col(0.7f, 0.3f, 0.2f);
  SceneGeometry ses, glyph;
  ses.ses_surfaces.push_back(make_prim({c}, {1.7}, 1.4));
  glyph.spheres.push_back({c, 1.7, Rgb(0.3f, 0.5f, 0.7f), 10});
  for (SceneGeometry* g : {&ses, &glyph}) {  // far glyphs first in the primitive order, out of AO reach
    g->spheres.insert(g->spheres.begin(), {c + Vec3d{-30, 0, 0}, 1.0, col, 100});
    g->spheres.insert(g->spheres.begin(), {c + Vec3d{0, 30, -5}, 1.2, col, 101});
  }
  const Camera cam = camera_looking_at(c, {3, 4, 12});
  Scene s = settings(160, 120);
  s.aovs.ao = true;
  rt::RtStats st;
  const Frame a = backend.render(ses, cam, test::with_ao(s, AoMethod::Object), s.render, &st);
  const Frame b = backend.render(glyph, cam, test::with_ao(s, AoMethod::Object), s.render);
  size_t n = 0;
  double mae = 0, mean = 0;
  for (size_t q = 0; q < a.pixel_count(); ++q) {
    if (a.atom_id[q] != 10 || b.atom_id[q] != 10) continue;
    ++n;
    mae += std::fabs(double(a.ao[q]) - b.ao[q]);
    mean += a.ao[q];
  }
  ASSERT_GT(n, 2000u);
  mae /= double(n);
  mean /= double(n);
  std::printf("[object AO] %zu px, mean AO %.4f, |SES - sphere| mean %.2e\n", n, mean, mae);
  EXPECT_LT(mae, 1e-3);
  EXPECT_GT(mean, 0.9);
}

}  // namespace
