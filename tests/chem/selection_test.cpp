// Selection language on 1UBQ (expected counts from awk over the PDB records, see the
// comments) and on 1CWP (RNA), plus syntax errors and their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "common/base/error.h"
#include "common/chem/element_data.h"
#include "common/chem/selection.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

const Structure& ubiquitin() {
  static const Structure s = load_structure(test::scenes_dir() + "/structures/1ubq.pdb");
  return s;
}

size_t count(const Structure& s, const std::string& expr) {
  std::vector<uint8_t> m = evaluate_selection(s, expr);
  EXPECT_EQ(m.size(), s.atom_count());
  size_t n = 0;
  for (uint8_t v : m) {
    EXPECT_LE(v, 1);
    n += v;
  }
  return n;
}

std::string error_of(const std::string& expr) {
  std::string eval_msg, check_msg;
  try {
    check_selection_syntax(expr);
  } catch (const InputError& e) {
    check_msg = e.what();
  }
  try {
    evaluate_selection(ubiquitin(), expr);
  } catch (const InputError& e) {
    eval_msg = e.what();
  }
  EXPECT_EQ(check_msg, eval_msg);
  return eval_msg;
}

}  // namespace

// 1UBQ: 660 atoms = 602 protein + 58 HOH; 76 residues with complete backbones
// (304 N/CA/C/O ATOM records), 76 CA, 25 GLY atoms, 89 atoms with resSeq 10-20 or 25,
// elements 378 C, 105 N, 176 O, 1 S (awk over columns 13-16, 18-20, 23-26, 77-78).
TEST(Selection, Keywords) {
  const Structure& s = ubiquitin();
  EXPECT_EQ(count(s, "all"), 660u);
  EXPECT_EQ(count(s, "none"), 0u);
  EXPECT_EQ(count(s, "protein"), 602u);
  EXPECT_EQ(count(s, "water"), 58u);
  EXPECT_EQ(count(s, "hetero"), 58u);
  EXPECT_EQ(count(s, "nucleic"), 0u);
  EXPECT_EQ(count(s, "hydrogen"), 0u);
  EXPECT_EQ(count(s, "backbone"), 304u);
  EXPECT_EQ(count(s, "chain A"), 660u);
  EXPECT_EQ(count(s, "chain B"), 0u);
  EXPECT_EQ(count(s, "chain a"), 0u);  // chain names are case-sensitive
  EXPECT_EQ(count(s, "resname GLY"), 25u);
  EXPECT_EQ(count(s, "resname gly HOH"), 25u + 58u);
  EXPECT_EQ(count(s, "resid 10-20 25"), 89u);
  EXPECT_EQ(count(s, "resid 1"), 8u);  // MET 1
  EXPECT_EQ(count(s, "resid -5-0"), 0u);
  EXPECT_EQ(count(s, "index 0-99"), 100u);
  EXPECT_EQ(count(s, "index 0 5 659 700-800"), 3u);
  EXPECT_EQ(count(s, "element C"), 378u);
  EXPECT_EQ(count(s, "element C N O S"), 660u);
  EXPECT_EQ(count(s, "element s"), 1u);
  EXPECT_EQ(count(s, "name CA"), 76u);
  EXPECT_EQ(count(s, "name ca CB"), 76u + 70u);  // awk: 70 CB (6 GLY)
  std::vector<uint8_t> m = evaluate_selection(s, "index 3");
  EXPECT_EQ(std::accumulate(m.begin(), m.begin() + 3, 0), 0);
  EXPECT_EQ(m[3], 1);
}

TEST(Selection, OperatorsAndPrecedence) {
  const Structure& s = ubiquitin();
  EXPECT_EQ(count(s, "not water"), 602u);
  EXPECT_EQ(count(s, "protein and name CA"), 76u);
  EXPECT_EQ(count(s, "water or name CA"), 134u);
  // and binds tighter than or
  EXPECT_EQ(count(s, "water or protein and name CA"), 58u + 76u);
  EXPECT_EQ(count(s, "(water or protein) and name CA"), 76u);
  EXPECT_EQ(count(s, "name CA and protein or water"), 76u + 58u);
  // not binds tighter than and
  EXPECT_EQ(count(s, "not water and name CA"), 76u);
  EXPECT_EQ(count(s, "not (water and name O)"), 660u - 58u);
  EXPECT_EQ(count(s, "not not water"), 58u);
  EXPECT_EQ(count(s, "((( protein )))"), 602u);
  EXPECT_EQ(count(s, "(resid 1)or(resid 2)"), 8u + count(s, "resid 2"));
  EXPECT_EQ(count(s, "PROTEIN AND Name CA"), 76u);
  EXPECT_EQ(count(s, "hetero and not water"), 0u);
  EXPECT_EQ(count(s, "backbone and not name N CA C O"), 0u);
}

