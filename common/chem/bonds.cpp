#include "common/chem/bonds.h"

#include "common/base/hash.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/chem/element_data.h"

namespace ocular {
namespace {

uint64_t mix(uint64_t h) { return hash_u64(h); }  // splitmix64 finaliser

struct Cell {
  int64_t x, y, z;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
};

// Bucket of a cell: 4 x 4 x 8 blocks of cells are hashed, and the cells of a block take
// consecutive buckets, so that neighbouring cells mostly share cache lines.
uint64_t hash_cell(const Cell& c) {
  const uint64_t block = mix(mix(mix(uint64_t(c.x >> 2)) ^ uint64_t(c.y >> 2)) ^ uint64_t(c.z >> 3));
  const uint64_t local = (uint64_t(c.x & 3) << 5) | (uint64_t(c.y & 3) << 3) | uint64_t(c.z & 7);
  return (block << 7) | local;
}

int64_t cell_index(double v, double inv_cell) {
  // Clamped so that absurd coordinates cannot overflow; clamped atoms still get exact
  // distance tests, so correctness does not depend on the cell.
  double c = std::floor(v * inv_cell);
  const double lim = 1e15;
  return int64_t(std::max(-lim, std::min(lim, c)));
}

class BondFinder {
 public:
  explicit BondFinder(const Structure& s) : s_(s), n_(s.atom_count()) {}

  std::vector<Bond> run() {
    std::vector<Bond> bonds;
    if (n_ < 2) return bonds;
    cov_.resize(n_);
    float max_cov = 0;
    std::vector<uint32_t> atoms;
    atoms.reserve(n_);
    for (size_t i = 0; i < n_; ++i) {
      cov_[i] = element_info(element(i)).covalent_radius_A;
      if (is_finite(s_.position[i])) {
        atoms.push_back(uint32_t(i));
        max_cov = std::max(max_cov, cov_[i]);
      }
    }
    const size_t m = atoms.size();
    if (m < 2) return bonds;
    const double max_cut = 2.0 * max_cov + kBondToleranceA;
    max_cut2_ = max_cut * max_cut;
    bonds.reserve(m + m / 4);
    const double inv_cell = 1.0 / max_cut;

    // Hash every atom's cell into a table of >= 2m buckets; counting sort by bucket.
    size_t table = 128;
    while (table < 2 * m) table *= 2;
    const uint64_t mask = table - 1;
    cell_.resize(n_);
    std::vector<uint32_t> bucket_of(m);
    std::vector<uint32_t> start(table + 1, 0);
    for (size_t k = 0; k < m; ++k) {
      const Vec3d& p = s_.position[atoms[k]];
      Cell c{cell_index(p.x, inv_cell), cell_index(p.y, inv_cell), cell_index(p.z, inv_cell)};
      cell_[atoms[k]] = c;
      bucket_of[k] = uint32_t(hash_cell(c) & mask);
      ++start[bucket_of[k] + 1];
    }
    for (size_t b = 0; b < table; ++b) start[b + 1] += start[b];
    order_.assign(m, 0);
    {
      std::vector<uint32_t> fill(start.begin(), start.end() - 1);
      for (size_t k = 0; k < m; ++k) order_[fill[bucket_of[k]]++] = atoms[k];
    }
    // Within a bucket: by cell, then position, so identical positions form runs.
    auto less = [this](uint32_t a, uint32_t b) {
      const Cell &ca = cell_[a], &cb = cell_[b];
      if (ca.x != cb.x) return ca.x < cb.x;
      if (ca.y != cb.y) return ca.y < cb.y;
      if (ca.z != cb.z) return ca.z < cb.z;
      const Vec3d &pa = s_.position[a], &pb = s_.position[b];
      if (pa.x != pb.x) return pa.x < pb.x;
      if (pa.y != pb.y) return pa.y < pb.y;
      if (pa.z != pb.z) return pa.z < pb.z;
      return a < b;
    };
    for (size_t b = 0; b < table; ++b)
      if (start[b + 1] - start[b] > 1) std::sort(&order_[start[b]], &order_[start[b + 1]], less);

    // Runs of atoms at one position; each bucket's runs are contiguous.
    bucket_run_.assign(table + 1, 0);
    run_begin_.reserve(m + 1);
    run_cell_.reserve(m);
    run_pos_.reserve(m);
    for (size_t b = 0; b < table; ++b) {
      bucket_run_[b] = uint32_t(run_begin_.size());
      for (uint32_t k = start[b]; k < start[b + 1]; ++k) {
        const uint32_t a = order_[k];
        if (k == start[b] || !(s_.position[a] == run_pos_.back()) || !(cell_[a] == run_cell_.back())) {
          run_begin_.push_back(k);
          run_cell_.push_back(cell_[a]);
          run_pos_.push_back(s_.position[a]);
        }
      }
    }
    bucket_run_[table] = uint32_t(run_begin_.size());
    run_begin_.push_back(uint32_t(m));

    // Each pair of cells once: the cell itself and its 13 "forward" neighbours. Runs
    // are visited in the order of their lowest atom index, which follows the file and
    // so keeps the hash-table accesses of consecutive runs close together.
    std::vector<uint32_t> leader(n_, UINT32_MAX);
    for (uint32_t r = 0; r + 1 < run_begin_.size(); ++r) leader[order_[run_begin_[r]]] = r;
    static const int kForward[13][3] = {{0, 0, 1},  {0, 1, -1}, {0, 1, 0},  {0, 1, 1},  {1, -1, -1},
                                        {1, -1, 0}, {1, -1, 1}, {1, 0, -1}, {1, 0, 0},  {1, 0, 1},
                                        {1, 1, -1}, {1, 1, 0},  {1, 1, 1}};
    for (size_t i = 0; i < n_; ++i) {
      const uint32_t r = leader[i];
      if (r == UINT32_MAX) continue;
      const Cell c = run_cell_[r];
      const uint64_t b = hash_cell(c) & mask;
      for (uint32_t r2 = r + 1; r2 < bucket_run_[b + 1] && run_cell_[r2] == c; ++r2)
        pair_runs(r, r2, bonds);
      for (const auto& o : kForward) {
        const Cell c2{c.x + o[0], c.y + o[1], c.z + o[2]};
        const uint64_t b2 = hash_cell(c2) & mask;
        for (uint32_t r2 = bucket_run_[b2]; r2 < bucket_run_[b2 + 1]; ++r2)
          if (run_cell_[r2] == c2) pair_runs(r, r2, bonds);
      }
    }
    std::sort(bonds.begin(), bonds.end());
    return bonds;
  }

