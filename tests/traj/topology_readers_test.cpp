// GRO and PSF topology readers: the sample GRO against its PDB twin, AdK in OPLS-AA
// water (GRO) and AdK's CHARMM PSF against MDAnalysis, element guessing, detection by
// load_structure, and one-line "file:line:" errors for malformed lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/error.h"
#include "common/chem/element_data.h"
#include "common/chem/element_guess.h"
#include "common/chem/gro_reader.h"
#include "common/chem/psf_reader.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"
#include "tests/traj/python_oracle.h"

using namespace ocular;

namespace {

std::string traj_file(const std::string& f) { return test::scenes_dir() + "/trajectories/" + f; }

std::string gro_error(const std::string& text, int frame = 1) {
  try {
    read_gro(text, "t.gro", frame);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string psf_error(const std::string& text) {
  try {
    read_psf(text, "t.psf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Residue& residue_of(const Structure& s, size_t atom) { return s.residues[s.residue[atom]]; }

// A small GRO text of two residues (ALA, SOL) at %8.3f.
const char* kSmallGro =
    "small test t= 0.0\n"
    "    6\n"
    "    1ALA      N    1   1.000   2.000   3.000\n"
    "    1ALA     CA    2   1.100   2.000   3.000\n"
    "    1ALA      C    3   1.200   2.000   3.000\n"
    "    2SOL     OW    4   0.100   0.200   0.300\n"
    "    2SOL    HW1    5   0.110   0.200   0.300\n"
    "    2SOL     MW    6   0.105   0.200   0.300\n"
    "   5.00000   5.00000   5.00000\n";

}  // namespace

// ---- GRO ----

TEST(GroReader, SampleMatchesItsPdbTwin) {
  const Structure g = load_structure(traj_file("sampletrajectory.gro"));
  const Structure p = load_structure(traj_file("sampletrajectory.pdb"));
  ASSERT_EQ(g.atom_count(), 115u);
  ASSERT_EQ(p.atom_count(), 115u);
  EXPECT_EQ(g.source, traj_file("sampletrajectory.gro"));
  EXPECT_EQ(g.model, "1");
  EXPECT_EQ(g.residues.size(), p.residues.size());
  ASSERT_EQ(g.chains.size(), 1u);
  EXPECT_EQ(g.chains[0].name, "A");
  // The GRO's own atom numbers (not in order: "242ASP      C    7" is the third atom).
  EXPECT_EQ(g.serial[0], 1);
  EXPECT_EQ(g.serial[2], 7);
  EXPECT_EQ(g.serial[114], 115);
  for (size_t i = 0; i < 115; ++i) {
    EXPECT_EQ(g.atom_name[i], p.atom_name[i]) << i;
    EXPECT_EQ(residue_of(g, i).name, residue_of(p, i).name) << i;
    EXPECT_EQ(residue_of(g, i).seq_num, residue_of(p, i).seq_num) << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g.position[i][c], p.position[i][c], 0.01) << i;
    EXPECT_EQ(int(g.element[i]), int(p.element[i])) << i << " " << g.atom_name[i];  // the PDB's element column
    EXPECT_EQ(g.flags[i], p.flags[i]) << i;
    EXPECT_EQ(g.vdw_radius_A[i], p.vdw_radius_A[i]) << i;
    EXPECT_EQ(g.b_factor[i], 0.0f);
    EXPECT_EQ(g.occupancy[i], 1.0f);
    EXPECT_EQ(g.altloc[i], ' ');
  }
}

TEST(GroReader, AdkOplsaaMatchesMDAnalysis) {
  const std::string path = test::shared_trajectory_file("mdanalysis_adk_oplsaa/adk_oplsaa.gro");
  if (path.empty()) GTEST_SKIP() << "../shared/data/trajectories/mdanalysis_adk_oplsaa/adk_oplsaa.gro is absent";
  const Structure s = load_structure(path);
  ASSERT_EQ(s.atom_count(), 47681u);
  size_t water = 0, protein = 0, sodium = 0, virtual_sites = 0, hetero = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    water += (s.flags[i] & ATOM_WATER) != 0;
    protein += (s.flags[i] & ATOM_PROTEIN) != 0;
    hetero += (s.flags[i] & ATOM_HETERO) != 0;
    sodium += s.element[i] == 11;
    virtual_sites += s.element[i] == 0;
  }
  EXPECT_EQ(sodium, 4u);           // residues NA+
  EXPECT_EQ(virtual_sites, 11084u);  // TIP4P's MW
  EXPECT_EQ(hetero, water + sodium);
  const std::string py = test::python_with("MDAnalysis");
  if (py.empty()) GTEST_SKIP() << "no python3 with MDAnalysis";
  const std::string dir = test::make_temp_dir("gro_oracle");
  const char* script = R"PY(
import sys, json, warnings
warnings.filterwarnings("ignore")
import numpy as np
import MDAnalysis as mda
u = mda.Universe(sys.argv[1])
a = u.atoms
open("pos.bin", "wb").write(np.ascontiguousarray(a.positions, dtype=np.float32).tobytes())
json.dump({"n": len(a), "water": len(u.select_atoms("resname SOL")), "protein": len(u.select_atoms("protein")),
           "names": [str(x) for x in a.names], "resnames": [str(x) for x in a.resnames],
           "resids": [int(x) for x in a.resids]}, open("meta.json", "w"))
)PY";
  const test::PythonRun run = test::run_python(py, script, "'" + path + "'", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_whole_file(dir + "/meta.json"));
  const std::string bin = test::read_whole_file(dir + "/pos.bin");
  ASSERT_EQ(m["n"].get<size_t>(), s.atom_count());
  ASSERT_EQ(bin.size(), s.atom_count() * 12);
  EXPECT_EQ(water, m["water"].get<size_t>());
  EXPECT_EQ(protein, m["protein"].get<size_t>());
  size_t mismatches = 0;
  double worst = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    mismatches += s.atom_name[i] != m["names"][i].get<std::string>();
    mismatches += residue_of(s, i).name != m["resnames"][i].get<std::string>();
    mismatches += residue_of(s, i).seq_num != m["resids"][i].get<int>();
    float xyz[3];
    std::memcpy(xyz, bin.data() + 12 * i, 12);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(s.position[i][c] - double(xyz[c])));
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_LE(worst, 1e-4);
}

TEST(GroReader, FieldsFlagsAndElements) {
  const Structure s = read_gro(kSmallGro, "t.gro");
  ASSERT_EQ(s.atom_count(), 6u);
  ASSERT_EQ(s.residues.size(), 2u);
  EXPECT_EQ(s.residues[0].name, "ALA");
  EXPECT_EQ(s.residues[1].seq_num, 2);
  EXPECT_EQ(s.residues[1].first_atom, 3u);
  EXPECT_EQ(s.residues[1].atom_count, 3u);
  EXPECT_EQ(s.position[1].x, 11.0);
  EXPECT_NEAR(s.position[5].x, 1.05, 1e-12);
  EXPECT_EQ(s.element[1], 6);  // CA of an amino acid
  EXPECT_EQ(s.element[3], 8);
  EXPECT_EQ(s.element[4], 1);
  EXPECT_EQ(s.element[5], 0);  // MW: a virtual site
  EXPECT_EQ(s.flags[0], ATOM_PROTEIN);
  EXPECT_EQ(s.flags[3], ATOM_WATER | ATOM_HETERO);
  EXPECT_EQ(s.flags[4], ATOM_WATER | ATOM_HETERO | ATOM_HYDROGEN);
  EXPECT_EQ(s.serial[5], 6);
}

TEST(GroReader, HigherPrecisionAndVelocities) {
  const std::string text =
      "precise\n"
      "    2\n"
      "    1CA      CA    1   1.23456   2.34567   3.45678  0.1000  0.2000  0.3000\n"
      "    2NA+     NA    2  -1.00001 -12.00002 100.00003\n"
      "   1.0   1.0   1.0   0.0   0.0   0.5   0.0   0.5   0.5\n";
  const Structure s = read_gro(text, "p.gro");
  ASSERT_EQ(s.atom_count(), 2u);
  EXPECT_NEAR(s.position[0].x, 12.3456, 1e-9);
  EXPECT_NEAR(s.position[0].z, 34.5678, 1e-9);
  EXPECT_NEAR(s.position[1].y, -120.0002, 1e-9);
  EXPECT_NEAR(s.position[1].z, 1000.0003, 1e-9);
  EXPECT_EQ(s.element[0], 20);  // calcium: a one-atom residue
  EXPECT_EQ(s.element[1], 11);
  EXPECT_EQ(s.flags[0], ATOM_HETERO);
}

TEST(GroReader, MultiFrameFilesReadTheFrameAsked) {
  std::string two = kSmallGro;
  std::string second = kSmallGro;
  second.replace(second.find("1.000   2.000"), 5, "9.000");
  two += second + "\n";
  EXPECT_EQ(read_gro(two, "m.gro").position[0].x, 10.0);
  const Structure s2 = read_gro(two, "m.gro", 2);
  EXPECT_EQ(s2.position[0].x, 90.0);
  EXPECT_EQ(s2.model, "2");
  EXPECT_EQ(gro_error(two, 3), "t.gro: model 3 requested, but the file has 2 frames");
  EXPECT_EQ(gro_error(two, 0), "t.gro: model 0 requested (models count from 1)");
  LoadOptions opt;
  opt.model = 2;
  const std::string dir = test::make_temp_dir("gro_multi");
  test::write_file(dir + "/m.gro", two);
  EXPECT_EQ(load_structure(dir + "/m.gro", opt).position[0].x, 90.0);
}

TEST(GroReader, WrappedAtomNumbersGiveTheAtomsPosition) {
  // 100001 atoms: GROMACS writes atom 100000 as 0 and 100001 as 1.
  const size_t n = 100001;
  std::string text = "wrap\n" + std::to_string(n) + "\n";
  char line[64];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "%5dSOL  %5s%5d%8.3f%8.3f%8.3f\n", int((i / 3 + 1) % 100000),
                  i % 3 == 0 ? "OW" : "HW1", int((i + 1) % 100000), 0.1, 0.2, 0.3);
    text += line;
  }
  text += "   1   1   1\n";
  const Structure s = read_gro(text, "w.gro");
  ASSERT_EQ(s.atom_count(), n);
  EXPECT_EQ(s.serial[0], 1);
  EXPECT_EQ(s.serial[99999], 100000);
  EXPECT_EQ(s.serial[100000], 100001);
  EXPECT_EQ(s.residues.size(), (n + 2) / 3);
  // A number of its own is kept.
  const std::string own = "own\n    1\n    1SOL     OW   42   0.100   0.200   0.300\n   1   1   1\n";
  EXPECT_EQ(read_gro(own, "o.gro").serial[0], 42);
}

