#include "common/traj/pbc_unwrap.h"

#include <cmath>
#include <string>

#include "common/base/error.h"
#include "common/chem/bonds.h"
#include "common/chem/element_data.h"

namespace ocular {

namespace {

constexpr uint32_t kMaxPairAtoms = 4096;  // atoms of two residues paired for bonds (O(k^2))

void check_box(const UnitCell& box) {
  if (!(std::fabs(box.a.x) > 1e-6 && std::fabs(box.b.y) > 1e-6 && std::fabs(box.c.z) > 1e-6) ||
      !is_finite(box.a) || !is_finite(box.b) || !is_finite(box.c))
    throw InputError("periodic unwrapping: the box is degenerate or missing (a.x, b.y, c.z must be non-zero)");
}

}  // namespace

Vec3d minimum_image(const Vec3d& d0, const UnitCell& box) {
  Vec3d d = d0;
  d -= box.c * std::round(d.z / box.c.z);
  d -= box.b * std::round(d.y / box.b.y);
  d -= box.a * std::round(d.x / box.a.x);
  return d;
}

PbcUnwrapper::PbcUnwrapper(const Structure& s, const UnitCell& box, const std::vector<Vec3d>& positions) {
  check_box(box);
  const size_t n = s.atom_count();
  if (positions.size() != n) throw InputError("periodic unwrapping: the frame's atom count is not the topology's");
  // Bonds within each residue and to the next residue of the same chain, minimum image.
  std::vector<std::vector<uint32_t>> adj(n);
  auto cov = [&](uint32_t i) { return double(element_info(s.element[i]).covalent_radius_A); };
  auto is_h = [&](uint32_t i) { return (s.flags[i] & ATOM_HYDROGEN) != 0; };
  for (size_t r = 0; r < s.residues.size(); ++r) {
    const Residue& res = s.residues[r];
    const bool next_same_chain = r + 1 < s.residues.size() && s.residues[r + 1].chain == res.chain;
    const uint32_t end_i = res.first_atom + res.atom_count;
    const uint32_t end_j = next_same_chain ? s.residues[r + 1].first_atom + s.residues[r + 1].atom_count : end_i;
    if (end_j - res.first_atom > kMaxPairAtoms)
      throw InputError("periodic unwrapping: residue " + res.name + " " + std::to_string(res.seq_num) + " and the next have " +
                       std::to_string(end_j - res.first_atom) + " atoms (at most " + std::to_string(kMaxPairAtoms) +
                       " are paired for bonds)");
    for (uint32_t i = res.first_atom; i < end_i; ++i)
      for (uint32_t j = i + 1; j < end_j; ++j) {
        if (is_h(i) && is_h(j)) continue;
        const double lim = cov(i) + cov(j) + double(kBondToleranceA);
        const double d = length(minimum_image(positions[j] - positions[i], box));
        if (d > double(kMinBondDistanceA) && d < lim) {
          adj[i].push_back(j);
          adj[j].push_back(i);
          ++bond_count_;
        }
      }
  }
  // Breadth-first walks: the order in which atoms are placed and who places each.
  parent_.assign(n, UINT32_MAX);
  order_.reserve(n);
  for (uint32_t root = 0; root < n; ++root) {
    if (parent_[root] != UINT32_MAX) continue;
    molecule_start_.push_back(uint32_t(order_.size()));
    parent_[root] = root;
    order_.push_back(root);
    for (size_t q = order_.size() - 1; q < order_.size(); ++q)
      for (uint32_t j : adj[order_[q]])
        if (parent_[j] == UINT32_MAX) {
          parent_[j] = order_[q];
          order_.push_back(j);
        }
  }
}

void PbcUnwrapper::unwrap(const UnitCell& box, std::vector<Vec3d>* p) const {
  check_box(box);
  if (p->size() != parent_.size()) throw InputError("periodic unwrapping: the frame's atom count is not the topology's");
  for (uint32_t i : order_) {
    const uint32_t from = parent_[i];
    if (from == i) continue;
    (*p)[i] = (*p)[from] + minimum_image((*p)[i] - (*p)[from], box);
  }
}

}  // namespace ocular
