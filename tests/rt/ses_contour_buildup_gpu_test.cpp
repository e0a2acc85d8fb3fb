// The rt backend's OpenCL Contour-Buildup of the SES (gpu/compute/ses_contour_buildup_cl.h) on
// PoCL in CI, against the double-precision CPU reference decomposition
// (cpu_ref/exact/ses_contour_buildup.h, cpu_ref/exact/ses_area.h): buried atoms, exposed ring arcs
// (tori), fixed probes (count and centers), probe-probe overlaps, the saddle area from the
// closed form over the GPU tori, and the geometry of every torus (frame, arc ends touching
// both atoms and ending at fixed probes) and probe (touching its three atoms). Cases: two
// atoms (full ring), three atoms (2 probes), random clusters (probe 1.4 and 3: spindles),
// a dense cluster (neighbor lists rebuilt larger), crambin at several probe radii and at a
// 1e4 A offset, ubiquitin, 1AF6 (timings), coincident / buried / cocircular atoms, probe 0,
// empty and one-atom surfaces, bad input. 1AON (and the ribosome where the shared data has
// it) with OCULAR_SES_GPU_LARGE=1. Skips without OpenCL unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/base/error.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/chem/structure_io.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/ses_contour_buildup_cl.h"
#include "tests/support/cl_test_support.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/ses_clusters.h"
#include "tests/support/test_paths.h"

using namespace ocular;
using namespace ocular::rt;