TEST(GroReader, MalformedFilesNameTheLine) {
  const std::string atom = "    1ALA      N    1   1.000   2.000   3.000\n";
  const std::string box = "   1.0   1.0   1.0\n";
  struct Case {
    std::string text, want;
  } cases[] = {
      {"", "t.gro: empty file (no atoms)"},
      {"title only\n", "t.gro:1: missing atom count (the file ends after the title line)"},
      {"t\n  x1\n" + atom + box, "t.gro:2: atom count 'x1' is not a whole number"},
      {"t\n  0\n" + box, "t.gro:2: no atoms (atom count 0)"},
      {"t\n 99999999999\n" + atom + box, "t.gro:2: atom count 99999999999 needs 99999999999 atom lines and a box line, but only 2 lines follow"},
      {"t\n  2\n" + atom + box, "t.gro:2: atom count 2 needs 2 atom lines and a box line, but only 2 lines follow"},
      {"t\n  1\n    1ALA      N    1   1.000   2.000\n" + box, "t.gro:3: no coordinates as GRO writes them"},
      {"t\n  2\n" + atom + "    1ALA      N    1   1.000   2.000   3.0\n" + box, "t.gro:4: truncated atom line (42 columns; x, y, z need columns 1-44)"},
      {"t\n  1\n    1ALA      N    1   1.000   2.0x0   3.000\n" + box, "t.gro:3: malformed y coordinate '2.0x0' (columns 29-36)"},
      {"t\n  2\n" + atom + "    1ALA      N    1   1.000     nan   3.000\n" + box, "t.gro:4: non-finite y coordinate 'nan' (columns 29-36)"},
      {"t\n  1\n    1ALA      N    1   1.000    inf.   3.000\n" + box, "t.gro:3: no coordinates"},
      {"t\n  2\n" + atom + "    1ALA      N    1   1.000  2.0e+7   3.000\n" + box, "t.gro:4: absurd y coordinate 2.0e+7 nm"},
      {"t\n  1\n    xALA      N    1   1.000   2.000   3.000\n" + box, "t.gro:3: malformed residue number 'x' (columns 1-5)"},
      {"t\n  1\n    1ALA           1   1.000   2.000   3.000\n" + box, "t.gro:3: missing atom name (columns 11-15)"},
      {"t\n  1\n" + atom + "\n", "t.gro:4: malformed box line '' (3 or 9 numbers, nm, expected after the atoms)"},
      {"t\n  1\n" + atom + "1 2\n", "t.gro:4: malformed box line '1 2'"},
      {"t\n  1\n" + atom + "1 2 x\n", "t.gro:4: malformed box line: 'x' is not a finite number"},
  };
  for (const Case& c : cases) {
    const std::string e = gro_error(c.text);
    EXPECT_EQ(e.rfind(c.want, 0), 0u) << "got:  " << e << "\nwant: " << c.want;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// ---- PSF ----

TEST(PsfReader, AdkMatchesMDAnalysis) {
  const std::string path = test::shared_trajectory_file("mdanalysis_adk_dims/adk.psf");
  if (path.empty()) GTEST_SKIP() << "../shared/data/trajectories/mdanalysis_adk_dims/adk.psf is absent";
  const Structure s = load_structure(path);
  ASSERT_EQ(s.atom_count(), 3341u);
  EXPECT_EQ(s.residues.size(), 214u);
  ASSERT_EQ(s.chains.size(), 1u);
  EXPECT_EQ(s.chains[0].name, "4AKE");
  for (size_t i = 0; i < s.atom_count(); ++i) {
    EXPECT_EQ(s.position[i].x, 0.0);
    EXPECT_TRUE(s.flags[i] & ATOM_PROTEIN) << i;
    // CHARMM protein names: the element is the first letter.
    EXPECT_EQ(std::string(element_info(s.element[i]).symbol), s.atom_name[i].substr(0, 1)) << i << " " << s.atom_name[i];
    EXPECT_EQ(s.serial[i], int(i + 1));
  }
  const std::string py = test::python_with("MDAnalysis");
  if (py.empty()) GTEST_SKIP() << "no python3 with MDAnalysis";
  const std::string dir = test::make_temp_dir("psf_oracle");
  const char* script = R"PY(
import sys, json, warnings
warnings.filterwarnings("ignore")
import MDAnalysis as mda
from MDAnalysis.topology.tables import masses as table
u = mda.Universe(sys.argv[1])
a = u.atoms
def element(m):
    best = min(table, key=lambda s: abs(table[s] - m))
    return best if abs(table[best] - m) <= 0.1 else ""
json.dump({"n": len(a), "names": [str(x) for x in a.names], "resnames": [str(x) for x in a.resnames],
           "resids": [int(x) for x in a.resids], "segids": [str(x) for x in a.segids],
           "elements": [element(float(m)) for m in a.masses]}, open("meta.json", "w"))
)PY";
  const test::PythonRun run = test::run_python(py, script, "'" + path + "'", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_whole_file(dir + "/meta.json"));
  ASSERT_EQ(m["n"].get<size_t>(), s.atom_count());
  size_t mismatches = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    const Residue& r = residue_of(s, i);
    mismatches += s.atom_name[i] != m["names"][i].get<std::string>();
    mismatches += r.name != m["resnames"][i].get<std::string>();
    mismatches += r.seq_num != m["resids"][i].get<int>();
    mismatches += s.chains[size_t(r.chain)].name != m["segids"][i].get<std::string>();
    std::string sym = element_info(s.element[i]).symbol;
    for (char& c : sym) c = char(std::toupper(static_cast<unsigned char>(c)));
    mismatches += sym != m["elements"][i].get<std::string>();
  }
  EXPECT_EQ(mismatches, 0u);
}

