// Element table: Bondi radii of the common elements, gemmi's for the metals Bondi and
// Mantina lack, the documented fallbacks, Cordero covalent radii, Jmol colors, symbol
// lookup.
#include <gtest/gtest.h>

#include <gemmi/elem.hpp>

#include <string>

#include "common/chem/element_data.h"

using namespace ocular;

// Bondi 1964, Table I: H 1.20, C 1.70, N 1.55, O 1.52, S 1.80, P 1.80 A.
TEST(ElementData, BondiRadii) {
  EXPECT_FLOAT_EQ(element_info(1).vdw_radius_A, 1.20f);
  EXPECT_FLOAT_EQ(element_info(6).vdw_radius_A, 1.70f);
  EXPECT_FLOAT_EQ(element_info(7).vdw_radius_A, 1.55f);
  EXPECT_FLOAT_EQ(element_info(8).vdw_radius_A, 1.52f);
  EXPECT_FLOAT_EQ(element_info(16).vdw_radius_A, 1.80f);
  EXPECT_FLOAT_EQ(element_info(15).vdw_radius_A, 1.80f);
  for (int z : {1, 6, 7, 8, 15, 16, 17, 30, 34})
    EXPECT_STREQ(element_info(z).radius_source, "Bondi 1964") << z;
}

// Mantina 2009 for main-group elements Bondi lacks (Ca 2.31, B 1.92); the 2.0 A fallback
// only for unknown atoms (Z = 0) and the superheavy elements (Z > 103).
TEST(ElementData, MantinaAndFallbacks) {
  EXPECT_FLOAT_EQ(element_info(20).vdw_radius_A, 2.31f);
  EXPECT_STREQ(element_info(20).radius_source, "Mantina 2009");
  EXPECT_FLOAT_EQ(element_info(5).vdw_radius_A, 1.92f);
  EXPECT_STREQ(element_info(0).symbol, "X");
  EXPECT_FLOAT_EQ(element_info(0).vdw_radius_A, kFallbackVdwRadiusA);
  EXPECT_EQ(std::string(element_info(0).radius_source).rfind("fallback", 0), 0u);
  for (int z = 1; z <= 103; ++z)
    EXPECT_NE(std::string(element_info(z).radius_source).rfind("fallback", 0), 0u)
        << element_info(z).symbol << ": " << element_info(z).radius_source;
  for (int z = 104; z <= kMaxAtomicNumber; ++z) {
    EXPECT_FLOAT_EQ(element_info(z).vdw_radius_A, kFallbackVdwRadiusA) << z;
    EXPECT_EQ(std::string(element_info(z).radius_source).rfind("fallback", 0), 0u) << z;
  }
  EXPECT_EQ(&element_info(-1), &element_info(0));
  EXPECT_EQ(&element_info(119), &element_info(0));
  EXPECT_EQ(&element_info(1000), &element_info(0));
}

// Metals and the other elements neither Bondi nor Mantina list take gemmi's table, read
// here through gemmi itself (Fe 1.26, not the old 2.0 stand-in); Bondi's metals (Mg, Cu,
// Zn, ...) agree with gemmi. The one documented difference: Pt, Bondi 1964's 1.72 where
// gemmi has 1.75.
TEST(ElementData, MetalsFollowGemmi) {
  auto gemmi_r = [](int z) { return gemmi::vdw_radius(static_cast<gemmi::El>(z)); };
  for (const char* sym : {"Fe", "Zn", "Cu", "Mg", "Mn", "Co", "Ni", "Mo", "W", "V", "Cr", "Ti", "Sc", "Gd", "Eu",
                          "Yb", "Cd", "Hg", "Ca", "Na", "K"}) {
    const int z = element_from_symbol(sym);
    ASSERT_GT(z, 0) << sym;
    EXPECT_EQ(element_info(z).vdw_radius_A, gemmi_r(z)) << sym;
  }
  EXPECT_FLOAT_EQ(element_info(26).vdw_radius_A, 1.26f);  // and not 2.0
  for (int z = 1; z <= 103; ++z) {
    if (z == 78) continue;
    EXPECT_EQ(element_info(z).vdw_radius_A, gemmi_r(z)) << element_info(z).symbol;
  }
  EXPECT_FLOAT_EQ(element_info(78).vdw_radius_A, 1.72f);
  EXPECT_STREQ(element_info(78).radius_source, "Bondi 1964");
  EXPECT_NE(std::string(element_info(26).radius_source).find("gemmi"), std::string::npos);
  EXPECT_STREQ(element_info(30).radius_source, "Bondi 1964");  // Zn: Bondi's, equal to gemmi's
}

