// Bond detection: real proteins against bonds derived independently from residue
// templates, grid against brute force, special rules and degenerate inputs.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "common/chem/bonds.h"
#include "common/chem/element_data.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

std::string structure_path(const std::string& file) {
  return test::scenes_dir() + "/structures/" + file;
}

// Heavy-atom bonds of the 20 standard amino acids (side chains; the backbone
// N-CA, CA-C, C-O and C-OXT are common to all), written out from the standard topology.
const std::map<std::string, std::vector<std::pair<const char*, const char*>>>& side_chains() {
  static const std::map<std::string, std::vector<std::pair<const char*, const char*>>> t = {
      {"GLY", {}},
      {"ALA", {{"CA", "CB"}}},
      {"SER", {{"CA", "CB"}, {"CB", "OG"}}},
      {"CYS", {{"CA", "CB"}, {"CB", "SG"}}},
      {"VAL", {{"CA", "CB"}, {"CB", "CG1"}, {"CB", "CG2"}}},
      {"THR", {{"CA", "CB"}, {"CB", "OG1"}, {"CB", "CG2"}}},
      {"ILE", {{"CA", "CB"}, {"CB", "CG1"}, {"CB", "CG2"}, {"CG1", "CD1"}}},
      {"LEU", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD1"}, {"CG", "CD2"}}},
      {"MET", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "SD"}, {"SD", "CE"}}},
      {"PRO", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD"}, {"CD", "N"}}},
      {"ASP", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "OD1"}, {"CG", "OD2"}}},
      {"ASN", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "OD1"}, {"CG", "ND2"}}},
      {"GLU", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD"}, {"CD", "OE1"}, {"CD", "OE2"}}},
      {"GLN", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD"}, {"CD", "OE1"}, {"CD", "NE2"}}},
      {"LYS", {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD"}, {"CD", "CE"}, {"CE", "NZ"}}},
      {"ARG",
       {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD"}, {"CD", "NE"}, {"NE", "CZ"}, {"CZ", "NH1"},
        {"CZ", "NH2"}}},
      {"HIS",
       {{"CA", "CB"}, {"CB", "CG"}, {"CG", "ND1"}, {"CG", "CD2"}, {"ND1", "CE1"},
        {"CD2", "NE2"}, {"CE1", "NE2"}}},
      {"PHE",
       {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD1"}, {"CG", "CD2"}, {"CD1", "CE1"},
        {"CD2", "CE2"}, {"CE1", "CZ"}, {"CE2", "CZ"}}},
      {"TYR",
       {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD1"}, {"CG", "CD2"}, {"CD1", "CE1"},
        {"CD2", "CE2"}, {"CE1", "CZ"}, {"CE2", "CZ"}, {"CZ", "OH"}}},
      {"TRP",
       {{"CA", "CB"}, {"CB", "CG"}, {"CG", "CD1"}, {"CG", "CD2"}, {"CD1", "NE1"},
        {"NE1", "CE2"}, {"CD2", "CE2"}, {"CE2", "CZ2"}, {"CZ2", "CH2"}, {"CH2", "CZ3"},
        {"CZ3", "CE3"}, {"CE3", "CD2"}}},
  };
  return t;
}

using BondSet = std::set<std::pair<uint32_t, uint32_t>>;

void add(BondSet& set, uint32_t a, uint32_t b) { set.insert({std::min(a, b), std::max(a, b)}); }

// Template bonds of every standard residue restricted to the atoms present, peptide
// bonds C(i)-N(i+1) between consecutive protein residues of a chain, and the given
// disulfides (pairs of residue numbers, SG-SG).
BondSet template_bonds(const Structure& s, const std::vector<std::pair<int, int>>& disulfides) {
  BondSet out;
  auto atom = [&](const Residue& r, const std::string& name) -> int {
    for (uint32_t i = r.first_atom; i < r.first_atom + r.atom_count; ++i)
      if (s.atom_name[i] == name) return int(i);
    return -1;
  };
  const std::vector<std::pair<const char*, const char*>> backbone = {
      {"N", "CA"}, {"CA", "C"}, {"C", "O"}, {"C", "OXT"}};
  for (size_t ri = 0; ri < s.residues.size(); ++ri) {
    const Residue& r = s.residues[ri];
    auto it = side_chains().find(r.name);
    if (it == side_chains().end()) continue;
    std::vector<std::pair<const char*, const char*>> pairs = backbone;
    pairs.insert(pairs.end(), it->second.begin(), it->second.end());
    for (const auto& p : pairs) {
      int a = atom(r, p.first), b = atom(r, p.second);
      if (a >= 0 && b >= 0) add(out, uint32_t(a), uint32_t(b));
    }
    if (ri + 1 < s.residues.size() && s.residues[ri + 1].chain == r.chain &&
        side_chains().count(s.residues[ri + 1].name)) {
      int c = atom(r, "C"), n = atom(s.residues[ri + 1], "N");
      if (c >= 0 && n >= 0) add(out, uint32_t(c), uint32_t(n));
    }
  }
  for (const auto& ss : disulfides) {
    int a = -1, b = -1;
    for (const Residue& r : s.residues) {
      if (r.name != "CYS") continue;
      if (r.seq_num == ss.first) a = atom(r, "SG");
      if (r.seq_num == ss.second) b = atom(r, "SG");
    }
    EXPECT_GE(a, 0);
    EXPECT_GE(b, 0);
    if (a >= 0 && b >= 0) add(out, uint32_t(a), uint32_t(b));
  }
  return out;
}

std::string describe(const Structure& s, std::pair<uint32_t, uint32_t> b) {
  auto one = [&](uint32_t i) {
    const Residue& r = s.residues[s.residue[i]];
    return r.name + std::to_string(r.seq_num) + ":" + s.atom_name[i];
  };
  return one(b.first) + "-" + one(b.second);
}

void expect_same_bonds(const Structure& s, const BondSet& expected, const BondSet& got) {
  for (const auto& b : expected)
    if (!got.count(b)) ADD_FAILURE() << "missing bond " << describe(s, b);
  for (const auto& b : got)
    if (!expected.count(b)) ADD_FAILURE() << "extra bond " << describe(s, b);
}

void expect_sorted_unique(const std::vector<Bond>& bonds) {
  for (size_t i = 0; i < bonds.size(); ++i) {
    EXPECT_LT(bonds[i][0], bonds[i][1]);
    if (i) {
      EXPECT_LT(bonds[i - 1], bonds[i]);
    }
  }
}

// A structure with positions and elements only (other arrays filled neutrally).
Structure cloud(const std::vector<Vec3d>& pos, const std::vector<uint8_t>& elem) {
  Structure s;
  s.position = pos;
  s.element = elem;
  const size_t n = pos.size();
  s.flags.assign(n, 0);
  s.residue.assign(n, 0);
  s.altloc.assign(n, ' ');
  for (size_t i = 0; i < n; ++i)
    if (elem[i] == 1) s.flags[i] |= ATOM_HYDROGEN;
  return s;
}

// Reference: the same rules, all pairs.
std::vector<Bond> brute_force(const Structure& s) {
  std::vector<Bond> out;
  const size_t n = s.atom_count();
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = i + 1; j < n; ++j) {
      double d = length(s.position[i] - s.position[j]);
      int zi = s.element[i], zj = s.element[j];
      if (zi == 1 && zj == 1) continue;
      if ((s.flags[i] | s.flags[j]) & ATOM_WATER) {
        if (s.residue[i] != s.residue[j]) continue;
        if (!((zi == 8 && zj == 1) || (zi == 1 && zj == 8))) continue;
      }
      if (s.altloc[i] != ' ' && s.altloc[j] != ' ' && s.altloc[i] != s.altloc[j]) continue;
      double cut = double(element_info(zi).covalent_radius_A) + element_info(zj).covalent_radius_A +
                   kBondToleranceA;
      if (d > kMinBondDistanceA && d < cut) out.push_back(Bond{i, j});
    }
  return out;
}

}  // namespace