TEST(PsfReader, VariantsAndFields) {
  // Standard columns with a blank segid and an insertion code; then NAMD-style words.
  const std::string text =
      "PSF CMAP XPLOR\n\n"
      "       1 !NTITLE\n"
      "* test\n\n"
      "       6 !NATOM\n"
      "       1      12A  ALA  CA   CT1    0.070000       12.0110           0\n"
      "       2 PROT 12A  ALA  HA   HB1    0.090000       1.00800           0\n"
      "       3 ION  1    SOD  SOD  SOD    1.000000       22.9898           0\n"
      "4 WAT 7 TIP3 OH2 OT -0.834 15.9994 0\n"
      "5 WAT 7 TIP3 LP LP 0.0 0.0 0\n"
      "6 DRU 8 LIG DC1 DRUD 0.0 0.4 0\n"
      "\n       0 !NBOND: bonds\n";
  const Structure s = read_psf(text, "v.psf");
  ASSERT_EQ(s.atom_count(), 6u);
  ASSERT_EQ(s.chains.size(), 5u);
  EXPECT_EQ(s.chains[0].name, "A");  // blank segid
  EXPECT_EQ(s.chains[1].name, "PROT");
  EXPECT_EQ(residue_of(s, 0).seq_num, 12);
  EXPECT_EQ(residue_of(s, 0).icode, 'A');
  EXPECT_EQ(s.element[0], 6);
  EXPECT_EQ(s.element[1], 1);
  EXPECT_EQ(s.flags[1], ATOM_PROTEIN | ATOM_HYDROGEN);
  EXPECT_EQ(s.element[2], 11);
  EXPECT_EQ(s.flags[2], ATOM_HETERO);
  EXPECT_EQ(s.element[3], 8);
  EXPECT_EQ(s.flags[3], ATOM_WATER | ATOM_HETERO);
  EXPECT_EQ(s.element[4], 0);  // lone pair, mass 0
  EXPECT_EQ(s.element[5], 0);  // Drude particle, mass 0.4
  EXPECT_EQ(s.serial[5], 6);
  // EXT columns.
  const std::string ext =
      "PSF EXT\n\n         0 !NTITLE\n\n         1 !NATOM\n"
      "         1 SEGMENTA 1000     ARG      NH1      NC2     -0.800000       14.0070           0\n";
  const Structure e = read_psf(ext, "e.psf");
  EXPECT_EQ(e.chains[0].name, "SEGMENTA");
  EXPECT_EQ(e.residues[0].seq_num, 1000);
  EXPECT_EQ(e.element[0], 7);
  // No masses at all: names decide.
  const Structure z = read_psf("PSF\n\n 1 !NTITLE\n* t\n 2 !NATOM\n 1 P 1 ALA CA C 0 0 0\n 2 P 1 ALA O O 0 0 0\n", "z.psf");
  EXPECT_EQ(z.element[0], 6);
  EXPECT_EQ(z.element[1], 8);
}

