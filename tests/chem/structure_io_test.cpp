// Structure reading: real files (counts checked against numbers derived independently
// with awk over the ATOM/HETATM records, see each test), format equivalence, legacy PDB,
// alternate locations, flags, and one-line error messages for broken inputs.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "common/chem/element_data.h"
#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

std::string structure_path(const std::string& file) {
  return test::scenes_dir() + "/structures/" + file;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_gzip(const std::string& path, const std::string& data) {
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, data.data(), unsigned(data.size())), int(data.size()));
  gzclose(f);
}

// One PDB ATOM/HETATM line; `name` is the 4-column atom name field (" CA ").
std::string atom_line(int serial, const char* name, const char* res, char chain, int seq, double x,
                      double y, double z, double occ = 1.0, double b = 10.0,
                      const char* element = "C", const char* record = "ATOM", char altloc = ' ') {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%-6s%5d %-4s%c%3s %c%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2s\n",
                record, serial, name, altloc, res, chain, seq, x, y, z, occ, b, element);
  return buf;
}

size_t count_flag(const Structure& s, uint8_t flag) {
  size_t n = 0;
  for (uint8_t f : s.flags) n += (f & flag) != 0;
  return n;
}

std::string chain_of(const Structure& s, size_t atom) {
  return s.chains[size_t(s.residues[s.residue[atom]].chain)].name;
}

void expect_consistent(const Structure& s) {
  const size_t n = s.atom_count();
  EXPECT_EQ(s.element.size(), n);
  EXPECT_EQ(s.vdw_radius_A.size(), n);
  EXPECT_EQ(s.b_factor.size(), n);
  EXPECT_EQ(s.occupancy.size(), n);
  EXPECT_EQ(s.residue.size(), n);
  EXPECT_EQ(s.flags.size(), n);
  EXPECT_EQ(s.atom_name.size(), n);
  EXPECT_EQ(s.altloc.size(), n);
  EXPECT_EQ(s.serial.size(), n);
  uint32_t next_atom = 0;
  for (size_t r = 0; r < s.residues.size(); ++r) {
    EXPECT_EQ(s.residues[r].first_atom, next_atom);
    next_atom += s.residues[r].atom_count;
    for (uint32_t a = s.residues[r].first_atom; a < next_atom; ++a) EXPECT_EQ(s.residue[a], r);
  }
  EXPECT_EQ(next_atom, n);
  uint32_t next_res = 0;
  for (size_t c = 0; c < s.chains.size(); ++c) {
    EXPECT_EQ(s.chains[c].first_residue, next_res);
    next_res += s.chains[c].residue_count;
  }
  EXPECT_EQ(next_res, s.residues.size());
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(s.vdw_radius_A[i], element_info(s.element[i]).vdw_radius_A);
}

void expect_same_atoms(const Structure& a, const Structure& b) {
  ASSERT_EQ(a.atom_count(), b.atom_count());
  ASSERT_EQ(a.residues.size(), b.residues.size());
  for (size_t i = 0; i < a.atom_count(); ++i) {
    SCOPED_TRACE("atom " + std::to_string(i));
    EXPECT_NEAR(a.position[i].x, b.position[i].x, 1e-9);
    EXPECT_NEAR(a.position[i].y, b.position[i].y, 1e-9);
    EXPECT_NEAR(a.position[i].z, b.position[i].z, 1e-9);
    EXPECT_EQ(a.element[i], b.element[i]);
    EXPECT_EQ(a.atom_name[i], b.atom_name[i]);
    EXPECT_EQ(a.flags[i], b.flags[i]);
    // (serial numbers are not compared: a PDB TER record takes a serial, mmCIF has none)
    EXPECT_NEAR(a.b_factor[i], b.b_factor[i], 1e-4);
    EXPECT_NEAR(a.occupancy[i], b.occupancy[i], 1e-4);
    EXPECT_EQ(a.residues[a.residue[i]].name, b.residues[b.residue[i]].name);
    EXPECT_EQ(a.residues[a.residue[i]].seq_num, b.residues[b.residue[i]].seq_num);
    EXPECT_EQ(chain_of(a, i), chain_of(b, i));
    if (::testing::Test::HasFailure()) return;  // one atom's worth of output is enough
  }
}

