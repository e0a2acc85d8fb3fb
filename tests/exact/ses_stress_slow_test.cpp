// The SES stress corpus at full size: 10,000 random 14-atom clusters x 6 probes (1 - 8 A),
// 60,000 cases, 20 of them against the grid integration (the fast suite runs 500 seeds:
// tests/exact/ses_stress_test.cpp). About 2 minutes on 2 cores.
#include <gtest/gtest.h>

#include "tests/exact/ses_stress_support.h"

TEST(SesStressSlow, TenThousandRandomClusters) {
  EXPECT_EQ(ocular::test::run_random_clusters(10000, 3000), 60000u) << "every case sound, none refused";
}