// 1CWP: chains A-C protein (3574 atoms), D-F RNA (210 atoms, 10 P).
TEST(Selection, NucleicAndChains) {
  Structure s = load_structure(test::scenes_dir() + "/structures/1cwp.ent");
  EXPECT_EQ(count(s, "nucleic"), 210u);
  EXPECT_EQ(count(s, "chain D E F"), 210u);
  EXPECT_EQ(count(s, "nucleic and element P"), 10u);
  EXPECT_EQ(count(s, "chain A B C and not protein"), 0u);
  EXPECT_EQ(count(s, "backbone"), count(s, "protein and name N CA C O"));
}

TEST(Selection, EmptyStructure) {
  Structure empty;
  EXPECT_TRUE(evaluate_selection(empty, "all").empty());
  EXPECT_TRUE(evaluate_selection(empty, "not chain A or index 0-5").empty());
}

TEST(Selection, SyntaxErrors) {
  EXPECT_EQ(error_of("chain A and"), "selection \"chain A and\" : expected a term after 'and' at column 12");
  EXPECT_EQ(error_of(""), "selection \"\" : empty expression at column 1");
  EXPECT_EQ(error_of("   "), "selection \"   \" : empty expression at column 4");
  EXPECT_EQ(error_of("proteins"), "selection \"proteins\" : unknown keyword 'proteins' at column 1");
  EXPECT_EQ(error_of("protein water"),
            "selection \"protein water\" : expected 'and', 'or' or the end of the expression, found "
            "'water' at column 9");
  EXPECT_EQ(error_of("(protein or water"),
            "selection \"(protein or water\" : expected ')' to close the '(' of column 1, found 'end "
            "of expression' at column 18");
  EXPECT_EQ(error_of("protein)"), "selection \"protein)\" : unexpected ')' at column 8");
  EXPECT_EQ(error_of("()"), "selection \"()\" : expected a term after '(', found ')' at column 2");
  EXPECT_EQ(error_of("not"), "selection \"not\" : expected a term after 'not' at column 4");
  EXPECT_EQ(error_of("and water"), "selection \"and water\" : expected a term, found 'and' at column 1");
  EXPECT_EQ(error_of("water or or protein"),
            "selection \"water or or protein\" : expected a term after 'or', found 'or' at column 10");
  EXPECT_EQ(error_of("chain"), "selection \"chain\" : expected chain names after 'chain' at column 6");
  EXPECT_EQ(error_of("resname and protein"),
            "selection \"resname and protein\" : expected residue names after 'resname' at column 9");
  EXPECT_EQ(error_of("name"), "selection \"name\" : expected atom names after 'name' at column 5");
  EXPECT_EQ(error_of("resid 1-x"),
            "selection \"resid 1-x\" : malformed residue number or range '1-x' at column 7");
  EXPECT_EQ(error_of("resid 20-10"),
            "selection \"resid 20-10\" : empty range '20-10' (the end is below the start) at column 7");
  EXPECT_EQ(error_of("index -1"), "selection \"index -1\" : malformed atom index or range '-1' at column 7");
  EXPECT_EQ(error_of("index"), "selection \"index\" : expected atom indices or ranges after 'index' at column 6");
  EXPECT_EQ(error_of("element C Qq"), "selection \"element C Qq\" : unknown element 'Qq' at column 11");
  EXPECT_EQ(error_of("element"), "selection \"element\" : expected element symbols after 'element' at column 8");
  EXPECT_EQ(error_of("resid"),
            "selection \"resid\" : expected residue numbers or ranges after 'resid' at column 6");
  std::string deep(600, '(');
  EXPECT_NE(error_of(deep + "all" + std::string(600, ')')).find("nested too deeply"), std::string::npos);
}

TEST(Selection, ValidSyntaxPasses) {
  for (const char* e : {"all", "not hydrogen", "chain A B and (resid 1-10 or resname ALA)",
                        "element Fe or name C1'", "resid -3--1 5", "index 0", "backbone or nucleic"})
    EXPECT_NO_THROW(check_selection_syntax(e)) << e;
}

// ------------------------------------------------------------------------------------
// The extended language (docs/selection-language.md) on a hand-built structure whose
// counts follow from its construction, see mini() below.

