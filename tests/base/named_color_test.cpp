// Color names (PyMOL's and X11's) and parse_color.
#include <gtest/gtest.h>

#include <string>

#include "common/base/color.h"
#include "common/base/error.h"

namespace ocular {
namespace {

TEST(NamedColor, PymolAndX11NamesNormalized) {
  Rgb c;
  ASSERT_TRUE(named_color_srgb("green", &c));  // PyMOL's green (X11 agrees; CSS's #008000 does not)
  EXPECT_EQ(c, Rgb(0, 1, 0));
  ASSERT_TRUE(named_color_srgb("grey", &c));   // PyMOL's 0.5, not X11's 190/255
  EXPECT_FLOAT_EQ(c.r, 0.5f);
  ASSERT_TRUE(named_color_srgb("skyblue", &c));  // PyMOL's slate-like sky blue
  EXPECT_FLOAT_EQ(c.r, 0.2f);
  EXPECT_FLOAT_EQ(c.b, 0.8f);
  for (const char* spelling : {"tv_red", "TV Red", "tv-red", "tvred"}) {
    ASSERT_TRUE(named_color_srgb(spelling, &c)) << spelling;
    EXPECT_EQ(c, Rgb(1.0f, 0.2f, 0.2f)) << spelling;
  }
  for (const char* spelling : {"alice blue", "AliceBlue", "aliceblue"}) {
    ASSERT_TRUE(named_color_srgb(spelling, &c)) << spelling;  // X11 only: 240 248 255
    EXPECT_NEAR(c.g, 248.0 / 255.0, 1e-6) << spelling;
  }
  ASSERT_TRUE(named_color_srgb("DarkSlateGray4", &c));  // X11 variants: 82 139 139
  EXPECT_NEAR(c.r, 82.0 / 255.0, 1e-6);
  for (const std::string& unknown : {std::string(), std::string("reddish"), std::string("transparent"),
                                     std::string("#ff0000"), std::string(200, 'a')})
    EXPECT_FALSE(named_color_srgb(unknown, &c)) << unknown;
}

TEST(NamedColor, ParseColorTakesHexAndNamesAsLinear) {
  EXPECT_EQ(parse_color("#ffffff", "here"), Rgb(1, 1, 1));
  EXPECT_EQ(parse_color("white", "here"), Rgb(1, 1, 1));
  const Rgb grey = parse_color("grey", "here");
  EXPECT_FLOAT_EQ(grey.r, srgb_to_linear(0.5f));
  try {
    parse_color("reddish", "--background");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--background: unknown color \"reddish\": expected an sRGB color \"#rrggbb\" or "
                                     "a PyMOL/X11 color name (docs/colors.md)");
  }
  EXPECT_THROW(parse_color("#12345", "x"), InputError);
}

}  // namespace
}  // namespace ocular
