#include "cpu_ref/render/ses_patch_geometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cpu_ref/render/quartic_roots.h"
#include "cpu_ref/render/ray_sphere.h"

namespace ocular {

namespace {

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kAngleTol = 1e-9;  // rad: patches meet at their borders without cracks

double wrap_2pi(double t) {
  t = std::fmod(t, kTwoPi);
  return t < 0 ? t + kTwoPi : t;
}

// Box of the arc x(t) = c + rho (e1 cos t + e2 sin t), t in [t1, t2].
Bounds3d arc_bounds(const Vec3d& c, const Vec3d& e1, const Vec3d& e2, double rho, double t1, double t2) {
  Bounds3d b;
  b.add(c + (e1 * std::cos(t1) + e2 * std::sin(t1)) * rho);
  b.add(c + (e1 * std::cos(t2) + e2 * std::sin(t2)) * rho);
  for (int k = 0; k < 3; ++k) {
    const double phik = std::atan2(e2[k], e1[k]);  // coordinate k is extremal at phik, phik + pi
    for (double ext : {phik, phik + kTwoPi / 2}) {
      double off = wrap_2pi(ext - t1);
      if (off <= t2 - t1) b.add(c + (e1 * std::cos(ext) + e2 * std::sin(ext)) * rho);
    }
  }
  return b;
}

}  // namespace

SesPatchGeometry::SesPatchGeometry(const SesSurfacePrim& surface, const Vec3d& shift) {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t n = surface.atoms.size();
  centers_.resize(n);
  radii_.resize(n);
  sas_.resize(n);
  colors_.resize(n);
  atom_ids_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const SesAtom& a = surface.atoms[i];
    centers_[i] = a.center - shift;
    radii_[i] = a.radius_A;
    sas_[i] = a.radius_A + surface.probe_A;
    colors_[i] = a.color;
    atom_ids_[i] = a.atom_id;
  }
  patches_ = ses_contour_buildup(centers_, radii_, surface.probe_A);
  for (size_t i = 0; i < n; ++i)
    if (!patches_.buried[i]) {
      kinds_.push_back(Kind::Convex);
      index_.push_back(uint32_t(i));
      ++counts_.convex;
    }
  if (surface.probe_A > 0) {
    for (size_t s = 0; s < patches_.saddles.size(); ++s) {
      const SesSaddle& sd = patches_.saddles[s];
      counts_.spindle += sd.ring_radius < surface.probe_A;
      for (const auto& arc : sd.arcs) {
        kinds_.push_back(Kind::Saddle);
        index_.push_back(uint32_t(saddle_arcs_.size()));
        saddle_arcs_.push_back({uint32_t(s), arc.first, arc.second});
        Bounds3d b = arc_bounds(sd.ring_center, sd.e1, sd.e2, sd.ring_radius, arc.first, arc.second);
        const double p = surface.probe_A;
        b.lo -= Vec3d{p, p, p};
        b.hi += Vec3d{p, p, p};
        saddle_bounds_.push_back(b);
        ++counts_.saddle;
      }
    }
    // Per concave patch, once: the contact directions (coloring) and the polygon's edge
    // planes (the inside test), so that the per-ray tests only take dot products.
    concave_begin_.push_back(0);
    for (size_t c = 0; c < patches_.concave.size(); ++c) {
      kinds_.push_back(Kind::Concave);
      index_.push_back(uint32_t(c));
      ++counts_.concave;
      const SesConcave& cc = patches_.concave[c];
      const size_t m = cc.atoms.size();
      for (size_t k = 0; k < m; ++k) {
        const Vec3d da = centers_[cc.atoms[k]] - cc.center, db = centers_[cc.atoms[(k + 1) % m]] - cc.center;
        const Vec3d en = cross(da, db);
        concave_edges_.push_back({en, length(en)});
        concave_dirs_.push_back(normalize(da));
      }
      concave_begin_.push_back(uint32_t(concave_edges_.size()));
      concave_clip_.push_back(UINT32_MAX);
      if (cc.clipped()) {
        concave_clip_.back() = uint32_t(clip_.size());
        clip_.emplace_back(ConcaveClipView{centers_, sas_, patches_}, cc);
      }
    }
  }
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Bounds3d SesPatchGeometry::local_bounds(size_t prim) const {
  const uint32_t k = index_[prim];
  Bounds3d b;
  switch (kinds_[prim]) {
    case Kind::Convex: b.add_sphere(centers_[k], radii_[k]); break;
    case Kind::Saddle: b = saddle_bounds_[k]; break;
    case Kind::Concave: b.add_sphere(patches_.concave[k].center, patches_.probe_A); break;
  }
  return b;
}

bool SesPatchGeometry::intersect(size_t prim, const Vec3d& org, const Vec3d& dir, double tmin, double tmax,
                                 SesPatchHit* hit) const {
  switch (kinds_[prim]) {
    case Kind::Convex: return hit_convex(index_[prim], org, dir, tmin, tmax, hit);
    case Kind::Saddle: return hit_saddle(index_[prim], org, dir, tmin, tmax, hit);
    case Kind::Concave: return hit_concave(index_[prim], org, dir, tmin, tmax, hit);
  }
  return false;
}

bool SesPatchGeometry::hit_convex(uint32_t k, const Vec3d& org, const Vec3d& dir, double tmin, double tmax,
                                  SesPatchHit* hit) const {
  const Vec3d c = centers_[k];
  const double r = radii_[k], R = sas_[k];
  double lo = tmin;
  for (int root = 0; root < 2; ++root) {
    double t;
    if (!intersect_sphere(org, dir, c, r, lo, tmax, &t)) return false;
    const Vec3d u = normalize(org + dir * t - c);
    const Vec3d y = c + u * R;  // radial projection onto the SAS sphere
    bool exposed = true;
    for (uint32_t q = patches_.cutting_begin[k]; q < patches_.cutting_begin[k + 1] && exposed; ++q) {
      const uint32_t j = patches_.cutting[q];
      exposed = length2(y - centers_[j]) >= sas_[j] * sas_[j] * (1 - 1e-12);
    }
    if (exposed) {
      hit->t = t;
      hit->normal = u;
      hit->color = colors_[k];
      hit->atom_id = atom_ids_[k];
      return true;
    }
    lo = std::max(t, dot(c - org, dir));  // past the closest approach: the far root next
  }
  return false;
}

bool SesPatchGeometry::hit_saddle(uint32_t a, const Vec3d& org, const Vec3d& dir, double tmin, double tmax,
                                  SesPatchHit* hit) const {
  const SaddleArc& arc = saddle_arcs_[a];
  const SesSaddle& s = patches_.saddles[arc.saddle];
  const double p = patches_.probe_A, rho = s.ring_radius;
  // Chord of the ray through the torus's bounding sphere, from the closest approach.
  const Vec3d f = org - s.ring_center;
  const double tc = -dot(f, dir);
  const Vec3d o = f + dir * tc;
  const double L = length2(o), Rb = rho + p;
  if (L > Rb * Rb) return false;
  const double half = std::sqrt(Rb * Rb - L);
  const double lo = std::max(tmin - tc, -half), hi = std::min(tmax - tc, half);
  if (!(lo <= hi)) return false;
  const double g = dot(o, dir), e = L + rho * rho - p * p, z0 = dot(o, s.axis), zd = dot(dir, s.axis);
  const double r2 = rho * rho;
  const double c[5] = {e * e - 4 * r2 * (L - z0 * z0), 4 * g * e - 8 * r2 * (g - z0 * zd),
                       4 * g * g + 2 * e - 4 * r2 * (1 - zd * zd), 4 * g, 1};
  double roots[4];
  const int nr = polynomial_roots_in(c, 4, lo, hi, roots);
  for (int k = 0; k < nr; ++k) {
    const double sp = roots[k];
    if (!(sp > tmin - tc && sp < tmax - tc)) continue;
    const Vec3d x = o + dir * sp;  // relative to the ring center
    const double z = dot(x, s.axis);
    const Vec3d radial = x - s.axis * z;
    const double sr = length(radial);
    if (!(sr > 0)) continue;
    const double delta = (sr - rho) * (sr - rho) + z * z - p * p;
    if (std::fabs(delta) > std::fabs(delta + 4 * sr * rho)) continue;  // beyond the axis: the other tube circle
    const double phi = wrap_2pi(std::atan2(dot(radial, s.e2), dot(radial, s.e1)));
    const double off = wrap_2pi(phi - arc.t1 + kAngleTol);
    if (off > arc.t2 - arc.t1 + 2 * kAngleTol) continue;
    const double theta = std::atan2(z, rho - sr);
    if (theta < s.theta_i - kAngleTol || theta > s.theta_j + kAngleTol) continue;
    const Vec3d probe = radial * (rho / sr);
    hit->t = sp + tc;
    hit->normal = normalize(probe - x);
    const uint32_t atom = theta < 0 ? s.i : s.j;
    hit->color = colors_[atom];
    hit->atom_id = atom_ids_[atom];
    return true;
  }
  return false;
}

bool SesPatchGeometry::on_concave(uint32_t ci, const Vec3d& x) const {
  const SesConcave& cc = patches_.concave[ci];
  const Vec3d v = x - cc.center;
  const double lv = length(v);
  for (uint32_t k = concave_begin_[ci]; k < concave_begin_[ci + 1]; ++k)
    if (dot(v, concave_edges_[k].n) < -1e-12 * lv * concave_edges_[k].length) return false;
  const double p2 = patches_.probe_A * patches_.probe_A;
  for (uint32_t o : cc.overlaps)
    if (length2(x - patches_.concave[o].center) < p2 * (1 - 1e-12)) return false;
  if (concave_clip_[ci] != UINT32_MAX && clip_[concave_clip_[ci]].clips(v)) return false;
  return true;
}

bool SesPatchGeometry::hit_concave(uint32_t ci, const Vec3d& org, const Vec3d& dir, double tmin, double tmax,
                                   SesPatchHit* hit) const {
  const SesConcave& cc = patches_.concave[ci];
  const double p = patches_.probe_A;
  double lo = tmin;
  for (int root = 0; root < 2; ++root) {
    double t;
    if (!intersect_sphere(org, dir, cc.center, p, lo, tmax, &t)) return false;
    const Vec3d x = org + dir * t;
    if (on_concave(ci, x)) {
      hit->t = t;
      hit->normal = (cc.center - x) / p;
      const Vec3d v = x - cc.center;
      uint32_t best = cc.atoms[0];
      double best_c = -2;
      for (size_t k = 0; k < cc.atoms.size(); ++k) {
        double cs = dot(v, concave_dirs_[concave_begin_[ci] + k]);
        if (cs > best_c) { best_c = cs; best = cc.atoms[k]; }
      }
      hit->color = colors_[best];
      hit->atom_id = atom_ids_[best];
      return true;
    }
    lo = std::max(t, dot(cc.center - org, dir));  // past the closest approach: the far root next
  }
  return false;
}

}  // namespace ocular
