#include "cpu_ref/exact/gaussian_implicit.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/base/error.h"

namespace ocular {

namespace {

constexpr int kMaxDepth = 60;          // halvings of one cell's interval (see min_len below)
constexpr int64_t kMaxFineCells = int64_t(8) << 20;
constexpr int64_t kMaxCoarseCells = int64_t(4) << 20;

// One term along a ray: g(t) = A exp(-k (t - tc)^2) for t in [s, e], 0 outside.
struct Term {
  double tc, s, e, A, k, alpha, dpeak;  // dpeak = A exp(-1/2) / alpha = max |g'|
};

struct Scratch {
  std::vector<Term> terms;
  std::vector<double> pool;  // (kMaxDepth + 2) arrays of terms.size() values
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

inline double term_value(const Term& q, double t) {
  if (t < q.s || t > q.e) return 0.0;
  const double u = t - q.tc;
  return q.A * std::exp(-q.k * u * u);
}

// Slab test of o + t d against [lo, hi]; false when the line misses the box.
bool ray_box(const Vec3d& o, const Vec3d& d, const Vec3d& lo, const Vec3d& hi, double* t0, double* t1) {
  double a = -HUGE_VAL, b = HUGE_VAL;
  for (int ax = 0; ax < 3; ++ax) {
    const double oa = o[ax], da = d[ax], l = lo[ax], h = hi[ax];
    if (da == 0.0) {
      if (oa < l || oa > h) return false;
      continue;
    }
    double ta = (l - oa) / da, tb = (h - oa) / da;
    if (ta > tb) std::swap(ta, tb);
    a = std::max(a, ta);
    b = std::min(b, tb);
  }
  *t0 = a;
  *t1 = b;
  return a <= b;
}

// The state-carrying first-crossing search on one cell's interval (see the header).
class CellSearch {
 public:
  CellSearch(const std::vector<Term>& terms, double* pool, double iso, double eps_cut)
      : q_(terms), n_(terms.size()), pool_(pool), iso_(iso), eps_cut_(eps_cut) {}

  double* slot(int i) const { return pool_ + size_t(i) * n_; }
  double fill(double t, double* g) const {
    double sum = 0;
    for (size_t i = 0; i < n_; ++i) sum += (g[i] = term_value(q_[i], t));
    return sum;
  }

  // First crossing in (a, b] given the per-term values and sums at both ends.
  bool solve(double a, const double* ga, double da, double b, const double* gb, double db, int depth,
             double* t_hit) const {
    const bool sa = da >= iso_, sb = db >= iso_;
    double up = 0, low = 0, dmin = 0, dmax = 0;
    bool up_jump = false, down_jump = false;
    for (size_t i = 0; i < n_; ++i) {
      const Term& q = q_[i];
      const double lo = std::max(a, q.s), hi = std::min(b, q.e);
      if (lo > hi) continue;
      const bool full = q.s <= a && q.e >= b;
      const double glo = lo == a ? ga[i] : eps_cut_;
      const double ghi = hi == b ? gb[i] : eps_cut_;
      up += q.tc <= lo ? glo : (q.tc >= hi ? ghi : q.A);
      if (full) low += std::min(ga[i], gb[i]);
      const double plo = -2 * q.k * (lo - q.tc) * glo, phi = -2 * q.k * (hi - q.tc) * ghi;
      double mx = std::max(plo, phi), mn = std::min(plo, phi);
      const double tl = q.tc - q.alpha, tr = q.tc + q.alpha;
      if (tl >= lo && tl <= hi) mx = std::max(mx, q.dpeak);
      if (tr >= lo && tr <= hi) mn = std::min(mn, -q.dpeak);
      if (!full) {
        mx = std::max(mx, 0.0);
        mn = std::min(mn, 0.0);
      }
      dmax += mx;
      dmin += mn;
      if (q.s > a && q.s <= b) up_jump = true;
      if (q.e >= a && q.e < b) down_jump = true;
    }
    if (sa == sb && (up < iso_ || low >= iso_)) return false;  // D - I has one sign here
    const bool monotone = (dmin > 0 && !down_jump) || (dmax < 0 && !up_jump);
    const double min_len = 1e-9 * (1.0 + std::fabs(a));
    if (monotone || b - a <= min_len || depth >= kMaxDepth) {
      if (sa == sb) return false;
      *t_hit = refine(a, b, sa);
      return true;
    }
    const double m = 0.5 * (a + b);
    double* gm = slot(2 + depth);
    const double dm = fill(m, gm);
    if (solve(a, ga, da, m, gm, dm, depth + 1, t_hit)) return true;
    return solve(m, gm, dm, b, gb, db, depth + 1, t_hit);
  }

