// The exact Gaussian density surface of the reference backend: the level set D(p) = I of
// the analytic truncated sum (common/scene/gaussian_surface.h), no grid,
//   D(p) = sum_i g_i(p),  g_i(p) = exp(-|p - c_i|^2 / (2 alpha_i^2)) for |p - c_i| <= R_i,
//   0 beyond,  R_i = cutoff_sigmas * alpha_i,
// in double precision: point queries (D, analytic gradient, density-weighted color, the
// atom of largest term) and the first crossing of a ray.
//
// Inside is D >= I, outside D < I. A ray's hit is the first t in (tmin, tmax) where the
// state (inside or outside) differs from the state at tmin: a simple root of D - I, or a
// place where D jumps across I at a cutoff sphere (the truncated sum is discontinuous
// there, by at most exp(-cutoff_sigmas^2 / 2) a term).
//
// First-hit guarantee. Space is cut into a uniform grid of cells. Per cell, bounds of D
// over the whole (slightly enlarged) cell classify it at build time as all outside,
// all inside, or "may cross" (only the last ones hold a list of the atoms whose cutoff
// sphere meets them: every term that can be nonzero in the cell). A ray walks the cells
// front to back (3D DDA; the t-intervals of consecutive cells are contiguous, so no part
// of the ray is skipped); the state is carried from cell to cell. In a "may cross" cell
// the ray's interval [a, b] is searched depth first, left half before right half, with
// rigorous bounds that follow from the closed form of each term along the ray,
//   g_i(t) = A_i exp(-(t - t_i)^2 / (2 alpha_i^2)) on its support [t_i - w_i, t_i + w_i]
// (t_i the closest approach, A_i = exp(-d_i^2 / (2 alpha_i^2)), d_i the ray's distance
// from c_i): on a segment, sum_i max g_i >= D >= sum_i min g_i (max at t_i clamped to the
// segment, min at an end, 0 when the support ends inside), and the derivative bounds
// sum_i min g_i' <= D' <= sum_i max g_i' (g_i' = -(t - t_i)/alpha_i^2 g_i is extremal at
// the ends or at t_i -+ alpha_i, where |g_i'| = A_i exp(-1/2) / alpha_i -- the per-term
// Lipschitz bound). A segment is discarded only when the value bounds prove D - I has one
// sign on it (no crossing), and accepted only when the derivative bounds prove D monotone
// on it (no cutoff jump against that direction inside): then the crossing is unique and
// exists iff the end states differ; it is refined by safeguarded Newton + bisection to
// full double precision. Otherwise the segment is halved. Every crossing lies in a segment
// that is never discarded, and segments are visited in order, so the first one found is
// the first one on the ray.
// Assumption: the halving stops at segments of length ~1e-9 (1 + |t|) A; a segment that
// short that is neither excluded nor monotone and shows no change of state is taken as
// not crossed. That happens only where D - I and D' vanish together -- the ray touches the
// surface tangentially (a double root) within 1e-9 A -- a set of rays of measure zero,
// and then nothing is missed but a touching point. Everything else, thin features
// included, is found: no step length is ever taken on trust.
#pragma once
#include <cstdint>
#include <vector>

#include "common/scene/gaussian_surface.h"

namespace ocular {

struct GaussianSample {
  double density = 0;
  Vec3d gradient;           // dD/dp
  Rgb color;                // sum_i g_i color_i / sum_i g_i (black where D = 0)
  int32_t atom_id = -1;     // the atom of largest term (-1 where D = 0)
  // The outward unit normal -grad D / |grad D| (falls back to `fallback` where grad D = 0).
  Vec3d outward_normal(const Vec3d& fallback) const;
};

class GaussianImplicit {
 public:
  // Atoms are stored relative to `frame_origin` (world); every point and ray below is
  // given in that local frame. cell_size_A <= 0 picks one (0.3 x the largest cutoff radius,
  // enlarged if the grid would exceed ~8 M cells). InputError on invalid atoms or
  // parameters (alpha <= 0, non-finite coordinates, cutoff_sigmas <= 0).
  explicit GaussianImplicit(const GaussianSurfacePrim& surface, const Vec3d& frame_origin = {},
                            double cell_size_A = 0);

  const Vec3d& frame_origin() const { return frame_origin_; }
  double isovalue() const { return isovalue_; }
  // No crossing can exist (no atoms, isovalue <= 0, or every cell all outside / inside).
  bool empty() const { return active_cells_ == 0; }
  // Local-frame box of the cutoff spheres (what the ray walk covers).
  const Bounds3d& local_bounds() const { return bounds_; }
  size_t cell_count() const { return state_.size(); }
  size_t active_cell_count() const { return active_cells_; }
  double cell_size() const { return cell_; }

  // The truncated sum and its analytic gradient, color and dominant atom at p (local).
  double density(const Vec3d& p) const;
  GaussianSample sample(const Vec3d& p) const;

  // The first change of state along o + t d (d unit length), t in (tmin, tmax), in *t_hit.
  bool intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax, double* t_hit) const;
  bool occluded(const Vec3d& o, const Vec3d& d, double tmin, double tmax) const {
    double t;
    return intersect(o, d, tmin, tmax, &t);
  }

 private:
  struct Atom { Vec3d c; double alpha, r2, k; Rgb color; int32_t id; };
  enum CellState : uint8_t { kOutside = 0, kInside = 1, kMayCross = 2 };

  int64_t cell_index(int64_t i, int64_t j, int64_t k) const { return (k * ny_ + j) * nx_ + i; }
  // Atoms whose cutoff sphere may contain p (from the coarse grid), calls f(atom index).
  template <typename F> void for_atoms_near(const Vec3d& p, F&& f) const;
  // Searches cell `cell` on [a, b]; *state is the state at a (1 inside, 0 outside, -1 not
  // known yet: the ray starts here), updated to the state at b when nothing is found.
  bool search_cell(int64_t cell, const Vec3d& o, const Vec3d& d, double a, double b, int* state,
                   double* t_hit) const;

  std::vector<Atom> atoms_;
  Vec3d frame_origin_;
  double isovalue_ = 0.5;
  double cut_value_ = 0;  // a term's value on its cutoff sphere
  double max_cutoff_ = 0;
  Bounds3d bounds_;
  // Fine grid (the ray walk): state per cell, atom lists of "may cross" cells (CSR).
  Vec3d grid_lo_;
  double cell_ = 1;
  int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<uint8_t> state_;
  std::vector<uint32_t> list_begin_;  // per cell, into list_atoms_ (size cells + 1)
  std::vector<uint32_t> list_atoms_;
  size_t active_cells_ = 0;
  // Coarse grid (point queries): cell size >= the largest cutoff radius.
  Vec3d coarse_lo_;
  double coarse_cell_ = 1;
  int64_t cx_ = 0, cy_ = 0, cz_ = 0;
  std::vector<uint32_t> coarse_begin_, coarse_atoms_;
};

}  // namespace ocular