namespace {

const double kPi = 3.14159265358979323846;


ClContext& cl() { return test::shared_cl_context(); }

SesContourBuildupCl& builder() {
  static std::unique_ptr<SesContourBuildupCl> b = std::make_unique<SesContourBuildupCl>(cl());
  return *b;
}

SesSurfacePrim make_surface(const std::vector<Vec3d>& c, const std::vector<double>& r, double p) {
  SesSurfacePrim s;
  s.probe_A = p;
  for (size_t i = 0; i < c.size(); ++i) s.atoms.push_back({c[i], r[i], Rgb(0.5f, 0.6f, 0.7f), int32_t(100 + i)});
  return s;
}

SesSurfacePrim structure_surface(const std::string& file, double offset = 0) {
  Structure st = load_structure(test::scenes_dir() + "/structures/" + file);
  SesSurfacePrim s;
  s.probe_A = 1.4;
  for (size_t i = 0; i < st.atom_count(); ++i)
    s.atoms.push_back({st.position[i] + Vec3d{offset, offset, offset}, double(st.vdw_radius_A[i]), Rgb(1, 1, 1),
                       int32_t(i)});
  return s;
}

SesSurfacePrim crambin(double offset = 0) { return structure_surface("1crn.pdb", offset); }

Vec3d centroid(const SesSurfacePrim& s) {
  Vec3d c{0, 0, 0};
  for (const SesAtom& a : s.atoms) c = c + a.center;
  return s.atoms.empty() ? c : c / double(s.atoms.size());
}

// Closed-form saddle area of one torus arc (spindle part beyond the axis cut off).
double torus_area(const SesTorusGpu& t) {
  const double rho = t.center_rho[3], p = t.axis_p[3];
  const double phi = double(t.e2_phi1[3]) - double(t.e1_phi0[3]);
  const double t0 = t.theta[0], t1 = t.theta[1];
  auto F = [&](double th) { return rho * th - p * std::sin(th); };  // integral of rho - p cos
  double A = F(t1) - F(t0);
  if (rho < p) {
    const double c = std::acos(rho / p);
    const double lo = std::max(t0, -c), hi = std::min(t1, c);
    if (hi > lo) A -= F(hi) - F(lo);
  }
  return phi * p * A;
}

bool all_finite(const SesPatchBuffers& b) {
  auto ok = [](const float* v, size_t k) {
    for (size_t i = 0; i < k; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  };
  for (const auto& a : b.atoms)
    if (!ok(a.center_radius, 4) || !ok(a.color, 4)) return false;
  for (const auto& c : b.caps)
    if (!ok(c.n_a, 4)) return false;
  for (const auto& t : b.tori)
    if (!ok(t.center_rho, 4) || !ok(t.axis_p, 4) || !ok(t.e1_phi0, 4) || !ok(t.e2_phi1, 4) || !ok(t.theta, 4))
      return false;
  for (const auto& p : b.probes)
    if (!ok(p.center_p, 4)) return false;
  return ok(b.probe_overlaps.data(), b.probe_overlaps.size());
}

size_t non_buried(const SesPatchBuffers& b) {
  size_t c = 0;
  for (const auto& a : b.atoms) c += (a.ids[3] & 1) ? 0 : 1;
  return c;
}

// Points sorted by x, for "is there one within `tol` of q" queries.
struct XSorted {
  std::vector<Vec3d> pts;
  explicit XSorted(std::vector<Vec3d> p) : pts(std::move(p)) {
    std::sort(pts.begin(), pts.end(), [](const Vec3d& u, const Vec3d& v) { return u.x < v.x; });
  }
  // Distance to the nearest point if it is within tol, else a value > tol.
  double nearest_within(const Vec3d& q, double tol) const {
    auto it = std::lower_bound(pts.begin(), pts.end(), q.x - tol, [](const Vec3d& u, double x) { return u.x < x; });
    double best = 1e300;
    for (; it != pts.end() && it->x <= q.x + tol; ++it) best = std::min(best, length(*it - q));
    return best;
  }
};

// Structural invariants of the buffers.
void check_layout(const SesPatchBuffers& b, const SesSurfacePrim& s) {
  ASSERT_EQ(b.atoms.size(), s.atoms.size());
  EXPECT_TRUE(all_finite(b));
  size_t caps = 0;
  for (size_t i = 0; i < b.atoms.size(); ++i) {
    const SesAtomGpu& a = b.atoms[i];
    EXPECT_EQ(a.ids[0], s.atoms[i].atom_id);
    EXPECT_EQ(size_t(a.ids[1]), caps);
    caps += size_t(a.ids[2]);
    if (a.ids[3] & 1) {
      EXPECT_EQ(a.ids[2], 0);
    }
    EXPECT_NEAR(a.center_radius[3], s.atoms[i].radius_A, 1e-6);
    EXPECT_NEAR(a.color[3], s.atoms[i].radius_A + s.probe_A, 1e-5);
  }
  EXPECT_EQ(caps, b.caps.size());
  for (const auto& c : b.caps) {
    EXPECT_NEAR(std::hypot(c.n_a[0], c.n_a[1], c.n_a[2]), 1.0, 1e-5);
    EXPECT_GT(c.n_a[3], -1.0f);
    EXPECT_LT(c.n_a[3], 1.0f);
  }
  auto v3 = [](const float* f) { return Vec3d{f[0], f[1], f[2]}; };
  std::vector<Vec3d> probe_pts;
  for (const auto& p : b.probes) probe_pts.push_back(v3(p.center_p));
  const XSorted probes_sorted(probe_pts);
  for (const auto& t : b.tori) {
    ASSERT_LT(t.ids[0], t.ids[1]);
    ASSERT_LT(size_t(t.ids[1]), b.atoms.size());
    // Frame: axis from i toward j, e1 and e2 orthonormal, e2 = axis x e1.
    const Vec3d ci = v3(b.atoms[size_t(t.ids[0])].center_radius), cj = v3(b.atoms[size_t(t.ids[1])].center_radius);
    const double Ri = b.atoms[size_t(t.ids[0])].color[3], Rj = b.atoms[size_t(t.ids[1])].color[3];
    const Vec3d ax = v3(t.axis_p), e1 = v3(t.e1_phi0), e2 = v3(t.e2_phi1), ctr = v3(t.center_rho);
    EXPECT_LT(length(ax - normalize(cj - ci)), 1e-5);
    EXPECT_LT(length(e2 - cross(ax, e1)), 1e-5);
    EXPECT_NEAR(dot(e1, ax), 0.0, 1e-5);
    EXPECT_NEAR(length(e1), 1.0, 1e-5);
    EXPECT_NEAR(t.theta[2], t.center_rho[3] + t.axis_p[3], 1e-5);
    // The probe positions at the arc's ends touch both atoms; a partial arc ends at fixed probes.
    for (int end = 0; end < 2; ++end) {
      const double ph = end ? t.e2_phi1[3] : t.e1_phi0[3];
      const Vec3d x = ctr + double(t.center_rho[3]) * (e1 * std::cos(ph) + e2 * std::sin(ph));
      EXPECT_NEAR(length(x - ci), Ri, 2e-4);
      EXPECT_NEAR(length(x - cj), Rj, 2e-4);
      if (double(t.e2_phi1[3]) - t.e1_phi0[3] < 2 * kPi - 1e-4 && s.probe_A > 0) {
        EXPECT_LT(probes_sorted.nearest_within(x, 2e-3), 2e-3) << "arc end without a fixed probe";
      }
    }
    const double len = double(t.e2_phi1[3]) - t.e1_phi0[3];
    EXPECT_GT(len, 0);
    EXPECT_LE(len, 2 * kPi + 1e-5);
    EXPECT_LE(t.theta[0], t.theta[1]);
  }
  size_t ov = 0;
  for (const auto& p : b.probes) {
    for (int q = 0; q < 3; ++q) {
      const SesAtomGpu& a = b.atoms[size_t(p.atoms[q])];
      EXPECT_NEAR(length(v3(p.center_p) - v3(a.center_radius)), a.color[3], 2e-4);
    }
    EXPECT_LT(p.atoms[0], p.atoms[1]);
    EXPECT_LT(p.atoms[1], p.atoms[2]);
    EXPECT_EQ(size_t(p.atoms[3]), ov);
    ov += size_t(p.counts[0]);
  }
  EXPECT_EQ(ov * 4, b.probe_overlaps.size());
}

struct Compared {
  SesPatchBuffers gpu;
  SesBuildStats stats;
};

// Builds both and compares counts, probe centers and the saddle area. `mismatch` is the
// number of tori / probes that may differ (0: exact; big structures have near-tangent
// circles at the limit of float precision).
Compared compare_with_reference(const SesSurfacePrim& s, const Vec3d& origin, const std::string& what,
                                size_t mismatch = 0) {
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (const SesAtom& a : s.atoms) c.push_back(a.center), r.push_back(a.radius_A);
  const SesPatches ref = ses_contour_buildup(c, r, s.probe_A);
  const SesArea area = ses_area_from_patches(ref, c, r);
  Compared out;
  out.gpu = builder().build(s, origin, &out.stats);
  const SesPatchBuffers& g = out.gpu;
  SCOPED_TRACE(what);
  check_layout(g, s);
  auto near = [&](size_t x, size_t y) { return std::max(x, y) - std::min(x, y) <= mismatch; };

  // Buried: the reference's flag, except that an atom it keeps with exposed area exactly 0
  // and no saddle (a degenerate arc of zero length) counts as buried (the GPU flags it).
  std::vector<uint8_t> in_saddle(s.atoms.size(), 0);
  for (const SesSaddle& sd : ref.saddles)
    if (!sd.arcs.empty()) in_saddle[sd.i] = in_saddle[sd.j] = 1;
  size_t ref_non_buried = 0, buried_diff = 0;
  for (size_t i = 0; i < s.atoms.size(); ++i) {
    const bool ref_buried = ref.buried[i] || (ref.convex_unit_area[i] == 0 && !in_saddle[i]);
    ref_non_buried += ref_buried ? 0 : 1;
    buried_diff += (g.atoms[i].ids[3] & 1) != (ref_buried ? 1 : 0);
  }
  EXPECT_LE(buried_diff, mismatch);
  EXPECT_PRED2(near, non_buried(g), ref_non_buried);

  size_t ref_arcs = 0;
  for (const SesSaddle& sd : ref.saddles) ref_arcs += sd.arcs.size();
  EXPECT_PRED2(near, g.tori.size(), ref_arcs);
  EXPECT_PRED2(near, g.probes.size(), ref.concave.size());

  // Every reference fixed probe has a GPU probe within 1e-3 A, and the other way round.
  auto world = [&](const SesProbeGpu& p) {
    return Vec3d{origin.x + p.center_p[0], origin.y + p.center_p[1], origin.z + p.center_p[2]};
  };
  std::vector<Vec3d> gpu_pts, ref_pts;
  for (const SesProbeGpu& p : g.probes) gpu_pts.push_back(world(p));
  for (const SesConcave& cc : ref.concave) ref_pts.push_back(cc.center);
  const XSorted gpu_sorted(gpu_pts), ref_sorted(ref_pts);
  size_t unmatched = 0;
  double worst = 0;
  for (const Vec3d& q : ref_pts) {
    const double d = gpu_sorted.nearest_within(q, 1e-3);
    if (d > 1e-3) ++unmatched;
    else worst = std::max(worst, d);
  }
  for (const SesProbeGpu& p : g.probes) {
    const double d = ref_sorted.nearest_within(world(p), 1e-3);
    if (d <= 1e-3) {
      worst = std::max(worst, d);
      continue;
    }
    ++unmatched;
    // How deep the unmatched probe lies in another SAS sphere (double, from its center).
    double deepest = 1e300;
    size_t who = 0;
    for (size_t u = 0; u < s.atoms.size(); ++u) {
      if (int(u) == p.atoms[0] || int(u) == p.atoms[1] || int(u) == p.atoms[2]) continue;
      const double m = length(world(p) - c[u]) - (r[u] + s.probe_A);
      if (m < deepest) deepest = m, who = u;
    }
    std::printf("  unmatched gpu probe %d %d %d: margin to atom %zu %.3g A\n", p.atoms[0], p.atoms[1], p.atoms[2],
                who, deepest);
  }
  EXPECT_LE(unmatched, 2 * mismatch) << "probes without a counterpart within 1e-3 A";
  EXPECT_LT(worst, 1e-3);

  // Probe-probe overlaps: the same number of overlapping pairs as the reference, but
  // pairs within float rounding of 2 p may go either way.
  size_t ref_ov = 0, gpu_ov = 0;
  for (const SesConcave& cc : ref.concave) ref_ov += cc.overlaps.size();
  for (const SesProbeGpu& p : g.probes) gpu_ov += size_t(p.counts[0]);
  size_t ambiguous = 0;
  const double two_p = 2 * s.probe_A;
  const std::vector<Vec3d>& rs = ref_sorted.pts;
  for (size_t i = 0; i < rs.size(); ++i)
    for (size_t j = i + 1; j < rs.size() && rs[j].x - rs[i].x < two_p + 1e-4; ++j)
      if (std::fabs(length(rs[i] - rs[j]) - two_p) < 1e-4) ++ambiguous;
  EXPECT_LE(std::max(gpu_ov, ref_ov) - std::min(gpu_ov, ref_ov), 2 * ambiguous + 8 * mismatch)
      << "overlap entries gpu " << gpu_ov << " ref " << ref_ov;

  double saddle = 0;
  for (const SesTorusGpu& t : g.tori) saddle += torus_area(t);
  if (area.saddle_A2 > 0)
    EXPECT_NEAR(saddle / area.saddle_A2, 1.0, 1e-3) << "gpu " << saddle << " ref " << area.saddle_A2;
  else
    EXPECT_NEAR(saddle, 0.0, 1e-6);
  std::printf("[%s] atoms %zu non-buried %zu tori %zu probes %zu saddle %.4f (ref %.4f) max_nbr %zu\n",
              what.c_str(), s.atoms.size(), non_buried(g), g.tori.size(), g.probes.size(), saddle, area.saddle_A2,
              out.stats.max_neighbors);
  return out;
}

void print_stats(const char* what, const SesBuildStats& s) {
  std::printf("[%s] grid %.2f ms, neighbors %.2f ms, arcs %.2f ms, compact %.2f ms, overlaps %.2f ms, "
              "readback %.2f ms, total %.2f ms (max neighbors %zu)\n",
              what, 1e3 * s.grid_s, 1e3 * s.neighbors_s, 1e3 * s.arcs_s, 1e3 * s.compact_s, 1e3 * s.overlaps_s,
              1e3 * s.readback_s, 1e3 * s.total_s, s.max_neighbors);
}

TEST(SesContourBuildupGpu, EmptyAndOneAtom) {
  REQUIRE_CL();
  SesSurfacePrim e;
  SesPatchBuffers b = builder().build(e, Vec3d{0, 0, 0});
  EXPECT_TRUE(b.atoms.empty() && b.caps.empty() && b.tori.empty() && b.probes.empty());
  EXPECT_EQ(b.probe_A, 1.4);

  SesSurfacePrim one = make_surface({{5, 6, 7}}, {1.7}, 1.4);
  b = builder().build(one, Vec3d{5, 6, 7});
  check_layout(b, one);
  ASSERT_EQ(b.atoms.size(), 1u);
  EXPECT_EQ(b.atoms[0].ids[2], 0);
  EXPECT_EQ(b.atoms[0].ids[3], 0);
  EXPECT_FLOAT_EQ(b.atoms[0].center_radius[0], 0.0f);
  EXPECT_TRUE(b.tori.empty());
  EXPECT_TRUE(b.probes.empty());
}

TEST(SesContourBuildupGpu, TwoAtomsFullRing) {
  REQUIRE_CL();
  SesSurfacePrim s = make_surface({{0, 0, 0}, {3, 0, 0}}, {1.5, 1.8}, 1.4);
  Compared c = compare_with_reference(s, Vec3d{0, 0, 0}, "two atoms");
  ASSERT_EQ(c.gpu.tori.size(), 1u);
  const SesTorusGpu& t = c.gpu.tori[0];
  EXPECT_FLOAT_EQ(t.e1_phi0[3], 0.0f);
  EXPECT_NEAR(t.e2_phi1[3], 2 * kPi, 1e-6);
  // Closed form of the ring: a = (R0^2 + d^2 - R1^2) / (2 R0 d).
  const double R0 = 2.9, R1 = 3.2, d = 3, a = (R0 * R0 + d * d - R1 * R1) / (2 * R0 * d);
  EXPECT_NEAR(t.center_rho[0], R0 * a, 1e-5);
  EXPECT_NEAR(t.center_rho[3], R0 * std::sqrt(1 - a * a), 1e-5);
  EXPECT_NEAR(t.axis_p[0], 1.0, 1e-6);
  EXPECT_NEAR(t.theta[0], std::atan2(-a, std::sqrt(1 - a * a)), 1e-5);
  EXPECT_NEAR(t.theta[1], std::atan2(d - R0 * a, R0 * std::sqrt(1 - a * a)), 1e-5);
  EXPECT_EQ(t.ids[0], 0);
  EXPECT_EQ(t.ids[1], 1);
  EXPECT_EQ(c.gpu.atoms[0].ids[2], 1);
  EXPECT_EQ(c.gpu.atoms[1].ids[2], 1);
  EXPECT_TRUE(c.gpu.probes.empty());
}

TEST(SesContourBuildupGpu, ThreeAtomsSymmetricTwoProbes) {
  REQUIRE_CL();
  const double h = std::sqrt(3.0) / 2 * 3.2;
  SesSurfacePrim s = make_surface({{0, 0, 0}, {3.2, 0, 0}, {1.6, h, 0}}, {1.6, 1.6, 1.6}, 1.4);
  Compared c = compare_with_reference(s, Vec3d{1, 1, 1}, "three atoms");
  ASSERT_EQ(c.gpu.probes.size(), 2u);
  EXPECT_EQ(c.gpu.tori.size(), 3u);
  for (const SesProbeGpu& p : c.gpu.probes) {
    EXPECT_EQ(p.atoms[0], 0);
    EXPECT_EQ(p.atoms[1], 1);
    EXPECT_EQ(p.atoms[2], 2);
    // Above / below the centroid, 3.0 A from every center.
    EXPECT_NEAR(p.center_p[0] + 1, 1.6, 1e-4);
    EXPECT_NEAR(std::fabs(p.center_p[2] + 1), std::sqrt(3.0 * 3.0 - (3.2 * 3.2) / 3), 1e-4);
    EXPECT_FLOAT_EQ(p.center_p[3], 1.4f);
  }
  // The two probes are 2 * 2.36 A apart > 2p: no overlap.
  EXPECT_EQ(c.gpu.probes[0].counts[0], 0);
  EXPECT_EQ(c.gpu.probes[1].counts[0], 0);
}

TEST(SesContourBuildupGpu, RandomCluster30) {
  REQUIRE_CL();
  // Seeds 1 - 3, none skipped: the reference refuses no arrangement (issue 12).
  int tested = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0, 9), rad(1.2, 2.0);
    std::vector<Vec3d> c;
    std::vector<double> r;
    for (int i = 0; i < 30; ++i) {
      c.push_back({pos(rng), pos(rng), pos(rng)});
      r.push_back(rad(rng));
    }
    SesSurfacePrim s = make_surface(c, r, 1.4);
    compare_with_reference(s, Vec3d{4.5, 4.5, 4.5}, "random 30, seed " + std::to_string(seed));
    ++tested;
  }
  EXPECT_EQ(tested, 3);
}