namespace {

struct Builder {
  Structure s;
  void chain(const std::string& name) {
    Chain c;
    c.name = name;
    c.first_residue = uint32_t(s.residues.size());
    s.chains.push_back(c);
  }
  void residue(const std::string& name, int seq, uint8_t flags) {
    Residue r;
    r.name = name;
    r.seq_num = seq;
    r.chain = int(s.chains.size()) - 1;
    r.first_atom = uint32_t(s.atom_count());
    s.residues.push_back(r);
    s.chains.back().residue_count++;
    flags_ = flags;
  }
  // Atom k lies at (k, 0, 0); B = k; occupancy 1 (0.3 for atom 7); serial k + 1;
  // radius 1.1 for hydrogens, 1.5 otherwise.
  void atom(const std::string& name, const std::string& elem) {
    const size_t k = s.atom_count();
    const int z = element_from_symbol(elem);
    s.position.push_back(Vec3d{double(k), 0.0, 0.0});
    s.element.push_back(uint8_t(z));
    s.vdw_radius_A.push_back(z == 1 ? 1.1f : 1.5f);
    s.b_factor.push_back(float(k));
    s.occupancy.push_back(k == 7 ? 0.3f : 1.0f);
    s.residue.push_back(uint32_t(s.residues.size() - 1));
    s.flags.push_back(uint8_t(flags_ | (z == 1 ? ATOM_HYDROGEN : 0)));
    s.atom_name.push_back(name);
    s.altloc.push_back(' ');
    s.serial.push_back(int(k) + 1);
    s.residues.back().atom_count++;
  }
  uint8_t flags_ = 0;
};

// 140 atoms:
//   chain A: ALA 8..22, each N CA C O CB H HA (7 atoms, indices 0-104)
//   chain B: GLY 10, 11 (N CA C O H HA2 HA3), GLY 12 (the same + OXT) (105-126),
//            HOH 100 (O H1 H2; 127-129), NA 101 (130), CL 102 (131),
//            LIG 103 (C1' C2 N3; 132-134), UNX 104 (one carbon C; 135)
//   chain C: nucleotides A -2 and G 1, each P C1' (136-139)
const Structure& mini() {
  static const Structure s = [] {
    Builder b;
    b.chain("A");
    for (int r = 8; r <= 22; ++r) {
      b.residue("ALA", r, ATOM_PROTEIN);
      for (const char* n : {"N", "CA", "C", "O", "CB"}) b.atom(n, std::string(1, n[0]));
      b.atom("H", "H");
      b.atom("HA", "H");
    }
    b.chain("B");
    for (int r = 10; r <= 12; ++r) {
      b.residue("GLY", r, ATOM_PROTEIN);
      for (const char* n : {"N", "CA", "C", "O"}) b.atom(n, std::string(1, n[0]));
      for (const char* n : {"H", "HA2", "HA3"}) b.atom(n, "H");
      if (r == 12) b.atom("OXT", "O");
    }
    b.residue("HOH", 100, ATOM_HETERO | ATOM_WATER);
    b.atom("O", "O");
    b.atom("H1", "H");
    b.atom("H2", "H");
    b.residue("NA", 101, ATOM_HETERO);
    b.atom("NA", "Na");
    b.residue("CL", 102, ATOM_HETERO);
    b.atom("CL", "Cl");
    b.residue("LIG", 103, ATOM_HETERO);
    b.atom("C1'", "C");
    b.atom("C2", "C");
    b.atom("N3", "N");
    b.residue("UNX", 104, ATOM_HETERO);
    b.atom("C", "C");
    b.chain("C");
    b.residue("A", -2, ATOM_NUCLEIC);
    b.atom("P", "P");
    b.atom("C1'", "C");
    b.residue("G", 1, ATOM_NUCLEIC);
    b.atom("P", "P");
    b.atom("C1'", "C");
    return b.s;
  }();
  return s;
}

std::string msg(const std::string& expr, const std::string& text) {
  return "selection \"" + expr + "\" : " + text;
}

}  // namespace

TEST(SelectionExtended, MiniStructureIsAsDescribed) {
  const Structure& s = mini();
  ASSERT_EQ(s.atom_count(), 140u);
  EXPECT_EQ(s.atom_name[130], "NA");
  EXPECT_EQ(s.atom_name[136], "P");
  EXPECT_EQ(count(s, "protein"), 127u);
  EXPECT_EQ(count(s, "hetero"), 9u);
  EXPECT_EQ(count(s, "nucleic"), 4u);
  EXPECT_EQ(count(s, "water"), 3u);
  EXPECT_EQ(count(s, "hydrogen"), 41u);
  EXPECT_EQ(count(s, "backbone"), 72u);
}