// 1CRN (46 residues, no hydrogens, waters or ligands): every detected bond must be a
// template bond and vice versa; disulfides 3-40, 4-32, 16-26 (SSBOND records).
TEST(Bonds, CrambinMatchesResidueTemplates) {
  Structure s = load_structure(structure_path("1crn.pdb"));
  std::vector<Bond> bonds = detect_bonds(s);
  expect_sorted_unique(bonds);
  BondSet expected = template_bonds(s, {{3, 40}, {4, 32}, {16, 26}});
  BondSet got;
  for (const Bond& b : bonds) got.insert({b[0], b[1]});
  expect_same_bonds(s, expected, got);
  EXPECT_EQ(bonds.size(), expected.size());
  std::printf("1CRN: %zu bonds (template-derived %zu)\n", bonds.size(), expected.size());
  size_t ss = 0;
  for (const Bond& b : bonds) ss += s.element[b[0]] == 16 && s.element[b[1]] == 16;
  EXPECT_EQ(ss, 3u);
}

// 1UBQ: the bonds among protein atoms must equal the template bonds (no disulfides);
// the 58 waters (oxygen only) get no bonds at all.
TEST(Bonds, UbiquitinProteinPartMatchesResidueTemplates) {
  Structure s = load_structure(structure_path("1ubq.pdb"));
  std::vector<Bond> bonds = detect_bonds(s);
  expect_sorted_unique(bonds);
  BondSet got;
  for (const Bond& b : bonds) {
    bool pa = s.flags[b[0]] & ATOM_PROTEIN, pb = s.flags[b[1]] & ATOM_PROTEIN;
    EXPECT_TRUE(pa && pb) << "bond to a water: " << describe(s, {b[0], b[1]});
    got.insert({b[0], b[1]});
  }
  BondSet expected = template_bonds(s, {});
  expect_same_bonds(s, expected, got);
  EXPECT_EQ(got.size(), expected.size());
  std::printf("1UBQ: %zu protein bonds (template-derived %zu)\n", got.size(), expected.size());
}