// The cluster whose buried atom 8 the reference once gave a phantom saddle (two caps larger
// than hemispheres read as disjoint: tests/support/ses_clusters.h). The OpenCL build must
// agree with the fixed reference: atom 8 buried, no torus of it, same counts and probes.
TEST(SesContourBuildupGpu, BuriedSmallAtomGivesNoPhantomSaddle) {
  REQUIRE_CL();
  std::vector<Vec3d> c;
  std::vector<double> r;
  ocular::test::phantom_saddle_cluster(c, r);
  for (double p : {1.934, 2.2, 3.0}) {
    const Compared cmp = compare_with_reference(make_surface(c, r, p), Vec3d{0, 0, 0}, "phantom p " + std::to_string(p));
    EXPECT_EQ(cmp.gpu.atoms[8].ids[3] & 1, 1) << p;
    for (const SesTorusGpu& t : cmp.gpu.tori) EXPECT_FALSE(t.ids[0] == 8 || t.ids[1] == 8) << p;
  }
}

// A large probe: many spindle tori (rho < p) and overlapping fixed probes.
TEST(SesContourBuildupGpu, RandomClusterLargeProbe) {
  REQUIRE_CL();
  int tested = 0;
  for (unsigned seed = 100; seed < 103; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(0, 12), rad(1.0, 2.0);
    std::vector<Vec3d> c;
    std::vector<double> r;
    for (int i = 0; i < 30; ++i) {
      c.push_back({pos(rng), pos(rng), pos(rng)});
      r.push_back(rad(rng));
    }
    SesSurfacePrim s = make_surface(c, r, 3.0);
    const SesPatches ref = ses_contour_buildup(c, r, 3.0);
    compare_with_reference(s, Vec3d{6, 6, 6}, "random 30, p 3, seed " + std::to_string(seed));
    EXPECT_GT(ref.spindle_saddles, 0u);
    ++tested;
  }
  EXPECT_EQ(tested, 3);
}