// The message of the InputError that `f` throws ("" if none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string load_error(const std::string& path) {
  return error_of([&] { load_structure(path); });
}

}  // namespace

// 1CRN: 327 atoms (shared README, = ATOM lines; no altlocs), 46 residues, chain A.
// Elements from columns 77-78 (awk): 202 C, 55 N, 64 O, 6 S.
TEST(StructureIo, CrambinPdb) {
  Structure s = load_structure(structure_path("1crn.pdb"));
  expect_consistent(s);
  EXPECT_EQ(s.atom_count(), 327u);
  EXPECT_EQ(s.residues.size(), 46u);
  ASSERT_EQ(s.chains.size(), 1u);
  EXPECT_EQ(s.chains[0].name, "A");
  EXPECT_EQ(s.model, "1");
  EXPECT_EQ(s.source, structure_path("1crn.pdb"));
  EXPECT_EQ(count_flag(s, ATOM_PROTEIN), 327u);
  EXPECT_EQ(count_flag(s, ATOM_WATER), 0u);
  EXPECT_EQ(count_flag(s, ATOM_HETERO), 0u);
  EXPECT_EQ(count_flag(s, ATOM_HYDROGEN), 0u);
  int counts[119] = {};
  for (uint8_t z : s.element) ++counts[z];
  EXPECT_EQ(counts[6], 202);
  EXPECT_EQ(counts[7], 55);
  EXPECT_EQ(counts[8], 64);
  EXPECT_EQ(counts[16], 6);
  // ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N
  EXPECT_EQ(s.atom_name[0], "N");
  EXPECT_EQ(s.residues[0].name, "THR");
  EXPECT_EQ(s.residues[0].seq_num, 1);
  EXPECT_EQ(s.serial[0], 1);
  EXPECT_DOUBLE_EQ(s.position[0].x, 17.047);
  EXPECT_DOUBLE_EQ(s.position[0].y, 14.099);
  EXPECT_DOUBLE_EQ(s.position[0].z, 3.625);
  EXPECT_FLOAT_EQ(s.b_factor[0], 13.79f);
  EXPECT_FLOAT_EQ(s.occupancy[0], 1.0f);
  EXPECT_EQ(s.altloc[0], ' ');
  EXPECT_FLOAT_EQ(s.vdw_radius_A[0], 1.55f);
  EXPECT_EQ(s.residues.back().name, "ASN");
  EXPECT_EQ(s.residues.back().seq_num, 46);
}

// 1UBQ: 660 atoms = 602 protein (76 residues) + 58 HOH (HETATM), one chain A;
// 134 residues (awk: distinct chain+resSeq+iCode+resName).
TEST(StructureIo, UbiquitinPdbFlags) {
  Structure s = load_structure(structure_path("1ubq.pdb"));
  expect_consistent(s);
  EXPECT_EQ(s.atom_count(), 660u);
  EXPECT_EQ(s.residues.size(), 134u);
  ASSERT_EQ(s.chains.size(), 1u);
  EXPECT_EQ(s.chains[0].name, "A");
  EXPECT_EQ(count_flag(s, ATOM_WATER), 58u);
  EXPECT_EQ(count_flag(s, ATOM_HETERO), 58u);  // the waters' HETATM records
  EXPECT_EQ(count_flag(s, ATOM_PROTEIN), 602u);
  EXPECT_EQ(count_flag(s, ATOM_NUCLEIC), 0u);
  for (size_t i = 0; i < s.atom_count(); ++i) {
    bool water = s.residues[s.residue[i]].name == "HOH";
    EXPECT_EQ((s.flags[i] & ATOM_WATER) != 0, water);
    EXPECT_EQ((s.flags[i] & ATOM_PROTEIN) != 0, !water);
  }
}

