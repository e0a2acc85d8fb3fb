// PyMOL as the SES peer (validate/areas/pymol_peer.h): it must see the radii we give it. One
// atom: its SES is the sphere, so PyMOL's mesh area must be 4 pi r^2 less its mesh error (an
// inscribed mesh: below, by 7 % at surface_quality 0);
// crambin: its SES mesh within 10 % of the exact area, and its dot area (get_area with
// dot_solvent off) is the van der Waals area, within 1 % of the exact one. Skips when PyMOL
// is not installed (scripts/install-deps.sh installs it).
#include <gtest/gtest.h>

#include <cmath>

#include "common/chem/element_data.h"
#include "common/chem/protor_radii.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"
#include "validate/areas/pymol_peer.h"

namespace ocular {
namespace {

TEST(PymolPeer, OneAtomIsItsSphere) {
  if (validate::pymol_python().empty()) GTEST_SKIP() << "PyMOL is not installed";
  for (double r : {1.5, 2.5}) {
    const validate::PymolSesResult pm = validate::pymol_ses_area({{1, 2, 3}}, {r}, {"C"}, 1.4, 0);
    ASSERT_TRUE(pm.ok) << pm.note;
    const double exact = 4 * 3.14159265358979 * r * r;
    // Its mesh at the default quality is a coarse inscribed polyhedron: 7 % under (measured).
    EXPECT_LT(pm.mesh_area_A2, exact) << r;
    EXPECT_GT(pm.mesh_area_A2, 0.88 * exact) << r;
    EXPECT_NEAR(pm.dots_area_A2, exact, 0.02 * exact) << r;
    EXPECT_GT(pm.mesh_triangles, 50u);
    EXPECT_GT(pm.mesh_time_s, 0);
  }
}

TEST(PymolPeer, CrambinSesAndVdwAreas) {
  if (validate::pymol_python().empty()) GTEST_SKIP() << "PyMOL is not installed";
  Structure s = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  const ProtorAtoms atoms = protor_atoms(s);
  const std::vector<Vec3d>& c = atoms.centers;
  const std::vector<double>& r = atoms.radii_A;
  std::vector<std::string> el;
  for (uint32_t i : atoms.index) el.push_back(element_info(s.element[i]).symbol);
  const validate::PymolSesResult pm = validate::pymol_ses_area(c, r, el, 1.4, 0);
  ASSERT_TRUE(pm.ok) << pm.note;
  const double ses = ses_area(c, r, 1.4).total_A2, vdw = sphere_union_area(c, r).total_A2;
  EXPECT_NEAR(pm.mesh_area_A2, ses, 0.10 * ses);
  EXPECT_NEAR(pm.dots_area_A2, vdw, 0.01 * vdw);
  // A different probe must change PyMOL's answer (the probe reaches it).
  const validate::PymolSesResult big = validate::pymol_ses_area(c, r, el, 3.0, 0);
  ASSERT_TRUE(big.ok) << big.note;
  EXPECT_LT(big.mesh_area_A2, pm.mesh_area_A2 * 0.97);
}

}  // namespace
}  // namespace ocular
