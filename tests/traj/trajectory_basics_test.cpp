// Frame ranges, the rigid superposition against closed forms, multi-model PDB frames and
// the format detection.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "common/traj/frame_range.h"
#include "common/traj/pbc_unwrap.h"
#include "common/traj/pdb_models_reader.h"
#include "common/traj/superposition.h"
#include "common/traj/trajectory.h"
#include "common/traj/trajectory_format.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

std::vector<size_t> frames(const std::string& text, size_t count) {
  return frames_in(parse_frame_range(text, "--frames"), count, "--frames");
}

TEST(FrameRange, SlicesAreZeroBasedAndEndExclusive) {
  EXPECT_EQ(frames("0:3", 10), (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(frames("2:9:3", 10), (std::vector<size_t>{2, 5, 8}));
  EXPECT_EQ(frames("7:", 10), (std::vector<size_t>{7, 8, 9}));
  EXPECT_EQ(frames(":2", 10), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(frames("::4", 10), (std::vector<size_t>{0, 4, 8}));
  EXPECT_EQ(frames("5", 10), (std::vector<size_t>{5}));
  EXPECT_EQ(frames("0:10", 10).size(), 10u);
  EXPECT_EQ(to_string(parse_frame_range("3:8:2", "x")), "3:8:2");
  EXPECT_EQ(to_string(parse_frame_range("3:", "x")), "3:");
}

TEST(FrameRange, BadSpellingsAndRangesOutsideTheFileAreRefused) {
  for (const char* bad : {"", "a:b", "-1:3", "3:3", "5:2", "0:4:0", "1:2:3:4", "1.5:3", "1e3", " 1:2", "99999999999999:"})
    EXPECT_THROW(parse_frame_range(bad, "--frames"), InputError) << bad;
  try {
    frames("0:11", 10);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 10 frames"), std::string::npos) << e.what();
  }
  EXPECT_THROW(frames("10:", 10), InputError);
  EXPECT_THROW(frames("0:", 0), InputError);
}

Vec3d rotate_about(const Vec3d& axis, double angle, const Vec3d& p) {  // Rodrigues
  const Vec3d k = normalize(axis);
  return p * std::cos(angle) + cross(k, p) * std::sin(angle) + k * (dot(k, p) * (1 - std::cos(angle)));
}

TEST(Superposition, RecoversAKnownRotationAndTranslation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Vec3d> ref, mob;
  for (int i = 0; i < 50; ++i) ref.push_back({u(rng), u(rng), u(rng)});
  const Vec3d axis{0.3, -0.5, 0.8}, shift{100, -40, 7};
  for (const Vec3d& p : ref) mob.push_back(rotate_about(axis, 2.1, p) + shift);
  const Superposition s = superpose(mob, ref);
  EXPECT_NEAR(s.rmsd_A, 0, 1e-9);
  for (size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(length(s.apply(mob[i]) - ref[i]), 0, 1e-9);
  // The quaternion is the inverse rotation: angle 2.1 about -axis (or 2 pi - 2.1 about axis).
  EXPECT_NEAR(2 * std::acos(std::min(1.0, s.rotation[0])), 2.1, 1e-9);
}

TEST(Superposition, RmsdOfNoisyCopiesMatchesTheDirectRmsdAfterTheFit) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3d> ref, mob;
  for (int i = 0; i < 200; ++i) ref.push_back({5 * g(rng), 5 * g(rng), 5 * g(rng)});
  for (const Vec3d& p : ref) mob.push_back(rotate_about({1, 1, 0}, -0.7, p) + Vec3d{g(rng), g(rng), g(rng)} * 0.3);
  const Superposition s = superpose(mob, ref);
  std::vector<Vec3d> fitted;
  for (const Vec3d& p : mob) fitted.push_back(s.apply(p));
  EXPECT_NEAR(s.rmsd_A, rmsd_A(fitted, ref), 1e-9);
  EXPECT_GT(s.rmsd_A, 0.3);  // three noisy axes of 0.3 A: about 0.52 A
  EXPECT_LT(s.rmsd_A, 0.7);
  // No other rotation does better: small perturbations of the fit only raise the RMSD.
  for (double eps : {1e-3, -1e-3}) {
    std::vector<Vec3d> moved;
    for (const Vec3d& p : fitted) moved.push_back(rotate_about({0.2, 0.9, -0.4}, eps, p - s.reference_center) + s.reference_center);
    EXPECT_GT(rmsd_A(moved, ref), s.rmsd_A);
  }
}

TEST(Superposition, MirrorImageIsNotReflected) {
  // A chiral set and its mirror: the best proper rotation leaves a non-zero RMSD.
  const std::vector<Vec3d> ref{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  std::vector<Vec3d> mirror;
  for (const Vec3d& p : ref) mirror.push_back({-p.x, p.y, p.z});
  const Superposition s = superpose(mirror, ref);
  EXPECT_GT(s.rmsd_A, 0.1);
  const double w = s.rotation[0], x = s.rotation[1], y = s.rotation[2], z = s.rotation[3];
  EXPECT_NEAR(w * w + x * x + y * y + z * z, 1, 1e-12);
}

TEST(Superposition, DegenerateAndBadInputs) {
  const Superposition one = superpose({{5, 5, 5}}, {{1, 2, 3}});
  EXPECT_NEAR(one.rmsd_A, 0, 1e-12);
  EXPECT_NEAR(length(one.apply({5, 5, 5}) - Vec3d{1, 2, 3}), 0, 1e-12);
  const std::vector<Vec3d> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_NEAR(superpose(line, line).rmsd_A, 0, 1e-9);
  EXPECT_THROW(superpose({}, {}), InputError);
  EXPECT_THROW(superpose({{0, 0, 0}}, {{0, 0, 0}, {1, 1, 1}}), InputError);
  EXPECT_THROW(superpose({{NAN, 0, 0}}, {{0, 0, 0}}), InputError);
  EXPECT_THROW(superpose({{0, 0, 0}}, {{0, 0, 0}}, {0.0}), InputError);
}

// A two-model PDB written from the sample: model 2 is model 1 shifted by (1, 2, 3) A.
std::string two_model_pdb(const std::string& dir) {
  std::ifstream in(test::scenes_dir() + "/trajectories/sampletrajectory.pdb");
  std::string line, atoms, shifted;
  while (std::getline(in, line)) {
    if (line.compare(0, 4, "ATOM") != 0 && line.compare(0, 6, "HETATM") != 0) continue;
    atoms += line + "\n";
    char buf[32];
    std::string l = line;
    std::snprintf(buf, sizeof buf, "%8.3f%8.3f%8.3f", std::stod(line.substr(30, 8)) + 1,
                  std::stod(line.substr(38, 8)) + 2, std::stod(line.substr(46, 8)) + 3);
    l.replace(30, 24, buf);
    shifted += l + "\n";
  }
  const std::string path = dir + "/two.pdb";
  test::write_file(path, "MODEL        1\n" + atoms + "ENDMDL\nMODEL        2\n" + shifted + "ENDMDL\nEND\n");
  return path;
}

TEST(PdbModels, EachModelIsAFrameInTheTopologysOrder) {
  const std::string dir = test::make_temp_dir("pdb_models");
  const std::string path = two_model_pdb(dir);
  EXPECT_EQ(detect_trajectory_format(path), TrajectoryFormat::Pdb);
  std::unique_ptr<TrajectoryReader> r = open_trajectory(path);
  EXPECT_STREQ(r->format(), "pdb");
  ASSERT_EQ(r->frame_count(), 2u);
  const Structure top = load_structure(path);
  ASSERT_EQ(r->atom_count(), top.atom_count());
  TrajectoryFrame f0, f1;
  r->read_frame(1, &f1);
  r->read_frame(0, &f0);
  for (size_t i = 0; i < top.atom_count(); ++i) {
    EXPECT_NEAR(length(f0.position_A[i] - top.position[i]), 0, 1e-9);
    EXPECT_NEAR(length(f1.position_A[i] - (top.position[i] + Vec3d{1, 2, 3})), 0, 1e-6);
  }
  EXPECT_THROW(r->read_frame(2, &f0), InputError);
}

TEST(PdbModels, ModelsWithDifferentAtomCountsAreRefused) {
  const std::string dir = test::make_temp_dir("pdb_models_bad");
  test::write_file(dir + "/bad.pdb",
                   "MODEL        1\n"
                   "ATOM      1  CA  ALA A   1       0.000   0.000   0.000  1.00  0.00           C\n"
                   "ATOM      2  CA  ALA A   2       3.800   0.000   0.000  1.00  0.00           C\n"
                   "ENDMDL\nMODEL        2\n"
                   "ATOM      1  CA  ALA A   1       0.000   0.000   0.000  1.00  0.00           C\n"
                   "ENDMDL\n");
  std::unique_ptr<TrajectoryReader> r = open_trajectory(dir + "/bad.pdb");
  TrajectoryFrame f;
  try {
    r->read_frame(1, &f);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 1"), std::string::npos) << e.what();
  }
}

TEST(TrajectoryFormat, ToldByContentNotName) {
  const unsigned char xtc[] = {0, 0, 0x07, 0xcb, 0, 0, 0, 1};
  const unsigned char trr[] = {0, 0, 0x07, 0xc9, 0, 0, 0, 1};
  const unsigned char dcd_le[] = {84, 0, 0, 0, 'C', 'O', 'R', 'D'};
  const unsigned char dcd_be[] = {0, 0, 0, 84, 'C', 'O', 'R', 'D'};
  const unsigned char text[] = {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o'};
  EXPECT_EQ(detect_trajectory_format_from_bytes(xtc, sizeof xtc), TrajectoryFormat::Xtc);
  EXPECT_EQ(detect_trajectory_format_from_bytes(trr, sizeof trr), TrajectoryFormat::Trr);
  EXPECT_EQ(detect_trajectory_format_from_bytes(dcd_le, sizeof dcd_le), TrajectoryFormat::Dcd);
  EXPECT_EQ(detect_trajectory_format_from_bytes(dcd_be, sizeof dcd_be), TrajectoryFormat::Dcd);
  EXPECT_EQ(detect_trajectory_format_from_bytes(text, sizeof text), TrajectoryFormat::Unknown);
  EXPECT_EQ(detect_trajectory_format(test::scenes_dir() + "/trajectories/sampletrajectory.xtc"), TrajectoryFormat::Xtc);
  EXPECT_EQ(detect_trajectory_format(test::scenes_dir() + "/trajectories/sampletrajectory.dcd"), TrajectoryFormat::Dcd);
  const std::string dir = test::make_temp_dir("traj_format");
  test::write_file(dir + "/x.xtc", "not a trajectory at all\n");
  EXPECT_THROW(open_trajectory(dir + "/x.xtc"), InputError);
  EXPECT_THROW(open_trajectory(dir + "/missing.dcd"), InputError);
}

// A rhombic dodecahedron (xy-square), GROMACS's triclinic form, 30 A.
UnitCell dodecahedron(double d) {
  return {{d, 0, 0}, {0, d, 0}, {d / 2, d / 2, d * std::sqrt(0.5)}};
}

TEST(PbcUnwrap, AChainSplitAcrossATriclinicBoxIsMadeWholeAgain) {
  // Ten carbon atoms 1.5 A apart along a diagonal, one residue each, one chain: bonded in a
  // line. Wrapped atom by atom into the box, the line breaks; unwrapped, every bond is 1.5 A.
  Structure s = load_structure_from_memory(
      [] {
        std::string t;
        for (int i = 0; i < 10; ++i) {
          char line[96];
          std::snprintf(line, sizeof line, "ATOM  %5d  C   UNK A%4d    %8.3f%8.3f%8.3f  1.00  0.00           C\n",
                        i + 1, i + 1, 0.0, 0.0, 0.0);
          t += line;
        }
        return t;
      }(),
      "chain");
  const UnitCell box = dodecahedron(30);
  std::vector<Vec3d> whole;
  for (int i = 0; i < 10; ++i) whole.push_back(Vec3d{24, 25, 19} + Vec3d{0.9, 0.9, 0.7} * (1.5 / std::sqrt(0.9 * 0.9 * 2 + 0.49)) * double(i));
  // Wrap each atom into the unit cell (fractional coordinates in [0, 1)).
  std::vector<Vec3d> wrapped;
  for (Vec3d p : whole) {
    p -= box.c * std::floor(p.z / box.c.z);
    p -= box.b * std::floor(p.y / box.b.y);
    p -= box.a * std::floor(p.x / box.a.x);
    wrapped.push_back(p);
  }
  bool broken = false;
  for (int i = 1; i < 10; ++i) broken = broken || length(wrapped[i] - wrapped[i - 1]) > 2;
  ASSERT_TRUE(broken) << "the test chain must cross the box";
  const PbcUnwrapper u(s, box, wrapped);
  EXPECT_EQ(u.molecule_count(), 1u);
  EXPECT_EQ(u.bond_count(), 9u);
  std::vector<Vec3d> p = wrapped;
  u.unwrap(box, &p);
  for (int i = 1; i < 10; ++i) EXPECT_NEAR(length(p[i] - p[i - 1]), 1.5, 1e-9) << i;
  // Whole up to one lattice translation: the shape is the original's.
  const Vec3d shift = p[0] - whole[0];
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(length(p[i] - whole[i] - shift), 0, 1e-9);
  // A box of zeros is refused.
  EXPECT_THROW(u.unwrap(UnitCell{}, &p), InputError);
}

TEST(PbcUnwrap, MinimumImageIsTheNearestLatticeImage) {
  const UnitCell box = dodecahedron(40);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-60, 60);
  for (int t = 0; t < 200; ++t) {
    const Vec3d d{u(rng), u(rng), u(rng)};
    const Vec3d m = minimum_image(d, box);
    // m differs from d by a lattice vector, and no lattice neighbour of m is shorter by much
    // (the reduction is exact for short vectors; for long ones it stays within the cell).
    EXPECT_LE(length(m), 40 * std::sqrt(3.0));
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) {
          const Vec3d alt = m + box.a * double(i) + box.b * double(j) + box.c * double(k);
          if (length(m) < 15) {
            EXPECT_GE(length(alt) + 1e-9, length(m));
          }
        }
  }
}

}  // namespace
}  // namespace ocular