TEST(StructureIo, PdbAndMmcifGiveIdenticalAtoms) {
  Structure pdb = load_structure(structure_path("1ubq.pdb"));
  Structure cif = load_structure(structure_path("1ubq.cif"));
  expect_consistent(cif);
  expect_same_atoms(pdb, cif);
  EXPECT_EQ(cif.chains.size(), 1u);

  Structure crn_pdb = load_structure(structure_path("1crn.pdb"));
  Structure crn_cif_gz = load_structure(structure_path("1CRN.cif.gz"));
  expect_same_atoms(crn_pdb, crn_cif_gz);
}

TEST(StructureIo, GzipOfPdbAndMmcif) {
  std::string dir = test::make_temp_dir("sio_gz");
  write_gzip(dir + "/1crn.pdb.gz", slurp(structure_path("1crn.pdb")));
  write_gzip(dir + "/1ubq.cif.gz", slurp(structure_path("1ubq.cif")));
  write_gzip(dir + "/gzip_without_suffix.pdb", slurp(structure_path("1crn.pdb")));
  Structure plain = load_structure(structure_path("1crn.pdb"));
  expect_same_atoms(plain, load_structure(dir + "/1crn.pdb.gz"));
  expect_same_atoms(plain, load_structure(dir + "/gzip_without_suffix.pdb"));
  expect_same_atoms(load_structure(structure_path("1ubq.cif")), load_structure(dir + "/1ubq.cif.gz"));
  // Two concatenated gzip members are one stream (as `cat a.gz b.gz` gives).
  std::string text = slurp(structure_path("1crn.pdb"));
  size_t half = text.find("ATOM    100");
  ASSERT_NE(half, std::string::npos);
  write_gzip(dir + "/part1.gz", text.substr(0, half));
  write_gzip(dir + "/part2.gz", text.substr(half));
  test::write_file(dir + "/two_members.pdb.gz", slurp(dir + "/part1.gz") + slurp(dir + "/part2.gz"));
  expect_same_atoms(plain, load_structure(dir + "/two_members.pdb.gz"));
}

// 1CWP (1995 release): columns 73-80 hold "1CWP" + a line serial, no element columns.
// 3,784 atoms (README; awk: 3,784 ATOM lines, no altlocs): chains A, B, C protein
// (1122 + 1226 + 1226 = 3574 atoms), D, E, F RNA (84 + 42 + 84 = 210), 487 residues.
// Elements come from atom names: 9 S (6 CYS SG + 3 MET SD), 10 P (awk on columns 13-14).
TEST(StructureIo, LegacyPdbWithIdColumns) {
  Structure s = load_structure(structure_path("1cwp.ent"));
  expect_consistent(s);
  EXPECT_EQ(s.atom_count(), 3784u);
  EXPECT_EQ(s.residues.size(), 487u);
  std::vector<std::string> names;
  for (const Chain& c : s.chains) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"A", "B", "C", "D", "E", "F"}));
  EXPECT_EQ(count_flag(s, ATOM_PROTEIN), 3574u);
  EXPECT_EQ(count_flag(s, ATOM_NUCLEIC), 210u);
  int counts[119] = {};
  for (uint8_t z : s.element) ++counts[z];
  EXPECT_EQ(counts[0], 0) << "every element inferred from the atom name";
  EXPECT_EQ(counts[16], 9);
  EXPECT_EQ(counts[15], 10);
  // ATOM      1  N   LYS A  42      72.004 -56.695  52.682  1.00 20.00      1CWP 381
  EXPECT_EQ(s.atom_name[0], "N");
  EXPECT_EQ(s.element[0], 7);
  EXPECT_EQ(s.residues[0].seq_num, 42);
  EXPECT_DOUBLE_EQ(s.position[0].z, 52.682);
  EXPECT_FLOAT_EQ(s.b_factor[0], 20.0f);
}