// More neighbors than the first neighbor-slot count (96): the lists are rebuilt larger.
TEST(SesContourBuildupGpu, DenseClusterManyNeighbors) {
  REQUIRE_CL();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0, 7), rad(1.0, 1.5);
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (int i = 0; i < 140; ++i) {
    c.push_back({pos(rng), pos(rng), pos(rng)});
    r.push_back(rad(rng));
  }
  SesSurfacePrim s = make_surface(c, r, 1.4);
  Compared cmp = compare_with_reference(s, Vec3d{3.5, 3.5, 3.5}, "dense 140");
  EXPECT_GT(cmp.stats.max_neighbors, 96u);
}

TEST(SesContourBuildupGpu, Crambin) {
  REQUIRE_CL();
  SesSurfacePrim s = crambin();
  Compared c = compare_with_reference(s, centroid(s), "crambin");
  print_stats("crambin", c.stats);
  EXPECT_GT(c.gpu.probes.size(), 100u);
}

TEST(SesContourBuildupGpu, CrambinProbeRadii) {
  REQUIRE_CL();
  for (double p : {0.3, 0.8, 2.0, 3.5, 6.0}) {
    SesSurfacePrim s = crambin();
    s.probe_A = p;
    compare_with_reference(s, centroid(s), "crambin p " + std::to_string(p));
  }
}