TEST(PsfReader, MalformedFilesNameTheLine) {
  const std::string head = "PSF\n\n       1 !NTITLE\n* t\n\n";
  const std::string atom = "       1 P    1    ALA  CA   CT1    0.070000       12.0110           0\n";
  struct Case {
    std::string text, want;
  } cases[] = {
      {"", "t.psf: empty file (no atoms)"},
      {"PDF\n", "t.psf:1: not a PSF file"},
      {"PSF\n", "t.psf: no !NATOM section (the file ends after its header)"},
      {"PSF\n\n 5 !NTITLE\n* t\n", "t.psf:3: !NTITLE says 5 title lines, but only 1 lines follow"},
      {head + " 1 !NBOND\n", "t.psf:6: expected the !NATOM section (\"<count> !NATOM\"), found '1 !NBOND'"},
      {head + " 0 !NATOM\n", "t.psf:6: no atoms (!NATOM 0)"},
      {head + " 3 !NATOM\n" + atom, "t.psf:6: !NATOM says 3 atoms, but only 1 lines follow"},
      {head + " 99999999999999 !NATOM\n" + atom, "t.psf:6: !NATOM says 99999999999999 atoms"},
      {head + " 2 !NATOM\n" + atom + "\n\n", "t.psf:8: blank line where atom 2 of 2 was expected"},
      {head + " 1 !NATOM\n 1 P 1 ALA CA\n", "t.psf:7: malformed atom line: 5 fields"},
      {head + " 1 !NATOM\n 1 P 1 ALA CA CT1 0.07 heavy 0\n", "t.psf:7: malformed atom line: mass 'heavy' is not a number"},
      {head + " 1 !NATOM\n 1 P x1 ALA CA CT1 0.07 12.0 0\n", "t.psf:7: malformed atom line: residue id 'x1'"},
      {head + " 1 !NATOM\n 1 P 1 ALA CA CT1 0.07 -12.0 0\n", "t.psf:7: malformed atom line: negative mass '-12.0'"},
      {head + " 1 !NATOM\n 1 P 1 ALA CA CT1 nan 12.0 0\n", "t.psf:7: malformed atom line: charge 'nan' is not a number"},
  };
  for (const Case& c : cases) {
    const std::string e = psf_error(c.text);
    EXPECT_EQ(e.rfind(c.want, 0), 0u) << "got:  " << e << "\nwant: " << c.want;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// ---- detection and element rules ----

TEST(GroPsfDetection, LoadStructureTellsGroPsfAndPdbApart) {
  EXPECT_TRUE(looks_like_gro(kSmallGro));
  EXPECT_FALSE(looks_like_psf(kSmallGro));
  EXPECT_TRUE(looks_like_psf("\n  PSF EXT CMAP\n"));
  EXPECT_FALSE(looks_like_gro("HEADER x\nATOM      1  N   ASP   242      42.350  51.100  25.530  1.00  0.00           N\n"));
  const Structure m = load_structure_from_memory(kSmallGro, "mem.gro");
  EXPECT_EQ(m.atom_count(), 6u);
  const std::string pdb = test::read_whole_file(traj_file("sampletrajectory.pdb"));
  EXPECT_FALSE(looks_like_gro(pdb));
  EXPECT_FALSE(looks_like_psf(pdb));
  const std::string dir = test::make_temp_dir("topo_detect");
  test::write_file(dir + "/noext", "PSF\n\n 1 !NTITLE\n* t\n 1 !NATOM\n 1 P 1 ALA CA C 0 12.011 0\n");
  EXPECT_EQ(load_structure(dir + "/noext").atom_count(), 1u);
  LoadOptions opt;
  opt.model = 2;
  try {
    load_structure(dir + "/noext", opt);
    ADD_FAILURE() << "model 2 of a PSF";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a PSF file has 1 model"), std::string::npos) << e.what();
  }
  // A GRO file whose title is a PDB record name stays GRO.
  std::string titled = kSmallGro;
  titled.replace(0, titled.find('\n'), "REMARK generated");
  EXPECT_EQ(load_structure_from_memory(titled, "r.gro").atom_count(), 6u);
}

TEST(GroPsfElementGuess, NamesMassesAndContext) {
  using RC = ResidueClass;
  EXPECT_EQ(element_from_atom_name("CA", "ALA", RC::Protein, 10), 6);
  EXPECT_EQ(element_from_atom_name("1HB", "ALA", RC::Protein, 10), 1);
  EXPECT_EQ(element_from_atom_name("SE", "MSE", RC::Protein, 10), 34);
  EXPECT_EQ(element_from_atom_name("CA", "CA", RC::Other, 1), 20);
  EXPECT_EQ(element_from_atom_name("NA", "NA+", RC::Other, 1), 11);
  EXPECT_EQ(element_from_atom_name("CL", "CL-", RC::Other, 1), 17);
  EXPECT_EQ(element_from_atom_name("SOD", "SOD", RC::Other, 1), 11);
  EXPECT_EQ(element_from_atom_name("ZN", "ZN2", RC::Other, 1), 30);
  EXPECT_EQ(element_from_atom_name("OW", "SOL", RC::Water, 4), 8);
  EXPECT_EQ(element_from_atom_name("HW2", "SOL", RC::Water, 4), 1);
  EXPECT_EQ(element_from_atom_name("MW", "SOL", RC::Water, 4), 0);
  EXPECT_EQ(element_from_atom_name("CL1", "LIG", RC::Other, 20), 17);
  EXPECT_EQ(element_from_atom_name("FE", "HEM", RC::Other, 40), 26);
  EXPECT_EQ(element_from_atom_name("C12", "POPC", RC::Other, 130), 6);
  EXPECT_EQ(element_from_atom_name("XX", "LIG", RC::Other, 3), 0);
  EXPECT_EQ(element_from_mass(1.008), 1);
  EXPECT_EQ(element_from_mass(12.011), 6);
  EXPECT_EQ(element_from_mass(32.06), 16);
  EXPECT_EQ(element_from_mass(40.08), 20);
  EXPECT_EQ(element_from_mass(22.98977), 11);
  EXPECT_EQ(element_from_mass(3.024), 0);  // a repartitioned hydrogen: names decide
  EXPECT_EQ(element_from_mass(0.4), 0);
  EXPECT_EQ(element_from_mass(std::nan("")), 0);
}

// Random damage to GRO and PSF text: every outcome is a Structure or a one-line
// InputError naming the file.
TEST(GroPsfDetection, RandomDamageGivesInputErrorsOnly) {
  const std::string gro = test::read_whole_file(traj_file("sampletrajectory.gro"));
  const std::string psf =
      "PSF EXT CMAP\n\n         1 !NTITLE\n* t\n\n         3 !NATOM\n"
      "         1 SEGA     1        ALA      N        NH3     -0.300000       14.0070           0\n"
      "         2 SEGA     1        ALA      CA       CT1      0.210000       12.0110           0\n"
      "         3 SEGA     2A       SOD      SOD      SOD      1.000000       22.9898           0\n"
      "\n         0 !NBOND: bonds\n";
  std::mt19937 rng(4242);
  const char alphabet[] = " .-+0123456789eEnaAxX!\n\r\t";
  size_t errors = 0, read = 0;
  for (const std::string* base : {&gro, &psf}) {
    for (int iter = 0; iter < 1500; ++iter) {
      std::string t = *base;
      const int edits = 1 + int(rng() % 3);
      for (int i = 0; i < edits; ++i) {
        const size_t at = rng() % t.size();
        switch (rng() % 3) {
          case 0: t[at] = alphabet[rng() % (sizeof alphabet - 1)]; break;
          case 1: t.erase(at, 1 + rng() % 8); break;
          default: t.insert(at, 1, alphabet[rng() % (sizeof alphabet - 1)]); break;
        }
        if (t.empty()) t = "x";
      }
      try {
        const Structure s = load_structure_from_memory(t, "d.txt");
        ASSERT_EQ(s.element.size(), s.atom_count());
        ASSERT_EQ(s.serial.size(), s.atom_count());
        ++read;
      } catch (const InputError& e) {
        ++errors;
        ASSERT_EQ(std::string(e.what()).rfind("d.txt", 0), 0u) << e.what();
        ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      }
    }
  }
  EXPECT_GT(errors, 0u);
  EXPECT_GT(read, 0u);
}