// 2POR: 2,589 atom sites (README) of which 16 carry altlocs (MET 13 CG/SD/CE A+B,
// SER 50 CB/OG A+B, VAL 152 CG1/CG2 A+B+C). awk over the distinct (chain, seq, icode,
// residue, atom) keys gives 2,580 sites: 2,219 in ATOM records, 361 HETATM
// (274 HOH + 3 CA + 84 C8E); 582 residues.
TEST(StructureIo, AltlocResolutionIn2por) {
  Structure s = load_structure(structure_path("2POR.cif"));
  expect_consistent(s);
  EXPECT_EQ(s.atom_count(), 2580u);
  EXPECT_EQ(s.residues.size(), 582u);
  EXPECT_EQ(count_flag(s, ATOM_PROTEIN), 2219u);
  EXPECT_EQ(count_flag(s, ATOM_WATER), 274u);
  EXPECT_EQ(count_flag(s, ATOM_HETERO), 361u);
  size_t calcium = 0;
  for (uint8_t z : s.element) calcium += z == 20;
  EXPECT_EQ(calcium, 3u);
  // VAL 152 CG1: A 0.53, B 0.26, C 0.21 -> A is kept, once.
  int found = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    const Residue& r = s.residues[s.residue[i]];
    if (r.seq_num == 152 && r.name == "VAL" && s.atom_name[i] == "CG1") {
      ++found;
      EXPECT_EQ(s.altloc[i], 'A');
      EXPECT_FLOAT_EQ(s.occupancy[i], 0.53f);
      EXPECT_DOUBLE_EQ(s.position[i].x, 21.917);
    }
  }
  EXPECT_EQ(found, 1);
}

TEST(StructureIo, AltlocKeepsHighestOccupancyAndFirstOnTies) {
  std::string pdb =
      atom_line(1, " N  ", "SER", 'A', 1, 0, 0, 0, 1.0, 10, "N") +
      atom_line(2, " CA ", "SER", 'A', 1, 1.0, 0, 0, 0.3, 10, "C", "ATOM", 'A') +
      atom_line(3, " CA ", "SER", 'A', 1, 1.1, 0, 0, 0.7, 10, "C", "ATOM", 'B') +
      atom_line(4, " CB ", "SER", 'A', 1, 2.0, 0, 0, 0.5, 10, "C", "ATOM", 'A') +
      atom_line(5, " CB ", "SER", 'A', 1, 2.1, 0, 0, 0.5, 10, "C", "ATOM", 'B') +
      atom_line(6, " C  ", "SER", 'A', 1, 3.0, 0, 0, 1.0, 10, "C") +
      // point mutation at residue 2: ALA (A, 0.4) or GLY (B, 0.6) -> GLY
      atom_line(7, " N  ", "ALA", 'A', 2, 4.0, 0, 0, 0.4, 10, "N", "ATOM", 'A') +
      atom_line(8, " CA ", "ALA", 'A', 2, 5.0, 0, 0, 0.4, 10, "C", "ATOM", 'A') +
      atom_line(9, " N  ", "GLY", 'A', 2, 4.1, 0, 0, 0.6, 10, "N", "ATOM", 'B') +
      atom_line(10, " CA ", "GLY", 'A', 2, 5.1, 0, 0, 0.6, 10, "C", "ATOM", 'B') + "END\n";
  Structure s = load_structure_from_memory(pdb, "alt.pdb");
  expect_consistent(s);
  ASSERT_EQ(s.atom_count(), 6u);
  EXPECT_EQ(s.serial, (std::vector<int>{1, 3, 4, 6, 9, 10}));
  EXPECT_EQ(s.altloc[1], 'B');
  EXPECT_DOUBLE_EQ(s.position[1].x, 1.1);
  EXPECT_EQ(s.altloc[2], 'A');  // tie: first
  ASSERT_EQ(s.residues.size(), 2u);
  EXPECT_EQ(s.residues[1].name, "GLY");
}