 private:
  // g(t) < 0 where the state is that of a; Newton (f, f') with bisection safeguard
  // (Numerical Recipes' rtsafe): the bracket [xl, xh] always holds the change of state.
  double refine(double a, double b, bool sa) const {
    const double sign = sa ? -1.0 : 1.0;
    auto eval = [&](double t, double* f, double* fp) {
      double D = 0, Dp = 0;
      for (size_t i = 0; i < n_; ++i) {
        const Term& q = q_[i];
        if (t < q.s || t > q.e) continue;
        const double u = t - q.tc, g = q.A * std::exp(-q.k * u * u);
        D += g;
        Dp += -2 * q.k * u * g;
      }
      *f = sign * (D - iso_);
      *fp = sign * Dp;
      return (D >= iso_) == sa;  // same state as a
    };
    double xl = a, xh = b;
    double rts = 0.5 * (a + b), dxold = b - a, dx = dxold, f, df;
    if (eval(rts, &f, &df)) xl = rts; else xh = rts;
    for (int it = 0; it < 200; ++it) {
      const double xacc = 1e-15 * (1.0 + std::fabs(rts));
      if (((rts - xh) * df - f) * ((rts - xl) * df - f) > 0 || std::fabs(2 * f) > std::fabs(dxold * df) ||
          !(df != 0)) {
        dxold = dx;
        dx = 0.5 * (xh - xl);
        rts = xl + dx;
        if (rts == xl || rts == xh) break;
      } else {
        dxold = dx;
        dx = f / df;
        const double prev = rts, cand = rts - dx;
        const bool in_bracket = cand > xl && cand < xh;
        if (std::fabs(dx) < xacc) {  // converged (a step that leaves the bracket: stay)
          if (in_bracket) rts = cand;
          break;
        }
        if (in_bracket) {
          rts = cand;
        } else {
          dx = 0.5 * (xh - xl);
          rts = xl + dx;
        }
        if (rts == prev) break;
      }
      if (std::fabs(dx) < xacc) break;
      if (eval(rts, &f, &df)) xl = rts; else xh = rts;
    }
    return std::min(std::max(rts, std::nextafter(a, HUGE_VAL)), b);
  }