// Issue 14: PyMOL spelling used to be swallowed as chain names (all atoms of chain A).
TEST(SelectionExtended, PymolSpellingRegression) {
  const Structure& s = mini();
  EXPECT_EQ(count(s, "chain A & resi 10-20"), 77u);  // 11 residues x 7 atoms
  EXPECT_EQ(count(s, "CHAIN A & RESI 10-20"), 77u);
  EXPECT_EQ(count(s, "chain A and resid 10 to 20"), 77u);
  EXPECT_EQ(count(s, "chain A&resi 10-20"), 77u);
  EXPECT_EQ(count(s, "resid 10-20"), 77u + 22u);
  EXPECT_EQ(count(s, "chain B | resn ALA"), 31u + 105u);
  EXPECT_EQ(count(s, "!water"), 137u);
  EXPECT_EQ(count(s, "! water"), 137u);
  EXPECT_EQ(count(s, "protein & !backbone"), 55u);
  EXPECT_EQ(count(s, "protein and not backbone"), 55u);
  EXPECT_EQ(count(s, "chain A or chain C"), 109u);
  // x, y, z are chain names in a list (PDB files use chains X, Y, Z), fields before a comparison.
  EXPECT_EQ(count(s, "chain X Y Z"), 0u);
  EXPECT_EQ(count(s, "chain A X"), count(s, "chain A"));
  EXPECT_EQ(count(s, "chain A and x > -1e9"), count(s, "chain A"));
  std::vector<uint8_t> m = evaluate_selection(s, "chain A & resi 10-20");
  for (size_t i = 0; i < s.atom_count(); ++i) {
    const Residue& r = s.residues[s.residue[i]];
    EXPECT_EQ(m[i], s.chains[size_t(r.chain)].name == "A" && r.seq_num >= 10 && r.seq_num <= 20) << i;
  }
}

TEST(SelectionExtended, Macros) {
  const Structure& s = mini();
  EXPECT_EQ(count(s, "ions"), 2u);
  EXPECT_EQ(count(s, "ions and element Na Cl"), 2u);
  EXPECT_EQ(count(s, "ligand"), 4u);  // LIG and the lone carbon UNX (not an ion element)
  EXPECT_EQ(count(s, "ligand and resname UNX"), 1u);
  EXPECT_EQ(count(s, "hetero and not water and not ions and not ligand"), 0u);
  EXPECT_EQ(count(s, "sidechain"), 15u);  // the CBs: H, HA, HA2, HA3 and OXT are not side chain
  EXPECT_EQ(count(s, "sidechain and resname GLY"), 0u);
  EXPECT_EQ(count(s, "protein and not backbone and not sidechain"), 40u);  // 39 H + OXT
  EXPECT_EQ(count(s, "backbone and name OXT"), 0u);
}

TEST(SelectionExtended, RangesAndNegativeResids) {
  const Structure& s = mini();
  EXPECT_EQ(count(s, "resid -3 to 5"), 4u);
  EXPECT_EQ(count(s, "resid -5--2"), 2u);
  EXPECT_EQ(count(s, "resid -2"), 2u);
  EXPECT_EQ(count(s, "resid -2 to -2"), 2u);
  EXPECT_EQ(count(s, "resid 8 to 9 100 to 101"), 14u + 4u);
  EXPECT_EQ(count(s, "resid 22 12 to 12 1"), 7u + 7u + 8u + 2u);  // ALA 22, ALA 12, GLY 12, G 1
  EXPECT_EQ(count(s, "index 5 to 9"), 5u);
  EXPECT_EQ(count(s, "index 0 to 2 139"), 4u);
  EXPECT_EQ(count(s, "serial 1 to 3"), 3u);
  EXPECT_EQ(count(s, "serial 140 141"), 1u);
}

TEST(SelectionExtended, Wildcards) {
  const Structure& s = mini();
  // C, CA, CB of 15 ALA; C, CA of 3 GLY; C1' and C2 of LIG; C of UNX; CL; 2 C1'
  EXPECT_EQ(count(s, "name C*"), 45u + 6u + 2u + 1u + 1u + 2u);
  EXPECT_EQ(count(s, "name c*"), 57u);
  EXPECT_EQ(count(s, "name C*'"), 3u);
  // second letter A: CA (18), HA (15), HA2 HA3 (6), NA (1)
  EXPECT_EQ(count(s, "name ?A*"), 40u);
  EXPECT_EQ(count(s, "name ?A"), 34u);
  EXPECT_EQ(count(s, "name ??"), count(s, "name CA CB HA H1 H2 NA CL C2 N3"));
  EXPECT_EQ(count(s, "name *"), 140u);
  EXPECT_EQ(count(s, "name \"C*\""), 0u);  // quoted: literal
  EXPECT_EQ(count(s, "name \"C1'\""), 3u);
  EXPECT_EQ(count(s, "name C1'"), 3u);
  EXPECT_EQ(count(s, "resname H*"), 3u);
  EXPECT_EQ(count(s, "resname ?ly"), 22u);
  EXPECT_EQ(count(s, "resname *"), 140u);
  EXPECT_EQ(count(s, "chain ?"), 140u);
  EXPECT_EQ(count(s, "chain *"), 140u);
  EXPECT_EQ(count(s, "chain \"*\""), 0u);
  EXPECT_EQ(count(s, "chain \"B\""), 31u);
  EXPECT_EQ(count(s, "element \"C\""), count(s, "element C"));
}