// 1TII: 5,684 atoms, 8 chain ids (D E F G H A C and blank) in 8 segments, 215 HOH,
// 927 residues. 1AF6: 10,517 atoms, chains A B C in 9 segments (protein, then ligands and
// waters per chain), 394 HOH, 73 other HETATM (33 GLC + 36 FRU + 4 MG), 1,667 residues.
TEST(StructureIo, MultiChainFiles) {
  Structure t = load_structure(structure_path("1tii.pdb"));
  expect_consistent(t);
  EXPECT_EQ(t.atom_count(), 5684u);
  EXPECT_EQ(t.chains.size(), 8u);
  EXPECT_EQ(t.residues.size(), 927u);
  EXPECT_EQ(count_flag(t, ATOM_WATER), 215u);

  Structure a = load_structure(structure_path("1af6.pdb"));
  expect_consistent(a);
  EXPECT_EQ(a.atom_count(), 10517u);
  EXPECT_EQ(a.chains.size(), 9u);
  EXPECT_EQ(a.residues.size(), 1667u);
  EXPECT_EQ(count_flag(a, ATOM_WATER), 394u);
  EXPECT_EQ(count_flag(a, ATOM_HETERO), 394u + 73u);
  EXPECT_EQ(count_flag(a, ATOM_PROTEIN), 10517u - 394u - 73u);
}

TEST(StructureIo, HydrogenAndDeuteriumFlags) {
  std::string pdb = atom_line(1, " N  ", "GLY", 'A', 1, 0, 0, 0, 1, 10, "N") +
                    atom_line(2, " H  ", "GLY", 'A', 1, 1.0, 0, 0, 1, 10, "H") +
                    atom_line(3, " D  ", "GLY", 'A', 1, 0, 1.0, 0, 1, 10, "D") +
                    atom_line(4, " O  ", "HOH", 'W', 2, 5, 5, 5, 1, 10, "O", "HETATM");
  Structure s = load_structure_from_memory(pdb, "h.pdb");
  ASSERT_EQ(s.atom_count(), 4u);
  EXPECT_EQ(s.element, (std::vector<uint8_t>{7, 1, 1, 8}));
  EXPECT_EQ(s.flags[0] & ATOM_HYDROGEN, 0);
  EXPECT_NE(s.flags[1] & ATOM_HYDROGEN, 0);
  EXPECT_NE(s.flags[2] & ATOM_HYDROGEN, 0);
  EXPECT_FLOAT_EQ(s.vdw_radius_A[1], 1.20f);
  EXPECT_EQ(s.flags[3], ATOM_WATER | ATOM_HETERO);
  EXPECT_EQ(s.chains.size(), 2u);
}

TEST(StructureIo, ModelSelection) {
  std::string pdb = "MODEL        1\n" + atom_line(1, " CA ", "GLY", 'A', 1, 1, 2, 3) +
                    "ENDMDL\nMODEL        2\n" + atom_line(1, " CA ", "GLY", 'A', 1, 4, 5, 6) +
                    "ENDMDL\nEND\n";
  std::string dir = test::make_temp_dir("sio_model");
  test::write_file(dir + "/two.pdb", pdb);
  Structure m1 = load_structure(dir + "/two.pdb");
  EXPECT_DOUBLE_EQ(m1.position[0].x, 1.0);
  LoadOptions o;
  o.model = 2;
  Structure m2 = load_structure(dir + "/two.pdb", o);
  EXPECT_DOUBLE_EQ(m2.position[0].x, 4.0);
  EXPECT_EQ(m2.model, "2");
  o.model = 3;
  EXPECT_EQ(error_of([&] { load_structure(dir + "/two.pdb", o); }),
            dir + "/two.pdb: model 3 requested, but the file has 2 models");
  o.model = 0;
  EXPECT_EQ(error_of([&] { load_structure(dir + "/two.pdb", o); }),
            dir + "/two.pdb: model 0 requested, but the file has 2 models");
  o.model = 2;
  EXPECT_EQ(error_of([&] { load_structure(structure_path("1crn.pdb"), o); }),
            structure_path("1crn.pdb") + ": model 2 requested, but the file has 1 model");
}

TEST(StructureIo, FromMemory) {
  std::string text = slurp(structure_path("1crn.pdb"));
  Structure s = load_structure_from_memory(text, "embedded:1crn.pdb");
  EXPECT_EQ(s.atom_count(), 327u);
  EXPECT_EQ(s.source, "embedded:1crn.pdb");
  Structure c = load_structure_from_memory(slurp(structure_path("1ubq.cif")), "mem.cif");
  EXPECT_EQ(c.atom_count(), 660u);
  EXPECT_EQ(error_of([] { load_structure_from_memory("", "embedded:x"); }),
            "embedded:x: empty file (no atoms)");
  // No trailing newline after the last record.
  Structure one = load_structure_from_memory("ATOM      1  CA  GLY A   1       1.000   2.000   3.000", "m");
  EXPECT_EQ(one.atom_count(), 1u);
}