  const std::vector<Term>& q_;
  size_t n_;
  double* pool_;
  double iso_, eps_cut_;
};

}  // namespace

Vec3d GaussianSample::outward_normal(const Vec3d& fallback) const {
  const double g = length(gradient);
  if (!(g > 0) || !std::isfinite(g)) return fallback;
  return gradient * (-1.0 / g);
}

GaussianImplicit::GaussianImplicit(const GaussianSurfacePrim& s, const Vec3d& frame_origin, double cell_size_A)
    : frame_origin_(frame_origin), isovalue_(s.isovalue), cut_value_(gaussian_truncation_error(s.cutoff_sigmas)) {
  if (!(s.cutoff_sigmas > 0) || !std::isfinite(s.cutoff_sigmas))
    throw InputError("Gaussian surface: cutoff_sigmas must be a positive number");
  if (!std::isfinite(s.isovalue)) throw InputError("Gaussian surface: the isovalue must be a finite number");
  atoms_.reserve(s.atoms.size());
  for (size_t i = 0; i < s.atoms.size(); ++i) {
    const GaussianAtom& a = s.atoms[i];
    if (!(a.alpha_A > 0) || !std::isfinite(a.alpha_A) || !is_finite(a.center))
      throw InputError("Gaussian surface: atom " + std::to_string(a.atom_id) +
                       " has a non-finite position or a Gaussian width that is not positive");
    const double r = s.cutoff_sigmas * a.alpha_A;
    Atom la{a.center - frame_origin, a.alpha_A, r * r, 0.5 / (a.alpha_A * a.alpha_A), a.color, a.atom_id};
    atoms_.push_back(la);
    bounds_.add_sphere(la.c, r);
    max_cutoff_ = std::max(max_cutoff_, r);
  }
  if (atoms_.empty()) return;

  // Coarse grid for point queries: an atom's cutoff sphere reaches only the 27 cells
  // around its own.
  {
    coarse_cell_ = max_cutoff_;
    const Vec3d ext = bounds_.extent();
    for (;;) {
      cx_ = int64_t(ext.x / coarse_cell_) + 1;
      cy_ = int64_t(ext.y / coarse_cell_) + 1;
      cz_ = int64_t(ext.z / coarse_cell_) + 1;
      if (double(cx_) * cy_ * cz_ <= double(kMaxCoarseCells)) break;
      coarse_cell_ *= 1.5;
    }
    coarse_lo_ = bounds_.lo;
    const size_t n = size_t(cx_ * cy_ * cz_);
    std::vector<uint32_t> count(n + 1, 0), cell_of(atoms_.size());
    for (size_t i = 0; i < atoms_.size(); ++i) {
      const Vec3d r = (atoms_[i].c - coarse_lo_) / coarse_cell_;
      const int64_t ci = std::clamp<int64_t>(int64_t(r.x), 0, cx_ - 1);
      const int64_t cj = std::clamp<int64_t>(int64_t(r.y), 0, cy_ - 1);
      const int64_t ck = std::clamp<int64_t>(int64_t(r.z), 0, cz_ - 1);
      cell_of[i] = uint32_t((ck * cy_ + cj) * cx_ + ci);
      ++count[cell_of[i] + 1];
    }
    for (size_t c = 0; c < n; ++c) count[c + 1] += count[c];
    coarse_begin_ = count;
    coarse_atoms_.resize(atoms_.size());
    for (size_t i = 0; i < atoms_.size(); ++i) coarse_atoms_[count[cell_of[i]]++] = uint32_t(i);
  }
  if (!(isovalue_ > 0)) return;  // empty surface: D >= 0 > I (or = I) everywhere

  // Fine grid: classify every cell by bounds of D over it (enlarged by a margin that
  // covers the rounding of the ray walk), and list the atoms of the "may cross" ones.
  cell_ = cell_size_A > 0 ? cell_size_A : 0.3 * max_cutoff_;
  const Vec3d ext = bounds_.extent();
  for (;;) {
    nx_ = std::max<int64_t>(1, int64_t(std::ceil(ext.x / cell_)));
    ny_ = std::max<int64_t>(1, int64_t(std::ceil(ext.y / cell_)));
    nz_ = std::max<int64_t>(1, int64_t(std::ceil(ext.z / cell_)));
    if (double(nx_) * ny_ * nz_ <= double(kMaxFineCells)) break;
    cell_ *= 1.26;
  }
  grid_lo_ = bounds_.lo;
  const double mag = std::max({std::fabs(bounds_.lo.x), std::fabs(bounds_.lo.y), std::fabs(bounds_.lo.z),
                               std::fabs(bounds_.hi.x), std::fabs(bounds_.hi.y), std::fabs(bounds_.hi.z)});
  const double margin = 1e-6 * cell_ + 1e-12 * mag;
  const size_t cells = size_t(nx_ * ny_ * nz_);
  state_.assign(cells, kOutside);
  std::vector<std::vector<uint32_t>> slab_lists(static_cast<size_t>(nz_));
  std::vector<std::vector<uint32_t>> slab_counts(static_cast<size_t>(nz_));
  const double iso = isovalue_;
  tbb::parallel_for(int64_t(0), nz_, [&](int64_t k) {
    std::vector<uint32_t>& lists = slab_lists[size_t(k)];
    std::vector<uint32_t>& counts = slab_counts[size_t(k)];
    counts.assign(size_t(nx_ * ny_), 0);
    for (int64_t j = 0; j < ny_; ++j)
      for (int64_t i = 0; i < nx_; ++i) {
        const Vec3d lo = grid_lo_ + Vec3d{double(i), double(j), double(k)} * cell_ - Vec3d{margin, margin, margin};
        const Vec3d hi = grid_lo_ + Vec3d{double(i + 1), double(j + 1), double(k + 1)} * cell_ +
                         Vec3d{margin, margin, margin};
        const size_t before = lists.size();
        double upper = 0, lower = 0;
        const Vec3d qlo = (lo - coarse_lo_) / coarse_cell_ - Vec3d{1, 1, 1};
        const Vec3d qhi = (hi - coarse_lo_) / coarse_cell_ + Vec3d{1, 1, 1};
        const int64_t i0 = std::max<int64_t>(0, int64_t(std::floor(qlo.x))),
                      i1 = std::min<int64_t>(cx_ - 1, int64_t(qhi.x));
        const int64_t j0 = std::max<int64_t>(0, int64_t(std::floor(qlo.y))),
                      j1 = std::min<int64_t>(cy_ - 1, int64_t(qhi.y));
        const int64_t k0 = std::max<int64_t>(0, int64_t(std::floor(qlo.z))),
                      k1 = std::min<int64_t>(cz_ - 1, int64_t(qhi.z));
        for (int64_t ck = k0; ck <= k1; ++ck)
          for (int64_t cj = j0; cj <= j1; ++cj)
            for (int64_t ci = i0; ci <= i1; ++ci) {
              const size_t c = size_t((ck * cy_ + cj) * cx_ + ci);
              for (uint32_t q = coarse_begin_[c]; q < coarse_begin_[c + 1]; ++q) {
                const Atom& a = atoms_[coarse_atoms_[q]];
                double dmin2 = 0, dmax2 = 0;
                for (int ax = 0; ax < 3; ++ax) {
                  const double x = a.c[ax], l = lo[ax], h = hi[ax];
                  const double dn = x < l ? l - x : (x > h ? x - h : 0.0);
                  const double df = std::max(std::fabs(x - l), std::fabs(x - h));
                  dmin2 += dn * dn;
                  dmax2 += df * df;
                }
                if (dmin2 > a.r2) continue;
                lists.push_back(coarse_atoms_[q]);
                upper += std::exp(-a.k * dmin2);
                if (dmax2 <= a.r2) lower += std::exp(-a.k * dmax2);
              }
            }
        const size_t cell = size_t(cell_index(i, j, k));
        uint8_t st = upper < iso ? kOutside : (lower >= iso ? kInside : kMayCross);
        state_[cell] = st;
        if (st != kMayCross) {
          lists.resize(before);
        } else {
          std::sort(lists.begin() + long(before), lists.end());
          counts[size_t(j * nx_ + i)] = uint32_t(lists.size() - before);
        }
      }
  });
  list_begin_.assign(cells + 1, 0);
  size_t total = 0;
  for (int64_t k = 0; k < nz_; ++k) total += slab_lists[size_t(k)].size();
  if (total > size_t(std::numeric_limits<uint32_t>::max()))
    throw InputError("Gaussian surface: too many atom-cell pairs for the exact surface; use fewer atoms");
  list_atoms_.reserve(total);
  for (int64_t k = 0; k < nz_; ++k) {
    list_atoms_.insert(list_atoms_.end(), slab_lists[size_t(k)].begin(), slab_lists[size_t(k)].end());
    std::vector<uint32_t>().swap(slab_lists[size_t(k)]);
  }
  uint32_t off = 0;
  for (int64_t k = 0; k < nz_; ++k)
    for (int64_t j = 0; j < ny_; ++j)
      for (int64_t i = 0; i < nx_; ++i) {
        const size_t cell = size_t(cell_index(i, j, k));
        list_begin_[cell] = off;
        off += slab_counts[size_t(k)][size_t(j * nx_ + i)];
        if (state_[cell] == kMayCross) ++active_cells_;
      }
  list_begin_[cells] = off;
}

template <typename F>
void GaussianImplicit::for_atoms_near(const Vec3d& p, F&& f) const {
  if (atoms_.empty()) return;
  const Vec3d r = (p - coarse_lo_) / coarse_cell_;
  if (!is_finite(r)) return;
  const double fx = std::floor(r.x), fy = std::floor(r.y), fz = std::floor(r.z);
  if (fx < -2 || fy < -2 || fz < -2 || fx > double(cx_ + 1) || fy > double(cy_ + 1) || fz > double(cz_ + 1)) return;
  const int64_t i0 = std::max<int64_t>(0, int64_t(fx) - 1), i1 = std::min<int64_t>(cx_ - 1, int64_t(fx) + 1);
  const int64_t j0 = std::max<int64_t>(0, int64_t(fy) - 1), j1 = std::min<int64_t>(cy_ - 1, int64_t(fy) + 1);
  const int64_t k0 = std::max<int64_t>(0, int64_t(fz) - 1), k1 = std::min<int64_t>(cz_ - 1, int64_t(fz) + 1);
  for (int64_t k = k0; k <= k1; ++k)
    for (int64_t j = j0; j <= j1; ++j)
      for (int64_t i = i0; i <= i1; ++i) {
        const size_t c = size_t((k * cy_ + j) * cx_ + i);
        for (uint32_t q = coarse_begin_[c]; q < coarse_begin_[c + 1]; ++q) f(coarse_atoms_[q]);
      }
}

double GaussianImplicit::density(const Vec3d& p) const {
  double sum = 0;
  for_atoms_near(p, [&](uint32_t i) {
    const Atom& a = atoms_[i];
    const double r2 = length2(p - a.c);
    if (r2 <= a.r2) sum += std::exp(-a.k * r2);
  });
  return sum;
}

GaussianSample GaussianImplicit::sample(const Vec3d& p) const {
  GaussianSample s;
  double wr = 0, wg = 0, wb = 0, best = -1;
  for_atoms_near(p, [&](uint32_t i) {
    const Atom& a = atoms_[i];
    const Vec3d v = p - a.c;
    const double r2 = length2(v);
    if (r2 > a.r2) return;
    const double g = std::exp(-a.k * r2);
    s.density += g;
    s.gradient += v * (-2 * a.k * g);
    wr += g * a.color.r;
    wg += g * a.color.g;
    wb += g * a.color.b;
    if (g > best) {
      best = g;
      s.atom_id = a.id;
    }
  });
  if (s.density > 0) s.color = Rgb(float(wr / s.density), float(wg / s.density), float(wb / s.density));
  return s;
}

bool GaussianImplicit::search_cell(int64_t cell, const Vec3d& o, const Vec3d& d, double a, double b, int* state,
                                   double* t_hit) const {
  Scratch& sc = scratch();
  sc.terms.clear();
  for (uint32_t q = list_begin_[size_t(cell)]; q < list_begin_[size_t(cell) + 1]; ++q) {
    const Atom& at = atoms_[list_atoms_[q]];
    const Vec3d oc = o - at.c;
    const double tc = -dot(oc, d);
    const Vec3d perp = oc + d * tc;
    const double d2 = dot(perp, perp);
    if (d2 > at.r2) continue;
    const double w = std::sqrt(at.r2 - d2);
    const double s = tc - w, e = tc + w;
    if (e < a || s > b) continue;
    const double A = std::exp(-at.k * d2);
    sc.terms.push_back({tc, s, e, A, at.k, at.alpha, A * 0.6065306597126334 / at.alpha});
  }
  const size_t n = sc.terms.size();
  if (sc.pool.size() < n * (kMaxDepth + 2)) sc.pool.resize(n * (kMaxDepth + 2));
  CellSearch cs(sc.terms, sc.pool.data(), isovalue_, cut_value_);
  double* ga = cs.slot(0);
  double* gb = cs.slot(1);
  const double da = cs.fill(a, ga);
  const bool sa = da >= isovalue_;
  if (*state < 0) {
    *state = sa;  // the ray starts in this cell
  } else if (*state != int(sa)) {  // the carried state disagrees at the shared end: D = I there
    *t_hit = a;
    return true;
  }
  const double db = cs.fill(b, gb);
  if (b > a && cs.solve(a, ga, da, b, gb, db, 0, t_hit)) return true;
  *state = db >= isovalue_;
  return false;
}

bool GaussianImplicit::intersect(const Vec3d& o, const Vec3d& d, double tmin, double tmax, double* t_hit) const {
  if (active_cells_ == 0 || !(tmax > tmin)) return false;
  const Vec3d glo = grid_lo_;
  const Vec3d ghi = grid_lo_ + Vec3d{double(nx_), double(ny_), double(nz_)} * cell_;
  double t0, t1;
  if (!ray_box(o, d, glo, ghi, &t0, &t1)) return false;
  const double ta = std::max(t0, tmin), tb = std::min(t1, tmax);
  if (!(ta <= tb)) return false;
  // State at ta: outside when the ray enters the grid (D = 0 there); otherwise that of
  // the first cell (-1: not known yet).
  int state = ta == tmin ? -1 : 0;

  const Vec3d p = o + d * ta;
  int64_t idx[3], n[3] = {nx_, ny_, nz_}, step[3];
  double tnext[3];
  for (int ax = 0; ax < 3; ++ax) {
    idx[ax] = std::clamp<int64_t>(int64_t(std::floor((p[ax] - glo[ax]) / cell_)), 0, n[ax] - 1);
    step[ax] = d[ax] > 0 ? 1 : (d[ax] < 0 ? -1 : 0);
  }
  auto next_boundary = [&](int ax) {
    if (step[ax] == 0) return HUGE_VAL;
    const double plane = glo[ax] + double(idx[ax] + (step[ax] > 0 ? 1 : 0)) * cell_;
    return (plane - o[ax]) / d[ax];
  };
  for (int ax = 0; ax < 3; ++ax) tnext[ax] = next_boundary(ax);
  double tcur = ta;
  for (;;) {
    const int ax = tnext[0] <= tnext[1] ? (tnext[0] <= tnext[2] ? 0 : 2) : (tnext[1] <= tnext[2] ? 1 : 2);
    const double texit = std::max(tcur, std::min(tnext[ax], tb));
    const int64_t cell = cell_index(idx[0], idx[1], idx[2]);
    const uint8_t st = state_[size_t(cell)];
    if (st == kMayCross) {
      if (search_cell(cell, o, d, tcur, texit, &state, t_hit)) {
        if (!(*t_hit > tmin)) *t_hit = std::nextafter(tmin, HUGE_VAL);
        return *t_hit < tmax;
      }
    } else {
      const int cin = st == kInside ? 1 : 0;
      if (state >= 0 && cin != state) {  // D = I on the boundary with the previous cell
        *t_hit = tcur;
        return *t_hit > tmin && *t_hit < tmax;
      }
      state = cin;
    }
    if (texit >= tb) return false;
    idx[ax] += step[ax];
    if (idx[ax] < 0 || idx[ax] >= n[ax]) return false;
    tnext[ax] = next_boundary(ax);
    tcur = texit;
  }
}

}  // namespace ocular