TEST(SesContourBuildupGpu, CrambinFarFromOrigin) {
  REQUIRE_CL();
  SesSurfacePrim s0 = crambin(), s = crambin(1e4);
  SesPatchBuffers a = builder().build(s0, centroid(s0));
  SesPatchBuffers b = builder().build(s, centroid(s));
  check_layout(b, s);
  EXPECT_EQ(non_buried(a), non_buried(b));
  EXPECT_EQ(a.caps.size(), b.caps.size());
  EXPECT_EQ(a.tori.size(), b.tori.size());
  EXPECT_EQ(a.probes.size(), b.probes.size());
  EXPECT_EQ(a.probe_overlaps.size(), b.probe_overlaps.size());
  compare_with_reference(s, centroid(s), "crambin + 1e4 A");
  // Local coordinates relative to the molecule: the same floats up to rounding.
  for (size_t i = 0; i < std::min(a.probes.size(), b.probes.size()); ++i)
    for (int ax = 0; ax < 3; ++ax) EXPECT_NEAR(a.probes[i].center_p[ax], b.probes[i].center_p[ax], 1e-3);
}

TEST(SesContourBuildupGpu, CoincidentAndBuriedAtoms) {
  REQUIRE_CL();
  // Atom 1 duplicates atom 0; atom 3 lies inside atom 2's SAS sphere.
  const double h = std::sqrt(3.0) / 2 * 3.2;
  SesSurfacePrim s = make_surface({{0, 0, 0}, {0, 0, 0}, {3.2, 0, 0}, {3.3, 0.1, 0}, {1.6, h, 0}},
                                  {1.6, 1.6, 1.6, 0.8, 1.6}, 1.4);
  Compared c = compare_with_reference(s, Vec3d{0, 0, 0}, "coincident + buried");
  EXPECT_EQ(c.gpu.atoms[0].ids[3] & 1, 0);
  EXPECT_EQ(c.gpu.atoms[1].ids[3] & 1, 1);
  EXPECT_EQ(c.gpu.atoms[3].ids[3] & 1, 1);
  EXPECT_EQ(c.gpu.probes.size(), 2u);
  EXPECT_EQ(c.gpu.tori.size(), 3u);
}