// ---- broken inputs: each gives one line naming the file (and the line for PDB) ----

class BrokenInput : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("sio_broken"); }
  std::string write(const std::string& name, const std::string& text) {
    std::string p = dir_ + "/" + name;
    test::write_file(p, text);
    return p;
  }
  std::string error_for(const std::string& name, const std::string& text) {
    std::string msg = load_error(write(name, text));
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(dir_ + "/" + name, 0), 0u) << msg;
    return msg;
  }
  std::string good_ = atom_line(1, " N  ", "GLY", 'A', 1, 1, 2, 3, 1, 10, "N");
  std::string dir_;
};

TEST_F(BrokenInput, MissingFileAndDirectory) {
  EXPECT_EQ(load_error(dir_ + "/nope.pdb"), dir_ + "/nope.pdb: no such file");
  EXPECT_EQ(load_error(dir_), dir_ + ": is a folder, not a structure file");
}

TEST_F(BrokenInput, EmptyAndAtomless) {
  EXPECT_EQ(error_for("empty.pdb", ""), dir_ + "/empty.pdb: empty file (no atoms)");
  EXPECT_EQ(error_for("blank.pdb", "  \n\n"), dir_ + "/blank.pdb: empty file (no atoms)");
  EXPECT_EQ(error_for("header.pdb", "HEADER    NOTHING HERE\nEND\n"),
            dir_ + "/header.pdb: no atoms (no ATOM/HETATM records)");
  EXPECT_EQ(error_for("empty.cif", "data_x\n_cell.length_a 10\n"),
            dir_ + "/empty.cif: no atoms (no ATOM/HETATM records)");
}

TEST_F(BrokenInput, TruncatedAtomLine) {
  std::string text = "HEADER    TEST\n" + good_ + good_.substr(0, 40) + "\n";
  EXPECT_EQ(error_for("trunc.pdb", text),
            dir_ + "/trunc.pdb:3: truncated ATOM record (40 columns; coordinates need columns 31-54)");
}

TEST_F(BrokenInput, LettersInCoordinates) {
  std::string bad = good_;
  bad.replace(30, 8, "   1x.00");
  EXPECT_EQ(error_for("letters.pdb", good_ + bad),
            dir_ + "/letters.pdb:2: malformed x coordinate '1x.00' (columns 31-38)");
  std::string blank = good_;
  blank.replace(38, 8, "        ");
  EXPECT_EQ(error_for("blank_y.pdb", blank), dir_ + "/blank_y.pdb:1: missing y coordinate (columns 39-46)");
  std::string occ = good_;
  occ.replace(54, 6, "  one ");
  EXPECT_EQ(error_for("occ.pdb", occ), dir_ + "/occ.pdb:1: malformed occupancy 'one' (columns 55-60)");
}

