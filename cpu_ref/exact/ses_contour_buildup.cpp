#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/base/math.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cpu_ref/exact/circle_angles.h"
#include "common/base/error.h"
#include "common/base/timer.h"
#include "cpu_ref/exact/point_grid.h"
#include "cpu_ref/exact/ses_concave_clip.h"

namespace ocular {

namespace {

constexpr double kTwoPi = 2 * kPi;
constexpr double kParallelCross2 = 1e-24;  // |n_j x n_k|^2 below this: parallel axes (as in cap_region.cpp)
constexpr double kOnSphere = 1e-12;        // a crossing point this close to a circle lies on it

}  // namespace

namespace {


struct AtomResult {
  std::vector<uint32_t> cutting;  // neighbors whose SAS spheres cut this one
  std::vector<SesSaddle> saddles;
  std::vector<SesConcave> concave;
};

std::string atoms_text(const std::vector<uint32_t>& a) {
  std::string s;
  for (size_t k = 0; k < a.size(); ++k) s += (k ? ", " : "") + std::to_string(a[k]);
  return s;
}

// What every step reads: the atoms, their SAS radii, the probe, the neighbor grid.
struct BuildContext {
  const std::vector<Vec3d>& centers;
  const std::vector<double>& R;  // SAS radii r + p
  double p = 0;
  double r_max = 0;              // largest van der Waals radius
  const PointGrid& grid;         // atom centers, cell 2 r_max + 2 p
};

// Per-thread buffers of step 1-4, reused across atoms: no allocation in the inner loops.
struct AtomScratch {
  std::vector<uint32_t> nb;
  std::vector<SphereCap> caps;
  std::vector<uint32_t> cap_atom;
  std::vector<double> cap_d;
  std::vector<uint32_t> touch;
  std::vector<Vec3d> dir;
};

// Steps 1-4 for atom i: its caps, exposed region (convex patch), saddles (circles with j >
// i) and fixed probes (found on the sphere of the lowest touching index).
void atom_patches(const BuildContext& ctx, uint32_t i, AtomScratch& scratch, SesPatches* out, AtomResult& res) {
  const std::vector<Vec3d>& centers = ctx.centers;
  const std::vector<double>& R = ctx.R;
  const double p = ctx.p;
  std::vector<uint32_t>& nb = scratch.nb;
  std::vector<SphereCap>& caps = scratch.caps;
  std::vector<uint32_t>& cap_atom = scratch.cap_atom;
  std::vector<double>& cap_d = scratch.cap_d;
  std::vector<uint32_t>& touch = scratch.touch;
  std::vector<Vec3d>& dir = scratch.dir;
  const Vec3d ci = centers[i];
  const double Ri = R[i];
  ctx.grid.query(ci, Ri + ctx.r_max + p, nb);
  caps.clear();
  cap_atom.clear();
  cap_d.clear();
  bool buried = false;
  for (uint32_t j : nb) {
    if (j == i) continue;
    Vec3d D = centers[j] - ci;
    double Rj = R[j];
    double d2 = length2(D);
    if (!(d2 < (Ri + Rj) * (Ri + Rj))) continue;
    if (d2 == 0) {
      if (Rj > Ri || (Rj == Ri && j < i)) { buried = true; break; }
      continue;
    }
    double d = std::sqrt(d2);
    double num = Rj > Ri ? Ri * Ri + (d - Rj) * (d + Rj) : (Ri - Rj) * (Ri + Rj) + d2;
    double a = num / (2 * Ri * d);
    if (a <= -1) { buried = true; break; }
    if (a >= 1) continue;
    caps.push_back({D / d, a});
    cap_atom.push_back(j);
    cap_d.push_back(d);
  }
  if (buried) {
    out->buried[i] = 1;
    return;
  }
  res.cutting = cap_atom;
  CapRegion reg = exposed_region(caps);
  out->convex_unit_area[i] = reg.area;
  out->convex_unit_moment[i] = reg.moment;
  if (reg.area == 0 && !caps.empty()) {
    bool any = false;
    for (auto& a : reg.arcs) any = any || !a.empty();
    if (!any) {
      out->buried[i] = 1;
      return;
    }
  }
  // Saddles: circles (i, j) with j > i that have exposed arcs.
  for (size_t c = 0; c < caps.size(); ++c) {
    uint32_t j = cap_atom[c];
    if (j < i || reg.arcs[c].empty()) continue;
    SesSaddle s;
    s.i = i;
    s.j = j;
    double a = caps[c].a, sn = std::sqrt((1 - a) * (1 + a));
    s.axis = caps[c].n;
    s.e1 = cap_frame_e1(s.axis);
    s.e2 = cross(s.axis, s.e1);
    s.ring_center = ci + s.axis * (Ri * a);
    s.ring_radius = Ri * sn;
    // Meridian angles (measured from the direction toward the axis, positive toward j)
    // of the directions from a probe on the ring to c_i and to c_j.
    s.theta_i = std::atan2(-a, sn);
    s.theta_j = std::atan2(cap_d[c] - Ri * a, s.ring_radius);
    s.arcs = reg.arcs[c];
    res.saddles.push_back(std::move(s));
  }
  // Fixed probes: crossing points of circles (i, j), (i, k), i < j < k, outside every
  // other cap; cocircular touching sets are emitted once, by their smallest triple.
  for (size_t c1 = 0; c1 < caps.size(); ++c1) {
    if (cap_atom[c1] < i || reg.arcs[c1].empty()) continue;
    for (size_t c2 = 0; c2 < caps.size(); ++c2) {
      if (cap_atom[c2] <= cap_atom[c1] || reg.arcs[c2].empty()) continue;
      const SphereCap &A = caps[c1], &B = caps[c2];
      Vec3d w = cross(A.n, B.n);
      double W2 = length2(w);
      if (W2 < kParallelCross2) continue;
      Vec3d u = B.n * A.a - A.n * B.a;
      double disc = W2 - length2(u);
      if (!(disc > 0)) continue;
      double root = std::sqrt(disc);
      Vec3d base = cross(u, w);
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        Vec3d x = (base + w * (sgn * root)) / W2;
        touch.assign({i, cap_atom[c1], cap_atom[c2]});
        bool exposed = true;
        for (size_t l = 0; l < caps.size() && exposed; ++l) {
          if (l == c1 || l == c2) continue;
          double e = dot(x, caps[l].n) - caps[l].a;
          if (e > kOnSphere) exposed = false;
          else if (e >= -kOnSphere) touch.push_back(cap_atom[l]);
        }
        if (!exposed) continue;
        std::sort(touch.begin() + 1, touch.end());
        if (touch[1] < i) continue;  // emitted on the sphere of a smaller touching atom
        // Cocircular: emitted by the two smallest touching atoms whose circles on this
        // sphere have exposed arcs (at least two pass through an exposed vertex).
        if (touch.size() > 3) {
          uint32_t first = UINT32_MAX, second = UINT32_MAX;
          for (size_t l = 0; l < caps.size(); ++l) {
            if (reg.arcs[l].empty() || !std::binary_search(touch.begin() + 1, touch.end(), cap_atom[l])) continue;
            uint32_t a = cap_atom[l];
            if (a < first) { second = first; first = a; }
            else if (a < second) second = a;
          }
          if (first != cap_atom[c1] || second != cap_atom[c2]) continue;
        }
        SesConcave cc;
        cc.center = ci + x * Ri;
        // Order the contacts counterclockwise seen from outside the probe sphere.
        dir.clear();
        Vec3d mean{0, 0, 0};
        for (uint32_t a : touch) { dir.push_back(normalize(centers[a] - cc.center)); mean += dir.back(); }
        if (touch.size() == 3) {
          if (dot(dir[0], cross(dir[1], dir[2])) < 0) std::swap(touch[1], touch[2]);
        } else {
          Vec3d mz = normalize(mean), mx = cap_frame_e1(mz), my = cross(mz, mx);
          std::vector<std::pair<double, uint32_t>> ang;
          for (size_t k = 0; k < touch.size(); ++k)
            ang.push_back({std::atan2(dot(dir[k], my), dot(dir[k], mx)), touch[k]});
          std::sort(ang.begin(), ang.end());
          for (size_t k = 0; k < touch.size(); ++k) touch[k] = ang[k].second;
        }
        cc.atoms = touch;
        res.concave.push_back(std::move(cc));
      }
    }
  }
}

// Gathers the per-atom results in atom order: cutting lists (CSR), saddles, fixed probes.
void gather_atoms(std::vector<AtomResult>& per_atom, double p, SesPatches* out) {
  const size_t n = per_atom.size();
  out->cutting_begin.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i)
    out->cutting_begin[i + 1] = out->cutting_begin[i] + uint32_t(out->buried[i] ? 0 : per_atom[i].cutting.size());
  out->cutting.reserve(out->cutting_begin[n]);
  for (size_t i = 0; i < n; ++i)
    if (!out->buried[i])
      out->cutting.insert(out->cutting.end(), per_atom[i].cutting.begin(), per_atom[i].cutting.end());
  for (size_t i = 0; i < n; ++i) {
    for (auto& s : per_atom[i].saddles) out->saddles.push_back(std::move(s));
    for (auto& c : per_atom[i].concave) out->concave.push_back(std::move(c));
  }
  for (const SesSaddle& s : out->saddles) out->spindle_saddles += s.ring_radius < p;
  for (const SesConcave& c : out->concave) out->cocircular_probes += c.atoms.size() > 3;
}