TEST(SesContourBuildupGpu, CocircularSquare) {
  REQUIRE_CL();
  // Four atoms on a square: one probe position above and one below touches all four
  // (the reference: one concave quadrilateral each). The GPU layout has triangles only:
  // it emits every triangle of the four touching atoms, 4 per position, which together
  // cover the quadrilateral (twice); the rings' arcs are the reference's.
  SesSurfacePrim s = make_surface({{0, 0, 0}, {3.2, 0, 0}, {3.2, 3.2, 0}, {0, 3.2, 0}}, {1.6, 1.6, 1.6, 1.6}, 1.4);
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (const SesAtom& a : s.atoms) c.push_back(a.center), r.push_back(a.radius_A);
  const SesPatches ref = ses_contour_buildup(c, r, 1.4);
  ASSERT_EQ(ref.concave.size(), 2u);
  EXPECT_EQ(ref.cocircular_probes, 2u);
  SesPatchBuffers b = builder().build(s, Vec3d{1.6, 1.6, 0});
  check_layout(b, s);
  size_t ref_arcs = 0;
  for (const SesSaddle& sd : ref.saddles) ref_arcs += sd.arcs.size();
  EXPECT_EQ(b.tori.size(), ref_arcs);

  ASSERT_EQ(b.probes.size(), 8u);
  for (const SesProbeGpu& p : b.probes) {
    EXPECT_LE(p.atoms[2], 3);
    const Vec3d w{p.center_p[0] + 1.6, p.center_p[1] + 1.6, p.center_p[2]};
    double best = 1e300;
    for (const SesConcave& cc : ref.concave) best = std::min(best, length(w - cc.center));
    EXPECT_LT(best, 1e-4);
  }
}

