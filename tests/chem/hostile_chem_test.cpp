// Hostile structure text, selections and radius tables (the chemistry room's part of the
// hostile-input work): bounded recursion, bounded echo, ranges, and the classification
// of a one-residue mmCIF chain.
#include <gtest/gtest.h>

#include <string>

#include "common/base/error.h"
#include "common/chem/protor_radii.h"
#include "common/chem/selection.h"
#include "common/chem/structure.h"
#include "common/chem/structure_io.h"

namespace ocular {
namespace {

std::string selection_error(const std::string& expr) {
  try {
    check_selection_syntax(expr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kTwoResidues =
    "ATOM      1  N   GLY A   1       0.000   0.000   0.000  1.00 10.00           N\n"
    "ATOM      2  CA  GLY A   1       1.458   0.000   0.000  1.00 10.00           C\n"
    "ATOM      3  N   ALA A   2       3.000   1.000   0.000  1.00 10.00           N\n"
    "ATOM      4  CA  ALA A   2       4.458   1.000   0.000  1.00 10.00           C\n"
    "HETATM    5  O   HOH A 101       9.000   9.000   9.000  1.00 10.00           O\n";

TEST(HostileSelection, LongChainsAreFlatNotDeep) {
  const Structure s = load_structure_from_memory(kTwoResidues, "t.pdb");
  std::string chain = "name CA";
  for (int i = 0; i < 6000; ++i) chain += i % 2 ? " or name CA" : " or resname ALA";
  const std::vector<uint8_t> m = evaluate_selection(s, chain);
  EXPECT_EQ(std::vector<uint8_t>(m.begin(), m.end()), (std::vector<uint8_t>{0, 1, 1, 1, 0}));
  std::string ands = "all";
  for (int i = 0; i < 6000; ++i) ands += " and not water";
  EXPECT_EQ(evaluate_selection(s, ands), (std::vector<uint8_t>{1, 1, 1, 1, 0}));
}

TEST(HostileSelection, NestingAndLengthAreBoundedAndMessagesShort) {
  EXPECT_NE(selection_error(std::string(600, '(') + "all" + std::string(600, ')')).find("nested too deeply"),
            std::string::npos);
  std::string nots;
  for (int i = 0; i < 600; ++i) nots += "not ";
  EXPECT_NE(selection_error(nots + "all").find("nested too deeply"), std::string::npos);
  std::string tokens;
  for (int i = 0; i < 25000; ++i) tokens += "all ";
  EXPECT_NE(selection_error(tokens).find("too long"), std::string::npos);
  std::string long_bad;
  for (int i = 0; i < 500; ++i) long_bad += "name CA or ";
  const std::string e = selection_error(long_bad + ")");
  EXPECT_NE(e.find("found ')'"), std::string::npos) << e;
  EXPECT_LT(e.size(), 200u) << e;
}

TEST(HostileRadii, RadiiMustBeFiniteAndAtMost100A) {
  for (const char* bad : {"* CA 1e300\n", "* CA 101\n", "* CA inf\n", "* CA nan\n", "* CA 0\n"}) {
    try {
      parse_radii_table(bad, "r.txt");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("r.txt:1: radius", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(parse_radii_table("* CA 100\n", "r.txt").lookup("ALA", "CA").value_or(0), 100.0);
  try {
    parse_radii_table("* CA " + std::string(100000, '9') + "x\n", "r.txt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 120u);
  }
}

TEST(HostileStructure, AOneResidueMmcifChainIsProteinNotHetero) {
  // gemmi makes a one-residue chain a non-polymer entity; as ATOM records it is protein
  // (FreeSASA's default selection used to drop it: 0 atoms where the PDB gave 135 A^2).
  const std::string cif =
      "data_x\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
      "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
      "_atom_site.auth_seq_id\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n_atom_site.Cartn_x\n"
      "_atom_site.Cartn_y\n_atom_site.Cartn_z\n"
      "ATOM 1 N N . GLY A 1 1 1.0 10.0 0.000 0.000 0.000\n"
      "ATOM 2 C CA . GLY A 1 1 1.0 10.0 1.458 0.000 0.000\n"
      "ATOM 3 C C . GLY A 1 1 1.0 10.0 2.009 1.420 0.000\n"
      "ATOM 4 O O . GLY A 1 1 1.0 10.0 1.251 2.390 0.000\n";
  const Structure s = load_structure_from_memory(cif, "one.cif");
  ASSERT_EQ(s.atom_count(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_TRUE(s.flags[i] & ATOM_PROTEIN) << i;
    EXPECT_FALSE(s.flags[i] & ATOM_HETERO) << i;
  }
  EXPECT_EQ(evaluate_selection(s, "not hetero and not hydrogen"), (std::vector<uint8_t>{1, 1, 1, 1}));
}

TEST(HostileStructure, ShortConnectionRecordsAreReadSafely) {
  // Found by fuzzing (a heap overflow read in gemmi under ASan): SSBOND/LINK lines of
  // 73-79 characters. Padded to 80 columns before gemmi reads them.
  std::string ssbond = "SSBOND   1 CYS A    3    CYS A   40                          1555   1555 ";
  ssbond.resize(73, ' ');
  std::string link = "LINK         O   GLY A   1                 N   ALA A   2     1555   1555  ";
  link.resize(75, ' ');
  const Structure s = load_structure_from_memory(ssbond + "\n" + link + "\n" + kTwoResidues, "c.pdb");
  EXPECT_EQ(s.atom_count(), 5u);
  // gemmi counts a carriage return in the line's length: 72 characters + '\r' is enough.
  std::string crlf = ssbond.substr(0, 72) + "\r";
  EXPECT_EQ(load_structure_from_memory(crlf + "\n" + kTwoResidues, "d.pdb").atom_count(), 5u);
}

TEST(HostileStructure, Dbref2NumbersGemmiWouldOverflowAreRefused) {
  // Found by fuzz_pdb (UBSan, signed overflow in gemmi's read_int): DBREF2's sequence
  // numbers are 10 columns wide, enough for values beyond an int.
  std::string dbref2 = "DBREF2 1ABC A     P12345                           ";
  dbref2.resize(45, ' ');
  // Columns 46-55 and 58-67 (offsets 45 and 57), 10 each.
  const std::string ok = dbref2 + "         1" + "  " + "        99";
  EXPECT_EQ(load_structure_from_memory(ok + "\n" + kTwoResidues, "ok.pdb").atom_count(), 5u);
  const std::string bad = dbref2 + "9999999999" + "  " + "        99";
  try {
    load_structure_from_memory(bad + "\n" + kTwoResidues, "bad.pdb");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.pdb:1:"), std::string::npos) << m;
    EXPECT_NE(m.find("columns 46-55"), std::string::npos) << m;
  }
  EXPECT_THROW(load_structure_from_memory(dbref2 + "         1" + "  " + "2147483648" + "\n" + kTwoResidues, "end.pdb"),
               InputError);
  // 2147483647 still fits.
  EXPECT_EQ(
      load_structure_from_memory(dbref2 + "2147483647" + "  " + "        99" + "\n" + kTwoResidues, "max.pdb").atom_count(),
      5u);
}

TEST(HostileStructure, LongLinesWithHighBytesDoNotSplitIntoRecords) {
  // Found by fuzz_pdb (ASan, a read past a LINK line's buffer in gemmi): gemmi discards the
  // rest of a line longer than 120 characters only up to the first byte >= 0x80, so what
  // follows it was read as a line of its own, unchecked. Lines are cut to 120 columns first:
  // the ATOM hidden after the byte is not an atom, and a LINK there is not read.
  std::string line = "REMARK   1 ";
  line.resize(130, 'x');
  const std::string hidden_atom =
      line + "\xb7" + "ATOM      5  CB  ALA A   2       5.000     nan   0.000  1.00 10.00           C";
  EXPECT_EQ(load_structure_from_memory(hidden_atom + "\n" + kTwoResidues, "atom.pdb").atom_count(), 5u);
  std::string link = "LINK         O   GLY A   1                 N   ALA A   2     1555   1555  ";
  link.resize(75, ' ');
  EXPECT_EQ(load_structure_from_memory(line + "\xff" + link + "\n" + kTwoResidues, "link.pdb").atom_count(), 5u);
}

TEST(HostileStructure, MmcifIntegersGemmiWouldWrapAreRefused) {
  const std::string cif =
      "data_x\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n_atom_site.label_atom_id\n"
      "_atom_site.label_alt_id\n_atom_site.label_comp_id\n_atom_site.label_asym_id\n_atom_site.label_seq_id\n"
      "_atom_site.auth_seq_id\n_atom_site.occupancy\n_atom_site.B_iso_or_equiv\n_atom_site.Cartn_x\n"
      "_atom_site.Cartn_y\n_atom_site.Cartn_z\n"
      "ATOM 1 N N . GLY A 1 2222222222 1.0 10.0 0.000 0.000 0.000\n";
  try {
    load_structure_from_memory(cif, "w.cif");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("_atom_site.auth_seq_id (row 1) is '2222222222': a number beyond"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ocular