TEST(Bonds, GridAgreesWithBruteForce) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 18.0);
  const uint8_t elements[] = {1, 6, 6, 6, 7, 8, 16, 26, 0};
  std::vector<Vec3d> pos;
  std::vector<uint8_t> elem;
  for (int i = 0; i < 3000; ++i) {
    pos.push_back({u(rng), u(rng), u(rng)});
    elem.push_back(elements[rng() % 9]);
  }
  // Some coincident and near-coincident atoms, and atoms far away (hash collisions).
  for (int i = 0; i < 20; ++i) {
    pos.push_back(pos[size_t(i)]);
    elem.push_back(6);
    pos.push_back(pos[size_t(i)] + Vec3d{0.3, 0, 0});
    elem.push_back(8);
    pos.push_back({1e6 + u(rng), -1e6, 5e5 + u(rng) * 0.1});
    elem.push_back(6);
  }
  Structure s = cloud(pos, elem);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (i % 17 == 0) s.flags[i] |= ATOM_WATER;
    s.residue[i] = uint32_t(i / 3);
    if (i % 11 == 0) s.altloc[i] = 'A';
    if (i % 13 == 0) s.altloc[i] = 'B';
  }
  std::vector<Bond> grid = detect_bonds(s);
  std::vector<Bond> ref = brute_force(s);
  EXPECT_GT(ref.size(), 1000u);
  EXPECT_EQ(grid, ref);
}

