// ProtOr radius assignment (common/chem/protor_radii.h) against the values of Tsai et al. 1999
// written out here per atom class, and the radius-table parser (good files, every kind of
// malformed line with its line number).
#include <gtest/gtest.h>

#include <string>

#include "common/base/error.h"
#include "common/chem/protor_radii.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

void expect_radius(const char* res, const char* atom, double want, const char* cls) {
  std::optional<double> r = protor_radius(res, atom);
  ASSERT_TRUE(r.has_value()) << res << " " << atom;
  EXPECT_EQ(*r, want) << res << " " << atom;
  EXPECT_EQ(protor_class(res, atom), cls) << res << " " << atom;
}

std::string error_of(const std::string& text) {
  try {
    parse_radii_table(text, "radii.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ProtOr, BackboneAndSideChains) {
  // Tsai et al. 1999 Table 2: C3H0 1.61, C3H1 1.76, C4Hn 1.88, N 1.64, O1H0 1.42,
  // O2H1 1.46, S 1.77.
  expect_radius("ALA", "N", 1.64, "N3H2");
  expect_radius("ALA", "CA", 1.88, "C4H1");
  expect_radius("ALA", "C", 1.61, "C3H0");
  expect_radius("ALA", "O", 1.42, "O1H0");
  expect_radius("ALA", "OXT", 1.46, "O2H1");
  expect_radius("ALA", "CB", 1.88, "C4H3");
  expect_radius("GLY", "CA", 1.88, "C4H2");
  expect_radius("PRO", "N", 1.64, "N3H1");
  expect_radius("PHE", "CG", 1.61, "C3H0");
  expect_radius("PHE", "CZ", 1.76, "C3H1");
  expect_radius("TYR", "OH", 1.46, "O2H1");
  expect_radius("TYR", "CZ", 1.61, "C3H0");
  expect_radius("TRP", "NE1", 1.64, "N3H1");
  expect_radius("TRP", "CD2", 1.61, "C3H0");
  expect_radius("CYS", "SG", 1.77, "S2H1");
  expect_radius("MET", "SD", 1.77, "S2H0");
  expect_radius("LYS", "NZ", 1.64, "N4H3");
  expect_radius("ASP", "OD1", 1.42, "O1H0");
  expect_radius("ASP", "OD2", 1.46, "O2H1");
  expect_radius("HIS", "CE1", 1.76, "C3H1");
  expect_radius("ARG", "CZ", 1.61, "C3H0");
  expect_radius("SER", "OG", 1.46, "O2H1");
  expect_radius("thr", "og1", 1.46, "O2H1");  // case-insensitive
}

TEST(ProtOr, NucleicAcidsAndExtras) {
  expect_radius("DA", "P", 1.80, "P4H0");
  expect_radius("DA", "C2'", 1.88, "C4H2");
  expect_radius("A", "O2'", 1.46, "O2H1");
  expect_radius("G", "N7", 1.64, "N2H0");
  expect_radius("U", "O4", 1.42, "O1H0");
  expect_radius("MSE", "SE", 1.90, "SE2H0");
  expect_radius("HOH", "O", 1.46, "O2H2");
  expect_radius("ACE", "CH3", 1.88, "C4H3");
  EXPECT_FALSE(protor_radius("DA", "O2'").has_value());  // deoxyribose has no O2'
  EXPECT_FALSE(protor_radius("ALA", "CG").has_value());
  EXPECT_FALSE(protor_radius("HEM", "FE").has_value());
  EXPECT_FALSE(protor_radius("ALA", "HA").has_value());
  EXPECT_EQ(protor_class("XYZ", "CA"), "");
}

TEST(ProtOr, StructureAssignmentAndFallback) {
  Structure s = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  AtomRadii r = assign_protor_radii(s);
  ASSERT_EQ(r.radius_A.size(), s.atom_count());
  size_t fallback = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    fallback += r.from_fallback[i];
    const std::string& res = s.residues[s.residue[i]].name;
    if (!r.from_fallback[i]) {
      EXPECT_EQ(r.radius_A[i], *protor_radius(res, s.atom_name[i])) << i;
    }
  }
  EXPECT_EQ(fallback, 0u);  // crambin: standard residues only
  // 1UBQ has waters (HOH is in the table) and nothing else unusual.
  Structure u = load_structure(test::scenes_dir() + "/structures/1ubq.pdb");
  AtomRadii ru = assign_protor_radii(u);
  for (size_t i = 0; i < u.atom_count(); ++i) EXPECT_EQ(ru.from_fallback[i], 0) << i;
  // Bondi radii: element values rounded to the table's 0.01 A.
  AtomRadii b = assign_element_radii(s);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (s.element[i] == 6) {
      EXPECT_EQ(b.radius_A[i], 1.70);
    } else if (s.element[i] == 16) {
      EXPECT_EQ(b.radius_A[i], 1.80);
    }
  }
}

TEST(RadiiTable, ParsesEntriesCommentsAndWildcards) {
  RadiiTable t = parse_radii_table(
      "# my radii\n"
      "ALA CB 2.0   # methyl\n"
      "\n"
      "  * OXT 1.5\n"
      "* CB 1.9\n"
      "gly ca 1.7\n",
      "radii.txt");
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(*t.lookup("ALA", "CB"), 2.0);   // exact beats wildcard
  EXPECT_EQ(*t.lookup("VAL", "CB"), 1.9);   // wildcard
  EXPECT_EQ(*t.lookup("LYS", "OXT"), 1.5);
  EXPECT_EQ(*t.lookup("GLY", "CA"), 1.7);   // case-insensitive
  EXPECT_FALSE(t.lookup("ALA", "CA").has_value());
}

TEST(RadiiTable, MalformedLinesNameTheLine) {
  EXPECT_NE(error_of("ALA CB 1.9\nALA CA\n").find("radii.txt:2:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB 1.9 extra\n").find("radii.txt:1:"), std::string::npos);
  EXPECT_NE(error_of("# c\n\nALA CB abc\n").find("radii.txt:3:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB 1.9x\n").find("radii.txt:1:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB 0\n").find("radii.txt:1:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB -1\n").find("radii.txt:1:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB nan\n").find("radii.txt:1:"), std::string::npos);
  EXPECT_NE(error_of("ALA CB inf\n").find("radii.txt:1:"), std::string::npos);
  std::string dup = error_of("ALA CB 1.9\n* CA 1.8\nala cb 2.0\n");
  EXPECT_NE(dup.find("radii.txt:3:"), std::string::npos) << dup;
  EXPECT_NE(dup.find("line 1"), std::string::npos) << dup;
  EXPECT_NE(error_of("# only comments\n\n").find("no radius entries"), std::string::npos);
  EXPECT_EQ(error_of("ALA CB 1.9\n"), "");
  EXPECT_THROW(load_radii_table("/nonexistent/radii.txt"), InputError);
}

TEST(RadiiTable, AssignsWithFallback) {
  Structure s = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  RadiiTable t = parse_radii_table("* CA 2.5\nTHR N 1.0\n", "t");
  AtomRadii r = assign_table_radii(s, t);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    const std::string& res = s.residues[s.residue[i]].name;
    if (s.atom_name[i] == "CA") {
      EXPECT_EQ(r.radius_A[i], 2.5);
      EXPECT_EQ(r.from_fallback[i], 0);
    } else if (s.atom_name[i] == "N" && res == "THR") {
      EXPECT_EQ(r.radius_A[i], 1.0);
    } else {
      EXPECT_EQ(r.from_fallback[i], 1);
      EXPECT_EQ(r.radius_A[i], element_radius_A(s.element[i]));
    }
  }
}