TEST(SesContourBuildupGpu, ProbeZeroIsVdwSurface) {
  REQUIRE_CL();
  SesSurfacePrim s = crambin();
  s.probe_A = 0;
  SesPatchBuffers b = builder().build(s, centroid(s));
  check_layout(b, s);
  // With p = 0 no tori and no fixed probes are emitted (zero-width patches).
  EXPECT_TRUE(b.tori.empty());
  EXPECT_TRUE(b.probes.empty());
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (const SesAtom& a : s.atoms) c.push_back(a.center), r.push_back(a.radius_A);
  const SesPatches ref = ses_contour_buildup(c, r, 0.0);
  size_t ref_non_buried = 0;
  for (uint8_t x : ref.buried) ref_non_buried += x ? 0 : 1;
  EXPECT_EQ(non_buried(b), ref_non_buried);
  // Caps from R = r.
  for (const SesAtomGpu& a : b.atoms) EXPECT_EQ(a.color[3], a.center_radius[3]);
}

TEST(SesContourBuildupGpu, RejectsBadInput) {
  REQUIRE_CL();
  SesSurfacePrim s = make_surface({{0, 0, 0}}, {-1}, 1.4);
  EXPECT_THROW(builder().build(s, Vec3d{0, 0, 0}), InputError);
  s = make_surface({{0, 0, 0}}, {1}, -1);
  EXPECT_THROW(builder().build(s, Vec3d{0, 0, 0}), InputError);
  s = make_surface({{NAN, 0, 0}}, {1}, 1.4);
  EXPECT_THROW(builder().build(s, Vec3d{0, 0, 0}), InputError);
}