// Cordero 2008: H 0.31, C(sp3) 0.76, N 0.71, O 0.66, S 1.05, Fe (low spin) 1.32.
TEST(ElementData, CovalentRadii) {
  EXPECT_FLOAT_EQ(element_info(1).covalent_radius_A, 0.31f);
  EXPECT_FLOAT_EQ(element_info(6).covalent_radius_A, 0.76f);
  EXPECT_FLOAT_EQ(element_info(7).covalent_radius_A, 0.71f);
  EXPECT_FLOAT_EQ(element_info(8).covalent_radius_A, 0.66f);
  EXPECT_FLOAT_EQ(element_info(16).covalent_radius_A, 1.05f);
  EXPECT_FLOAT_EQ(element_info(26).covalent_radius_A, 1.32f);
}

// Jmol: C #909090, N #3050F8, O #FF0D0D, S #FFFF30, H #FFFFFF.
TEST(ElementData, CpkColors) {
  EXPECT_EQ(element_info(6).cpk_srgb, Rgb(144 / 255.f, 144 / 255.f, 144 / 255.f));
  EXPECT_EQ(element_info(7).cpk_srgb, Rgb(48 / 255.f, 80 / 255.f, 248 / 255.f));
  EXPECT_EQ(element_info(8).cpk_srgb, Rgb(1.f, 13 / 255.f, 13 / 255.f));
  EXPECT_EQ(element_info(16).cpk_srgb, Rgb(1.f, 1.f, 48 / 255.f));
  EXPECT_EQ(element_info(1).cpk_srgb, Rgb(1.f, 1.f, 1.f));
}

TEST(ElementData, WholeTableIsSane) {
  for (int z = 0; z <= kMaxAtomicNumber; ++z) {
    const ElementInfo& e = element_info(z);
    ASSERT_NE(e.symbol, nullptr);
    ASSERT_NE(e.radius_source, nullptr);
    EXPECT_GT(e.vdw_radius_A, 1.0f) << z;
    EXPECT_LT(e.vdw_radius_A, 3.6f) << z;
    EXPECT_GT(e.covalent_radius_A, 0.2f) << z;
    EXPECT_LT(e.covalent_radius_A, 2.7f) << z;
    for (float c : {e.cpk_srgb.r, e.cpk_srgb.g, e.cpk_srgb.b}) {
      EXPECT_GE(c, 0.f);
      EXPECT_LE(c, 1.f);
    }
    if (z > 0) {
      EXPECT_EQ(element_from_symbol(e.symbol), z) << e.symbol;
    }
  }
  EXPECT_STREQ(element_info(118).symbol, "Og");
  EXPECT_STREQ(element_info(26).symbol, "Fe");
}

TEST(ElementData, SymbolLookup) {
  EXPECT_EQ(element_from_symbol("C"), 6);
  EXPECT_EQ(element_from_symbol("c"), 6);
  EXPECT_EQ(element_from_symbol("FE"), 26);
  EXPECT_EQ(element_from_symbol("fe"), 26);
  EXPECT_EQ(element_from_symbol(" Fe "), 26);
  EXPECT_EQ(element_from_symbol("CA"), 20);  // calcium, not C-alpha
  EXPECT_EQ(element_from_symbol("D"), 1);
  EXPECT_EQ(element_from_symbol(""), 0);
  EXPECT_EQ(element_from_symbol("X"), 0);
  EXPECT_EQ(element_from_symbol("Qq"), 0);
  EXPECT_EQ(element_from_symbol("Carbon"), 0);
}
