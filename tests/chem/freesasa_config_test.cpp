// FreeSASA classifier configurations as radius tables (common/chem/freesasa_config.h):
// Debian's protor.config against Ocular's built-in ProtOr table, spot checks on
// naccess.config and oons.config (values read off those files), the format's rules on
// inline texts, and one InputError naming file and line for each kind of malformed file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/base/error.h"
#include "common/chem/freesasa_config.h"
#include "common/chem/protor_radii.h"

using namespace ocular;

namespace {

const std::string kShare = "/usr/share/freesasa/";

#define REQUIRE_FILE(path)                                                                   \
  if (!std::filesystem::exists(path))                                                        \
  GTEST_SKIP() << path << " is absent (Debian package freesasa); nothing to compare against"

std::string error_of(const std::string& text) {
  try {
    parse_radii_table(text, "my.config");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The error of `text` names my.config and `line`, contains `needle`, and is one line.
void expect_error(const std::string& text, int line, const std::string& needle) {
  const std::string e = error_of(text);
  const std::string where = line > 0 ? "my.config:" + std::to_string(line) + ": " : "my.config: ";
  EXPECT_EQ(e.rfind(where, 0), 0u) << "expected '" << where << "' at the start of: " << e << "\n" << text;
  EXPECT_NE(e.find(needle), std::string::npos) << "expected '" << needle << "' in: " << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

}  // namespace

// Every (residue, atom) of the built-in ProtOr table has the same radius in FreeSASA's own
// protor.config, and the file has nothing more (no ANY entries, so equal sizes mean equal
// sets).
TEST(FreeSasaConfig, ProtorConfigMatchesBuiltInTable) {
  const std::string path = kShare + "protor.config";
  REQUIRE_FILE(path);
  RadiiTable t = load_radii_table(path);
  EXPECT_EQ(t.name, "ProtOr");
  EXPECT_EQ(t.source, path);
  const auto atoms = protor_table_atoms();
  ASSERT_GT(atoms.size(), 400u);
  for (const auto& [res, atom] : atoms) {
    std::optional<double> want = protor_radius(res, atom);
    ASSERT_TRUE(want.has_value()) << res << " " << atom;
    std::optional<double> got = t.lookup(res, atom);
    ASSERT_TRUE(got.has_value()) << res << " " << atom << " missing from " << path;
    EXPECT_EQ(*got, *want) << res << " " << atom;
  }
  EXPECT_EQ(t.size(), atoms.size());
  EXPECT_FALSE(t.lookup("HEM", "FE").has_value());
}

// naccess.config: types C_ALI 1.87, C_CAR 1.76, C_NUC 1.80, N_AMN 1.50, N_AMD 1.65,
// N_NUC 1.60, O 1.40, S 1.85, SE 1.80, P 1.90; backbone and sugar-phosphate atoms as ANY.
TEST(FreeSasaConfig, NaccessSpotChecks) {
  const std::string path = kShare + "naccess.config";
  REQUIRE_FILE(path);
  RadiiTable t = load_radii_table(path);
  EXPECT_EQ(t.name, "NACCESS");
  EXPECT_EQ(t.lookup("ALA", "CA"), 1.87);  // ANY CA C_ALI
  EXPECT_EQ(t.lookup("XYZ", "CA"), 1.87);  // ANY matches residues the file never names
  EXPECT_EQ(t.lookup("GLY", "C"), 1.76);   // ANY C C_CAR
  EXPECT_EQ(t.lookup("SER", "N"), 1.65);   // ANY N N_AMD
  EXPECT_EQ(t.lookup("HOH", "O"), 1.40);   // ANY O O
  EXPECT_EQ(t.lookup("LYS", "NZ"), 1.50);  // N_AMN
  EXPECT_EQ(t.lookup("CYS", "SG"), 1.85);  // S
  EXPECT_EQ(t.lookup("MSE", "SE"), 1.80);  // SE
  EXPECT_EQ(t.lookup("DA", "P"), 1.90);    // ANY P P
  EXPECT_EQ(t.lookup("DA", "N9"), 1.60);   // N_NUC
  EXPECT_EQ(t.lookup("U", "C1'"), 1.80);   // ANY C1' C_NUC
  EXPECT_FALSE(t.lookup("ALA", "CG").has_value());
}

// oons.config: C_ALI 2.00, C_ARO 1.75, C_CAR 1.55, N 1.55, O 1.40, S 2.00, SE 1.90,
// U_POL 1.5, WATER 1.40; PRO CB C_ARO overrides ANY CB C_ALI.
TEST(FreeSasaConfig, OonsSpotChecks) {
  const std::string path = kShare + "oons.config";
  REQUIRE_FILE(path);
  RadiiTable t = load_radii_table(path);
  EXPECT_EQ(t.name, "OONS");
  EXPECT_EQ(t.lookup("ALA", "CB"), 2.00);  // ANY CB C_ALI
  EXPECT_EQ(t.lookup("PRO", "CB"), 1.75);  // the exact residue entry wins over ANY
  EXPECT_EQ(t.lookup("VAL", "C"), 1.55);   // ANY C C_CAR
  EXPECT_EQ(t.lookup("VAL", "N"), 1.55);   // ANY N N
  EXPECT_EQ(t.lookup("CYS", "SG"), 2.00);  // S
  EXPECT_EQ(t.lookup("SEC", "SE"), 1.90);  // SE
  EXPECT_EQ(t.lookup("ASX", "XD1"), 1.5);  // U_POL
  EXPECT_EQ(t.lookup("HOH", "O"), 1.40);   // WATER
  EXPECT_EQ(t.lookup("DG", "C4'"), 1.75);  // ANY C4' C_ARO
}

// The rules of freesasa_config.h on a small text: name, comments, a section header with
// an entry on its line, atoms before types, ANY (any case) and '*', CRLF line ends.
TEST(FreeSasaConfig, FormatRules) {
  RadiiTable t = parse_radii_table(
      "# a classifier\r\n"
      "name: my classifier  # the rest of the line\r\n"
      "atoms:\r\n"
      "any CA C_ALI\r\n"
      "ANY CB C_ALI\r\n"
      "* OXT O\r\n"
      "pro cb C_ARO   # overrides ANY CB\r\n"
      "\r\n"
      "types: C_ALI 2.00 apolar\r\n"
      "\tC_ARO 1.75 apolar\r\n"
      "O 1.40 polar\r\n",
      "my.config");
  EXPECT_EQ(t.name, "my classifier");
  EXPECT_EQ(t.size(), 4u);
  EXPECT_EQ(t.lookup("ALA", "CA"), 2.00);
  EXPECT_EQ(t.lookup("ALA", "CB"), 2.00);
  EXPECT_EQ(t.lookup("PRO", "CB"), 1.75);
  EXPECT_EQ(t.lookup("Pro", "cb"), 1.75);
  EXPECT_EQ(t.lookup("LYS", "OXT"), 1.40);
  EXPECT_FALSE(t.lookup("ALA", "N").has_value());
  // Detection: a simple table stays simple, and there "ANY" is just a residue name.
  EXPECT_FALSE(looks_like_freesasa_config("ANY CA 2.0\n# types:\n"));
  EXPECT_TRUE(looks_like_freesasa_config("  atoms:  # x\n"));
  RadiiTable s = parse_radii_table("ANY CA 2.0\n", "simple.radii");
  EXPECT_EQ(s.lookup("ANY", "CA"), 2.0);
  EXPECT_FALSE(s.lookup("ALA", "CA").has_value());
  EXPECT_EQ(s.name, "");
}

TEST(FreeSasaConfig, MalformedFilesNameFileAndLine) {
  const std::string types = "types:\nC 1.70 apolar\n";  // lines 1-2
  // An atom line naming a type that is not defined.
  expect_error(types + "atoms:\nALA CA C\nALA CB X\n", 5, "unknown type 'X'");
  expect_error("atoms:\nALA CA C\n", 2, "no 'types:' section");
  // Types are case-sensitive, as in FreeSASA.
  expect_error(types + "atoms:\nALA CA c\n", 4, "unknown type 'c'");
  // A type defined twice.
  expect_error(types + "N 1.55 polar\nC 1.80 apolar\natoms:\nALA CA C\n", 4, "defined twice (first on line 2)");
  // Radii that are not finite numbers in (0, 100].
  for (const char* r : {"abc", "0", "-1", "nan", "inf", "1e999", "100.5", "1.7x", ""}) {
    const std::string text = "types:\n# c\nC " + std::string(r) + " apolar\natoms:\nALA CA C\n";
    if (*r) {
      expect_error(text, 3, "is not a number in (0, 100]");
    } else {
      expect_error(text, 3, "expected 'TYPE RADIUS CLASS' (3 fields), got 2");
    }
  }
  // Field counts.
  expect_error("types:\nC 1.70\n", 2, "(3 fields), got 2");
  expect_error(types + "atoms:\nALA CA C extra\n", 4, "expected 'RESIDUE ATOM TYPE' (3 fields), got 4");
  // An entry before any section (name: does not open one).
  expect_error("name: x\nALA CA C\n" + types, 2, "before any 'types:' or 'atoms:' section");
  // Repeated entries, ANY and '*' being the same wildcard.
  expect_error(types + "atoms:\nALA CA C\nala ca C\n", 5, "repeated entry ala ca (first on line 4)");
  expect_error(types + "atoms:\nANY CA C\n* CA C\n", 5, "repeated entry");
  // Sections and names at most once.
  expect_error(types + "atoms:\nALA CA C\ntypes:\n", 5, "second 'types:' section (first on line 1)");
  expect_error("name: a\nname: b\n" + types, 2, "second 'name:' line");
  expect_error("name:\n" + types, 1, "'name:' without a name");
  // No atom entries: the whole file is at fault.
  expect_error("name: x\n" + types, 0, "no atom entries");
  expect_error("types:\natoms:\n", 0, "no atom entries");
  // And a good file gives no error.
  EXPECT_EQ(error_of(types + "atoms:\nALA CA C\n"), "");
}

// load_radii_table names the file it read.
TEST(FreeSasaConfig, LoadNamesThePath) {
  const std::string dir = testing::TempDir();
  const std::string path = dir + "/bad_freesasa.config";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("name: bad\ntypes:\nC 1.7 apolar\natoms:\nALA CA N\n", f);
    std::fclose(f);
  }
  try {
    load_radii_table(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":5: unknown type 'N'", 0), 0u) << e.what();
  }
  std::filesystem::remove(path);
}