TEST(SesContourBuildupGpu, Ubiquitin) {
  REQUIRE_CL();
  SesSurfacePrim s = structure_surface("1ubq.pdb");
  compare_with_reference(s, centroid(s), "1ubq");
}

// Timings on 1AF6 (about 10k atoms), counts against the reference.
TEST(SesContourBuildupGpu, Timings1af6) {
  REQUIRE_CL();
  SesSurfacePrim s = structure_surface("1af6.pdb");
  builder().build(s, centroid(s));  // warm-up
  Compared c = compare_with_reference(s, centroid(s), "1af6");
  print_stats("1af6", c.stats);
}

// 1AON (about 58k atoms): only with OCULAR_SES_GPU_LARGE=1 (slow on CPU devices). A few
// near-tangent circles at the limit of float precision split arcs that the reference
// keeps whole (seen: 5 tori and 6 fixed probes more, of 136k and 91k).
TEST(SesContourBuildupGpu, Large1aon) {
  REQUIRE_CL();
  const char* v = std::getenv("OCULAR_SES_GPU_LARGE");
  if (!v || std::string(v) != "1") GTEST_SKIP() << "set OCULAR_SES_GPU_LARGE=1 to run";
  SesSurfacePrim s = structure_surface("1aon.pdb.gz");
  Compared c = compare_with_reference(s, centroid(s), "1aon", 16);
  print_stats("1aon", c.stats);
  // The 165k-atom ribosome where the shared data has it: builds, layout only.
  const std::string ribo = test::shared_data_dir() + "/structures/mmcif_6zu5.cif.gz";
  if (!test::shared_data_dir().empty() && test::file_exists(ribo)) {
    Structure st = load_structure(ribo);
    SesSurfacePrim r;
    r.probe_A = 1.4;
    for (size_t i = 0; i < st.atom_count(); ++i)
      r.atoms.push_back({st.position[i], double(st.vdw_radius_A[i]), Rgb(1, 1, 1), int32_t(i)});
    SesBuildStats rs;
    SesPatchBuffers b = builder().build(r, centroid(r), &rs);
    check_layout(b, r);
    std::printf("[6zu5] atoms %zu non-buried %zu tori %zu probes %zu\n", r.atoms.size(), non_buried(b), b.tori.size(),
                b.probes.size());
    print_stats("6zu5", rs);
  }
}

}  // namespace