TEST(SelectionExtended, Comparisons) {
  const Structure& s = mini();
  EXPECT_EQ(count(s, "beta > 50"), 89u);
  EXPECT_EQ(count(s, "beta>50"), 89u);
  EXPECT_EQ(count(s, "beta >= 50"), 90u);
  EXPECT_EQ(count(s, "beta < 10"), 10u);
  EXPECT_EQ(count(s, "beta <= 10"), 11u);
  EXPECT_EQ(count(s, "beta == 5"), 1u);
  EXPECT_EQ(count(s, "beta = 5"), 1u);
  EXPECT_EQ(count(s, "beta != 5"), 139u);
  EXPECT_EQ(count(s, "beta!=5"), 139u);
  EXPECT_EQ(count(s, "beta > 1e39"), 0u);
  EXPECT_EQ(count(s, "beta < 1e39"), 140u);
  EXPECT_EQ(count(s, "beta > -1.5e+2"), 140u);
  EXPECT_EQ(count(s, "occupancy == 0.3"), 1u);  // compared at float precision
  EXPECT_EQ(count(s, "occupancy < 1"), 1u);
  EXPECT_EQ(count(s, "x <= 2.5"), 3u);
  EXPECT_EQ(count(s, "x < -3"), 0u);
  EXPECT_EQ(count(s, "x>.5"), 139u);
  EXPECT_EQ(count(s, "y == 0 and z == 0"), 140u);
  EXPECT_EQ(count(s, "z > 0"), 0u);
  EXPECT_EQ(count(s, "resid > 100"), 6u);
  EXPECT_EQ(count(s, "resid>=100"), 9u);
  EXPECT_EQ(count(s, "resi < 0"), 2u);
  EXPECT_EQ(count(s, "index < 5"), 5u);
  EXPECT_EQ(count(s, "serial <= 5"), 5u);
  EXPECT_EQ(count(s, "radius > 1.2"), 99u);
  EXPECT_EQ(count(s, "radius == 1.1"), 41u);
  EXPECT_EQ(count(s, "beta>50&water"), 3u);
  EXPECT_EQ(count(s, "beta > 128 & water"), 1u);
  EXPECT_EQ(count(s, "not beta > 50"), 51u);
}

TEST(SelectionExtended, WithinAndSame) {
  const Structure& s = mini();
  EXPECT_EQ(count(s, "within 1 of index 0"), 2u);  // distance exactly 1 counts
  EXPECT_EQ(count(s, "within 0.999 of index 0"), 1u);
  EXPECT_EQ(count(s, "within 0 of index 3"), 1u);
  EXPECT_EQ(count(s, "within 2.5 of index 50"), 5u);
  EXPECT_EQ(count(s, "within 1 of name NA"), 3u);
  EXPECT_EQ(count(s, "within 1 of ions"), 4u);
  EXPECT_EQ(count(s, "within 1e6 of index 0"), 140u);
  EXPECT_EQ(count(s, "within 139 of index 0"), 140u);
  EXPECT_EQ(count(s, "within 138.9 of index 0"), 139u);
  EXPECT_EQ(count(s, "within 5 of none"), 0u);
  // one not-level operand: (within 5 of index 0) and name N
  EXPECT_EQ(count(s, "within 5 of index 0 and name N"), 1u);
  EXPECT_EQ(count(s, "within 5 of (index 0 and name N)"), 6u);
  EXPECT_EQ(count(s, "within 5 of index 0 or index 100"), 7u);
  EXPECT_EQ(count(s, "not within 5 of index 0"), 134u);
  EXPECT_EQ(count(s, "within 1 of within 1 of index 0"), 3u);
  EXPECT_EQ(count(s, "same residue as name CB and resid 8"), 7u);
  EXPECT_EQ(count(s, "same residue as (name CB and resid 8)"), 7u);
  EXPECT_EQ(count(s, "same residue as name OXT"), 8u);
  EXPECT_EQ(count(s, "same residue as index 130 131"), 2u);
  EXPECT_EQ(count(s, "same chain as name OXT"), 31u);
  EXPECT_EQ(count(s, "same chain as resid -2"), 4u);
  EXPECT_EQ(count(s, "not same chain as name P"), 136u);
  EXPECT_EQ(count(s, "same residue as within 1 of name NA"), 5u);  // HOH, NA, CL
  EXPECT_EQ(count(s, "same residue as none"), 0u);
}

