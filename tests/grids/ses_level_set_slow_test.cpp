// The exact SES against the OpenVDB level set on a protein with hydrogens (slow: two level
// sets of 641 atoms, the finer at 0.125 A, about 14 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/chem/structure_io.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/grids/ses_level_set.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

double rel(double x, double ref) { return x / ref - 1; }

TEST(SesLevelSetSlow, ProtonatedCrambinMeetsTheExactSes) {
  // Issue 12's cross-check on a structure with hydrogens (scenes/structures/1crn_h.pdb,
  // probe 1.4 A): the exact area against the level set's area extrapolated to voxel 0
  // (first order on proteins, see cpu_ref/grids/ses_level_set.h: A0 = 2 A(h/2) - A(h)),
  // and the exact volume against the level set's volume, extrapolated the same way.
  // Measured: area +1.0e-3, volume +4.1e-4 (at 0.125 A alone: -1.1e-2 and +6.4e-3).
  Structure st = load_structure(test::scenes_dir() + "/structures/1crn_h.pdb");
  std::vector<double> r(st.vdw_radius_A.begin(), st.vdw_radius_A.end());
  const SesArea exact = ses_area(st.position, r, 1.4);
  const SesLevelSet c = ses_level_set(st.position, r, 1.4, 0.25);
  const SesLevelSet f = ses_level_set(st.position, r, 1.4, 0.125);
  const double a0 = 2 * f.area_A2 - c.area_A2, v0 = 2 * f.volume_A3 - c.volume_A3;
  std::printf("1crn_h: exact %.3f A2 %.3f A3; level set %.3f, %.3f -> %.3f A2 (%+.2e); volume %.3f, %.3f -> %.3f "
              "(%+.2e), %.1f + %.1f s\n",
              exact.total_A2, exact.volume_A3, c.area_A2, f.area_A2, a0, rel(a0, exact.total_A2), c.volume_A3,
              f.volume_A3, v0, rel(v0, exact.volume_A3), c.seconds, f.seconds);
  EXPECT_LT(std::fabs(rel(a0, exact.total_A2)), 5e-3);
  EXPECT_LT(std::fabs(rel(v0, exact.volume_A3)), 2e-3);
}

}  // namespace
}  // namespace ocular