 private:
  int element(size_t i) const { return i < s_.element.size() ? s_.element[i] : 0; }
  uint8_t flags(size_t i) const { return i < s_.flags.size() ? s_.flags[i] : 0; }
  uint32_t residue(size_t i) const { return i < s_.residue.size() ? s_.residue[i] : 0; }
  char altloc(size_t i) const { return i < s_.altloc.size() ? s_.altloc[i] : ' '; }

  void pair_runs(uint32_t r1, uint32_t r2, std::vector<Bond>& out) const {
    const double d2 = length2(run_pos_[r1] - run_pos_[r2]);
    const double min2 = double(kMinBondDistanceA) * kMinBondDistanceA;
    if (d2 <= min2 || d2 >= max_cut2_) return;
    for (uint32_t k1 = run_begin_[r1]; k1 < run_begin_[r1 + 1]; ++k1)
      for (uint32_t k2 = run_begin_[r2]; k2 < run_begin_[r2 + 1]; ++k2) {
        const uint32_t a = std::min(order_[k1], order_[k2]), b = std::max(order_[k1], order_[k2]);
        if (bonded(a, b, d2)) out.push_back(Bond{a, b});
      }
  }

  bool bonded(uint32_t a, uint32_t b, double d2) const {
    const int za = element(a), zb = element(b);
    if (za == 1 && zb == 1) return false;
    if ((flags(a) | flags(b)) & ATOM_WATER) {
      if (residue(a) != residue(b)) return false;
      if (!((za == 8 && zb == 1) || (za == 1 && zb == 8))) return false;
    }
    const char la = altloc(a), lb = altloc(b);
    if (la != ' ' && lb != ' ' && la != lb) return false;
    const double cut = double(cov_[a]) + cov_[b] + kBondToleranceA;
    return d2 < cut * cut;
  }

  const Structure& s_;
  const size_t n_;
  std::vector<float> cov_;
  std::vector<Cell> cell_;
  std::vector<uint32_t> order_;       // atoms by bucket, cell, position
  std::vector<uint32_t> run_begin_;   // start (in order_) of each run, + sentinel
  std::vector<Cell> run_cell_;        // cell of each run
  std::vector<Vec3d> run_pos_;        // position shared by the atoms of each run
  std::vector<uint32_t> bucket_run_;  // first run of each bucket, + sentinel
  double max_cut2_ = 0;
};

}  // namespace

std::vector<Bond> detect_bonds(const Structure& s) { return BondFinder(s).run(); }

}  // namespace ocular