// Non-finite coordinates are within nothing (but a selected one stays selected).
TEST(SelectionExtended, WithinNonFinite) {
  Structure s = mini();
  s.position[1].x = std::nan("");
  s.position[2].y = HUGE_VAL;
  EXPECT_EQ(count(s, "within 1.5 of index 0"), 1u);
  EXPECT_EQ(count(s, "within 1e6 of index 0"), 138u);
  EXPECT_EQ(count(s, "within 1 of index 1"), 1u);
  EXPECT_EQ(count(s, "x > 0"), 138u);  // NaN satisfies no comparison
  EXPECT_EQ(count(s, "x != 5"), 138u);
}

namespace {

// O(N^2) reference of "within d of beta > cut".
std::vector<uint8_t> brute_within(const Structure& s, double d, float cut) {
  std::vector<uint8_t> m(s.atom_count(), 0);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (s.b_factor[i] > cut) {
      m[i] = 1;
      continue;
    }
    for (size_t j = 0; j < s.atom_count(); ++j) {
      if (!(s.b_factor[j] > cut)) continue;
      const Vec3d a = s.position[i], b = s.position[j];
      const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
      if (dx * dx + dy * dy + dz * dz <= d * d) {
        m[i] = 1;
        break;
      }
    }
  }
  return m;
}

Structure random_cloud(size_t n, double origin, double size, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Builder b;
  b.chain("A");
  b.residue("UNK", 1, 0);
  for (size_t i = 0; i < n; ++i) b.atom("C", "C");
  for (size_t i = 0; i < n; ++i) {
    if (i > 0 && i % 17 == 0) {
      b.s.position[i] = b.s.position[i - 1];  // duplicates for d = 0
    } else {
      b.s.position[i] = Vec3d{origin + size * u(rng), origin - size * u(rng), origin + size * u(rng)};
    }
    b.s.b_factor[i] = float(100.0 * u(rng));
  }
  return b.s;
}

}  // namespace