TEST(Bonds, Rules) {
  // H2 (0.74 A): no H-H bond. C-H 1.09: bond. Two atoms 0.3 A apart: coincident, no bond.
  Structure s = cloud({{0, 0, 0}, {0.74, 0, 0}, {10, 0, 0}, {11.09, 0, 0}, {20, 0, 0}, {20.3, 0, 0}},
                      {1, 1, 6, 1, 6, 6});
  EXPECT_EQ(detect_bonds(s), (std::vector<Bond>{{2, 3}}));

  // Water O with two H (residue 1), a protein N 1.0 A from a water H (residue 0) and a
  // second water's H near the first O (residue 2): only the intra-water O-H bonds.
  Structure w = cloud({{0, 0, 0}, {0.96, 0, 0}, {-0.24, 0.93, 0}, {1.96, 0, 0}, {0, -1.0, 0}},
                      {8, 1, 1, 7, 1});
  w.residue = {1, 1, 1, 0, 2};
  w.flags = {ATOM_WATER, ATOM_WATER, ATOM_WATER, ATOM_PROTEIN, ATOM_WATER};
  EXPECT_EQ(detect_bonds(w), (std::vector<Bond>{{0, 1}, {0, 2}}));

  // Different altlocs never bond; blank + altloc do.
  Structure a = cloud({{0, 0, 0}, {1.5, 0, 0}, {0.75, 1.2, 0}}, {6, 6, 6});
  a.altloc = {'A', 'B', ' '};
  EXPECT_EQ(detect_bonds(a), (std::vector<Bond>{{0, 2}, {1, 2}}));

  // Cut-off: C-C bonded below 0.76 + 0.76 + 0.45 = 1.97 A, not above.
  EXPECT_EQ(detect_bonds(cloud({{0, 0, 0}, {1.96, 0, 0}}, {6, 6})).size(), 1u);
  EXPECT_EQ(detect_bonds(cloud({{0, 0, 0}, {1.98, 0, 0}}, {6, 6})).size(), 0u);
  // Non-finite positions get no bonds and do not disturb the others.
  Structure nf = cloud({{0, 0, 0}, {NAN, 0, 0}, {1.5, 0, 0}}, {6, 6, 6});
  EXPECT_EQ(detect_bonds(nf), (std::vector<Bond>{{0, 2}}));
}

TEST(Bonds, DegenerateInputs) {
  EXPECT_TRUE(detect_bonds(Structure{}).empty());
  EXPECT_TRUE(detect_bonds(cloud({{1, 2, 3}}, {6})).empty());

  auto t0 = std::chrono::steady_clock::now();
  Structure same = cloud(std::vector<Vec3d>(10000, Vec3d{5, 5, 5}), std::vector<uint8_t>(10000, 6));
  EXPECT_TRUE(detect_bonds(same).empty());
  // 10,000 coincident atoms plus one neighbour 1.5 A away: bonded to each of them.
  same.position.push_back({6.5, 5, 5});
  same.element.push_back(6);
  same.flags.push_back(0);
  same.residue.push_back(0);
  same.altloc.push_back(' ');
  std::vector<Bond> fan = detect_bonds(same);
  ASSERT_EQ(fan.size(), 10000u);
  EXPECT_EQ(fan.front(), (Bond{0, 10000}));
  // Atoms spread over an enormous box: the hashed grid needs no memory for empty space.
  Structure far = cloud({{-9e6, -9e6, -9e6}, {9e6, 9e6, 9e6}, {9e6 + 1.5, 9e6, 9e6}}, {6, 6, 6});
  EXPECT_EQ(detect_bonds(far), (std::vector<Bond>{{1, 2}}));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 5.0);
}

// 1,000,000 carbons on a cubic lattice of 1.5 A: bonded along the axes (1.5 A < 1.97 A),
// not along face diagonals (2.12 A): 3 * 99 * 100 * 100 = 2,970,000 bonds.
TEST(Bonds, MillionAtomLattice) {
  const int n = 100;
  std::vector<Vec3d> pos;
  pos.reserve(size_t(n) * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) pos.push_back({1.5 * i, 1.5 * j, 1.5 * k});
  Structure s = cloud(pos, std::vector<uint8_t>(pos.size(), 6));
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Bond> bonds = detect_bonds(s);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(bonds.size(), 2970000u);
  expect_sorted_unique(bonds);
  std::printf("1M-atom lattice: %zu bonds in %.2f s\n", bonds.size(), seconds);
  EXPECT_LT(seconds, 20.0);
}