// Step 5: probe-probe overlaps, and the concave patches that moving probes clip (see the header).
void probe_overlaps_and_clips(const BuildContext& ctx, SesPatches* out) {
  const std::vector<Vec3d>& centers = ctx.centers;
  const std::vector<double>& R = ctx.R;
  const double p = ctx.p;
  const size_t n = centers.size();
  std::vector<Vec3d> qc(out->concave.size());
  for (size_t k = 0; k < qc.size(); ++k) qc[k] = out->concave[k].center;
  PointGrid pg;
  pg.build(qc, 2 * p);
  std::vector<std::vector<uint32_t>> atom_saddles(n);
  for (size_t k = 0; k < out->saddles.size(); ++k) {
    atom_saddles[out->saddles[k].i].push_back(uint32_t(k));
    atom_saddles[out->saddles[k].j].push_back(uint32_t(k));
  }
  const ConcaveClipView view{centers, R, *out};
  using Range = tbb::blocked_range<size_t>;
  tbb::parallel_for(Range(0, out->concave.size(), 16), [&](const Range& range) {
    std::vector<uint32_t> cand, near_atoms, arcs_seen;
    for (size_t k = range.begin(); k != range.end(); ++k) {
      SesConcave& P = out->concave[k];
      const Vec3d q = P.center;
      pg.query(q, 2 * p, cand);
      std::vector<std::pair<Vec3d, double>> pcaps;  // (axis, cos of the angular radius)
      for (uint32_t o : cand) {
        if (o == k) continue;
        Vec3d D = qc[o] - q;
        double d = length(D);
        if (d < 2 * p && d > 0) {
          P.overlaps.push_back(o);
          pcaps.push_back({D / d, d / (2 * p)});
        }
      }
      const size_t m = P.atoms.size();
      std::vector<Vec3d> dir(m);
      for (size_t a = 0; a < m; ++a) dir[a] = normalize(centers[P.atoms[a]] - q);
      // Consistency: no fixed-probe cap reaches the part of an edge that is not beyond a
      // cusp (such edge points are saddle points, never inside a probe ball).
      for (size_t a = 0; a < m && !pcaps.empty(); ++a) {
        const uint32_t ia = P.atoms[a], ib = P.atoms[(a + 1) % m];
        Vec3d ax = normalize(centers[ib] - centers[ia]);
        Vec3d rel = q - centers[ia];
        Vec3d perp = rel - ax * dot(rel, ax);
        double pl = length(perp);
        Vec3d va = dir[a], vb = dir[(a + 1) % m];
        for (int t = 1; t < 8; ++t) {
          Vec3d v = normalize(va * (8.0 - t) + vb * double(t));
          if (pl > 0 && dot(q + v * p - centers[ia], perp) / pl <= 1e-9 * p) continue;  // at or beyond the cusp
          for (uint32_t o : P.overlaps)
            if (length2(q - qc[o] + v * p) < p * p * (1 - 1e-9))
              throw InputError("ses: singular SES not handled: the probe touching atoms " + atoms_text(P.atoms) +
                               " is cut by another fixed probe across its saddle edge " + std::to_string(ia) +
                               "-" + std::to_string(ib));
        }
      }
      // Moving probes that clip the polygon (cpu_ref/exact/ses_concave_clip.h): none where the
      // probe's own atoms prove it, else the molecule's features near q decide.
      if (concave_unclipped_by_own_atoms(view, P)) continue;
      ctx.grid.query(q, ctx.r_max + 3 * p, near_atoms);
      arcs_seen.clear();
      for (uint32_t a : near_atoms) {
        if (length(centers[a] - q) >= R[a] + 2 * p) continue;
        for (uint32_t si : atom_saddles[a]) arcs_seen.push_back(si);
      }
      std::sort(arcs_seen.begin(), arcs_seen.end());
      arcs_seen.erase(std::unique(arcs_seen.begin(), arcs_seen.end()), arcs_seen.end());
      find_concave_clips(view, arcs_seen, near_atoms, P);
    }
  });
}

}  // namespace