TEST_F(BrokenInput, NonFiniteCoordinates) {
  std::string bad = good_;
  bad.replace(38, 8, "     nan");
  EXPECT_EQ(error_for("nan.pdb", good_ + good_ + bad),
            dir_ + "/nan.pdb:3: non-finite y coordinate 'nan' (columns 39-46)");
  std::string inf = good_;
  inf.replace(46, 8, "    -inf");
  EXPECT_EQ(error_for("inf.pdb", inf), dir_ + "/inf.pdb:1: non-finite z coordinate '-inf' (columns 47-54)");
  const std::string head =
      "data_t\nloop_\n_atom_site.group_PDB\n_atom_site.id\n_atom_site.type_symbol\n"
      "_atom_site.label_atom_id\n_atom_site.label_alt_id\n_atom_site.label_comp_id\n"
      "_atom_site.label_asym_id\n_atom_site.auth_seq_id\n_atom_site.Cartn_x\n"
      "_atom_site.Cartn_y\n_atom_site.Cartn_z\n_atom_site.occupancy\n";
  const std::string cif = head + "_atom_site.B_iso_or_equiv\n"
      "ATOM 1 C CA . GLY A 1 1.0 2.0 3.0 1.0 10.0\nATOM 2 C C . GLY A 1 ? 2.0 3.0 1.0 10.0\n";
  EXPECT_EQ(error_for("nan.cif", cif),
            dir_ + "/nan.cif: atom 2 (C of GLY A/1) has a non-finite or malformed x coordinate");
  const std::string bad_number = head + "_atom_site.B_iso_or_equiv\n"
      "ATOM 1 C CA . GLY A 1 1.0 2.0x 3.0 1.0 10.0\n";
  EXPECT_EQ(error_for("letters.cif", bad_number),
            dir_ + "/letters.cif: atom 1 (CA of GLY A/1) has a non-finite or malformed y coordinate");
  const std::string no_b = head + "ATOM 1 C CA . GLY A 1 1.0 2.0 3.0 1.0\n";
  EXPECT_EQ(error_for("no_b.cif", no_b),
            dir_ + "/no_b.cif: no atoms read: the _atom_site table lacks _atom_site.B_iso_or_equiv");
}

TEST_F(BrokenInput, AbsurdCoordinates) {
  std::string bad = good_;
  bad.replace(46, 8, "     1e8");
  EXPECT_EQ(error_for("huge.pdb", bad),
            dir_ + "/huge.pdb:1: absurd z coordinate 1e8 A (columns 47-54): beyond 1e7 A, the file is corrupt");
}

TEST_F(BrokenInput, GzipProblems) {
  EXPECT_EQ(error_for("garbage.pdb.gz", "this is not gzip at all\n"),
            dir_ + "/garbage.pdb.gz: not gzip data, although the name ends in .gz");
  const char raw[] = "\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03 garbage garbage garbage";
  std::string junk(raw, sizeof(raw) - 1);
  std::string msg = error_for("junk.pdb.gz", junk);
  EXPECT_NE(msg.find(": corrupt gzip data (zlib: "), std::string::npos) << msg;
  std::string gz = slurp(structure_path("1CRN.cif.gz"));
  EXPECT_EQ(error_for("cut.cif.gz", gz.substr(0, gz.size() / 2)),
            dir_ + "/cut.cif.gz: truncated gzip data (the compressed stream ends early)");
}

TEST_F(BrokenInput, UnknownFormat) {
  EXPECT_EQ(error_for("water.xyz", "3\nwater\nO 0 0 0\nH 0.96 0 0\nH 0 0.96 0\n"),
            dir_ + "/water.xyz: unknown format: neither PDB (no PDB records such as ATOM or HEADER) "
                   "nor mmCIF (no data_ block)");
  EXPECT_EQ(error_for("binary.pdb", std::string("\x01\x02\0\x03" "ATOM", 8)),
            dir_ + "/binary.pdb: binary data (a NUL byte at offset 2), not a structure file");
  EXPECT_EQ(error_for("x.json", "{\"data_x\": 1}"),
            dir_ + "/x.json: unknown format: mmJSON is not supported (use PDB or mmCIF)");
}

TEST_F(BrokenInput, GemmiErrorsBecomeOneLine) {
  // gemmi's own check, reshaped from "Problem in line 3: MODEL without ENDMDL?".
  std::string text = "MODEL        1\n" + good_ + "MODEL        2\n" + good_;
  EXPECT_EQ(error_for("model.pdb", text), dir_ + "/model.pdb:3: MODEL without ENDMDL?");
  // A CIF syntax error (PEGTL names file, line and column).
  std::string msg = error_for("syntax.cif", "data_x\nloop_\n_a.b\n_a.c\n1 2 3\n");
  EXPECT_NE(msg.find("syntax.cif:"), std::string::npos) << msg;
  // A charge field gemmi would choke on, with our line number.
  std::string charge = good_.substr(0, good_.size() - 1) + "x9\n";
  EXPECT_EQ(error_for("charge.pdb", charge), dir_ + "/charge.pdb:1: malformed charge 'x9' (columns 79-80)");
}