TEST(SelectionExtended, WithinMatchesBruteForce) {
  struct Case {
    double origin, size;
  };
  int checked = 0;
  for (const Case& c : {Case{0.0, 30.0}, Case{1e7, 30.0}, Case{-1e7, 2e7}, Case{9.99e6, 1e-3}}) {
    const Structure s = random_cloud(1500, c.origin, c.size, uint32_t(checked + 1));
    for (double d : {0.0, 1e-4, 0.5, 1.7, 3.0, 8.0, 45.0, 1e5, 1e6}) {
      char expr[96];
      std::snprintf(expr, sizeof expr, "within %.17g of beta > 95", d);
      const std::vector<uint8_t> want = brute_within(s, d, 95.0f);
      const std::vector<uint8_t> got = evaluate_selection(s, expr);
      ASSERT_EQ(got.size(), want.size());
      size_t diff = 0, selected = 0;
      for (size_t i = 0; i < want.size(); ++i) {
        diff += got[i] != want[i];
        selected += got[i];
      }
      EXPECT_EQ(diff, 0u) << expr << " origin " << c.origin << " size " << c.size;
      EXPECT_GT(selected, 0u);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 36);
}

// The same on 1UBQ, against the reference.
TEST(SelectionExtended, WithinOnUbiquitin) {
  Structure s = ubiquitin();
  for (size_t i = 0; i < s.atom_count(); ++i) s.b_factor[i] = s.residues[s.residue[i]].name == "GLY" ? 100.0f : 0.0f;
  for (double d : {2.0, 5.0, 10.0}) {
    const std::vector<uint8_t> want = brute_within(s, d, 50.0f);
    EXPECT_EQ(evaluate_selection(s, "within " + std::to_string(d) + " of resname GLY"), want) << d;
  }
  EXPECT_GT(count(s, "within 5 of resname GLY"), count(s, "resname GLY"));
}

// 1UBQ (awk over the PDB records): 81 atoms with resSeq 10-20, 378 names starting with C,
// 60 atoms with B > 30, 50 with 20 <= B <= 25, 57 with occupancy < 1.
TEST(SelectionExtended, Ubiquitin) {
  const Structure& s = ubiquitin();
  EXPECT_EQ(count(s, "chain A & resi 10-20"), 81u);
  EXPECT_EQ(count(s, "chain A and resid 10 to 20"), 81u);
  EXPECT_EQ(count(s, "name C*"), 378u);
  EXPECT_EQ(count(s, "beta > 30"), 60u);
  EXPECT_EQ(count(s, "beta >= 20 and beta <= 25"), 50u);
  EXPECT_EQ(count(s, "occupancy < 1"), 57u);
  EXPECT_EQ(count(s, "sidechain"), 602u - 304u - 1u);  // not backbone, not OXT (no H in 1UBQ)
  EXPECT_EQ(count(s, "sidechain or backbone or name OXT"), 602u);
  EXPECT_EQ(count(s, "same residue as name CB"), 602u - 25u);  // all but the 6 GLY
  EXPECT_EQ(count(s, "ions"), 0u);
  EXPECT_EQ(count(s, "ligand"), 0u);
  EXPECT_EQ(count(s, "same chain as index 0"), 660u);
}

// 1AF6 (awk): 10517 atoms; HETATM 4 MG (one-atom residues), 3 FRU (36 atoms), 3 GLC
// (33 atoms) and 394 HOH.
TEST(SelectionExtended, IonsAndLigandsOnMaltoporin) {
  const Structure s = load_structure(test::scenes_dir() + "/structures/1af6.pdb");
  ASSERT_EQ(s.atom_count(), 10517u);
  EXPECT_EQ(count(s, "ions"), 4u);
  EXPECT_EQ(count(s, "ions and resname MG"), 4u);
  EXPECT_EQ(count(s, "ligand"), 69u);
  EXPECT_EQ(count(s, "ligand and resname FRU"), 36u);
  EXPECT_EQ(count(s, "water"), 394u);
  EXPECT_EQ(count(s, "hetero"), 467u);
}

TEST(SelectionExtended, Errors) {
  struct Case {
    const char* expr;
    const char* text;
  };
  const Case cases[] = {
      {"chain A , B", "unexpected character ',' (separate values with spaces) at column 9"},
      {"beta >", "expected a number after '>' at column 7"},
      {"beta > x", "expected a number after '>', found 'x' at column 8"},
      {"beta != abc", "expected a number after '!=', found 'abc' at column 9"},
      {"beta > 1e999", "the number '1e999' is out of range at column 8"},
      {"beta > nan", "expected a number after '>', found 'nan' at column 8"},
      {"beta > 0x10", "expected a number after '>', found '0x10' at column 8"},
      {"beta = = 5", "expected a number after '=', found '=' at column 8"},
      {"beta 5", "expected a comparison operator (< <= > >= == !=) after 'beta', found '5' at column 6"},
      {"x", "expected a comparison operator (< <= > >= == !=) after 'x' at column 2"},
      {"within of x", "expected a distance in Angstrom after 'within', found 'of' at column 8"},
      {"within -1 of all", "the distance of 'within' must be a finite number >= 0, found '-1' at column 8"},
      {"within 1e999 of all", "the distance of 'within' must be a finite number >= 0, found '1e999' at column 8"},
      {"within inf of all", "expected a distance in Angstrom after 'within', found 'inf' at column 8"},
      {"within 5 all", "expected 'of' after 'within 5', found 'all' at column 10"},
      {"within 5 of", "expected a term after 'of' at column 12"},
      {"same residue name CA", "expected 'as' after 'same residue', found 'name' at column 14"},
      {"same atom as all", "expected 'residue' or 'chain' after 'same', found 'atom' at column 6"},
      {"name \"unterminated", "unterminated quoted value at column 6"},
      {"name \"\"", "empty quoted value at column 6"},
      {"\"CA\"", "expected a term, found the quoted value '\"CA\"' (quoted values follow chain, resname, "
                 "name or element) at column 1"},
      {"resid 10 to", "expected a number after 'to' at column 12"},
      {"resid 10 to x", "expected a number after 'to', found 'x' at column 13"},
      {"resid to 5", "expected a number before 'to' at column 7"},
      {"resid 1-3 to 5", "'to' must follow a single number, not the range '1-3' at column 11"},
      {"resid 5 to 3", "empty range '5 to 3' (the end is below the start) at column 7"},
      {"resid 1 to 3-4", "expected a number after 'to', found the range '3-4' at column 12"},
      {"name != CA", "the comparison '!=' does not apply to 'name' (only to beta, occupancy, x, y, z, "
                     "resid, index, serial, radius) at column 6"},
      {"name CA != CB", "the comparison '!=' does not apply to 'name' (only to beta, occupancy, x, y, z, "
                        "resid, index, serial, radius) at column 9"},
      {"!= 5", "expected a term, found '!=' (a comparison needs a numeric field on its left, e.g. 'beta "
               "> 50') at column 1"},
      {"water !", "expected 'and', 'or' or the end of the expression, found '!' at column 7"},
      {"water & | protein", "expected a term after '&', found '|' at column 9"},
      {"beta > 50 &", "expected a term after '&' at column 12"},
      {"chain resi 10", "expected chain names after 'chain', found the keyword 'resi' (quote a value "
                        "spelled like a keyword: \"resi\") at column 7"},
      {"chain A x > 5", "expected 'and', 'or' or the end of the expression, found 'x' at column 9"},
      {"resi 10+20", "malformed residue number or range '10+20' (PyMOL '+' lists are not supported; "
                     "separate values with spaces) at column 6"},
      {"name CA+CB", "'+' inside the value 'CA+CB' (PyMOL '+' lists are not supported; separate values "
                     "with spaces, or quote a value that contains '+') at column 6"},
      {"/1ubq//A/10", "unexpected character '/' (PyMOL '/' paths are not supported; use e.g. 'chain A "
                      "and resid 10 and name CA') at column 1"},
      {"resid 10:20", "unexpected character ':' (write ranges as 10-20 or 10 to 20) at column 9"},
      {"chain A ; water", "unexpected character ';' at column 9"},
      {"name CA\x01", "unexpected character '\\x01' at column 8"},
      {"b > 50", "unknown keyword 'b' (write 'beta') at column 1"},
      {"around 5", "unknown keyword 'around' (write 'within D of SEL') at column 1"},
      {"of", "'of' is only used in 'within D of SEL' at column 1"},
      {"serial -1", "malformed serial number or range '-1' at column 8"},
      {"element C*", "unknown element 'C*' at column 9"},
  };
  for (const Case& c : cases) EXPECT_EQ(error_of(c.expr), msg(c.expr, c.text)) << c.expr;
}

TEST(SelectionExtended, Limits) {
  std::string deep_within, deep_same, deep_bang;
  for (int i = 0; i < 600; ++i) {
    deep_within += "within 1 of ";
    deep_same += "same residue as ";
    deep_bang += "!";
  }
  for (const std::string& e : {deep_within + "all", deep_same + "all", deep_bang + "all"})
    EXPECT_NE(error_of(e).find("nested too deeply"), std::string::npos) << e.substr(0, 40);
  std::string shallow;
  for (int i = 0; i < 400; ++i) shallow += "within 1 of ";
  EXPECT_EQ(count(mini(), shallow + "index 0"), 140u);
  std::string chain = "name CA";
  for (int i = 0; i < 4000; ++i) chain += " | name CA";
  EXPECT_EQ(count(mini(), chain), 18u);
  std::string too_long = "all";
  for (int i = 0; i < 12000; ++i) too_long += "|all";
  EXPECT_NE(error_of(too_long).find("expression too long"), std::string::npos);
  // a long expression is echoed shortened around the column
  const std::string long_err = error_of(chain + " & ,");
  EXPECT_NE(long_err.find("..."), std::string::npos);
  EXPECT_NE(long_err.find("unexpected character ','"), std::string::npos);
  EXPECT_LT(long_err.size(), 200u);
}

TEST(SelectionExtended, NewSyntaxPasses) {
  for (const char* e : {"within 5 of ligand", "same residue as within 3.5 of ions", "sidechain and not hydrogen",
                        "beta>50|occupancy<=0.5", "resi 1-5 & resn ALA+", "name \"C1'\" \"O5'\"",
                        "(x < 1e7) and (y >= -1e7)", "radius != 1.5", "!protein & !water"})
    EXPECT_NO_THROW(check_selection_syntax(e)) << e;
}

// Two clumps of coincident atoms 1.5 A apart: 'within 1' selects only the first clump, and
// the work stays linear (coincident selected atoms are stored once).
TEST(SelectionExtended, WithinCoincidentClumps) {
  Builder b;
  b.chain("A");
  b.residue("UNK", 1, 0);
  const size_t n = 40000;
  for (size_t i = 0; i < n; ++i) b.atom("C", "C");
  for (size_t i = 0; i < n; ++i) b.s.position[i] = Vec3d{i < n / 2 ? 0.0 : 1.5, 0.0, 0.0};
  EXPECT_EQ(count(b.s, "within 1 of index 0 to 19999"), n / 2);
  EXPECT_EQ(count(b.s, "within 1.5 of index 0 to 19999"), n);
  EXPECT_EQ(count(b.s, "within 1 of x > 1"), n / 2);
}