SesPatches ses_contour_buildup(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe_A) {
  if (centers.size() != radii.size())
    throw InputError("ses: " + std::to_string(centers.size()) + " centers but " + std::to_string(radii.size()) +
                     " radii");
  if (!std::isfinite(probe_A) || probe_A < 0) throw InputError("ses: probe radius must be finite and >= 0");
  if (centers.size() > size_t(UINT32_MAX)) throw InputError("ses: too many atoms");
  const size_t n = centers.size();
  const double p = probe_A;
  double r_max = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!is_finite(centers[i])) throw InputError("ses: atom " + std::to_string(i) + ": center is not finite");
    if (!std::isfinite(radii[i]) || !(radii[i] > 0))
      throw InputError("ses: atom " + std::to_string(i) + ": radius must be finite and > 0 (got " +
                       std::to_string(radii[i]) + ")");
    r_max = std::max(r_max, radii[i]);
  }
  SesPatches out;
  out.probe_A = p;
  out.buried.assign(n, 0);
  out.convex_unit_area.assign(n, 0.0);
  out.convex_unit_moment.assign(n, Vec3d{0, 0, 0});
  out.cutting_begin.assign(1, 0);
  if (n == 0) return out;
  std::vector<double> R(n);
  for (size_t i = 0; i < n; ++i) R[i] = radii[i] + p;
  auto lap = [t = Clock::now()]() mutable {
    const double s = seconds_since(t);
    t = Clock::now();
    return s;
  };
  PointGrid grid;
  grid.build(centers, 2 * r_max + 2 * p);
  out.timings.grid_s = lap();
  const BuildContext ctx{centers, R, p, r_max, grid};

  // Steps 1-4, per atom.
  std::vector<AtomResult> per_atom(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& range) {
    AtomScratch scratch;
    for (size_t i = range.begin(); i != range.end(); ++i) atom_patches(ctx, uint32_t(i), scratch, &out, per_atom[i]);
  });
  out.timings.atoms_s = lap();
  gather_atoms(per_atom, p, &out);
  out.timings.gather_s = lap();
  // Step 5.
  if (p > 0 && !out.concave.empty()) probe_overlaps_and_clips(ctx, &out);
  out.timings.overlaps_s = lap();
  return out;
}

}  // namespace ocular
