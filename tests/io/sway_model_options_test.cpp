// Tests of sway_model_options.hpp: the checks of --nonlinear / --hoist-speed / --length-profile (and the
// Python keywords) in each front end's spelling, the model they build, and the rope checks.
#include "liftdyn/io/sway_model_options.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

std::string error_of(const SwayModelOptions& o, double T = 5.0) {
  try {
    o.check_rope(o.model(7.0), T);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SwayModelOptions, NoOptionIsPaperTwosModel) {
  EXPECT_FALSE(SwayModelOptions{}.any());
  EXPECT_FALSE(SwayModelOptions{}.model(7.0).has_value());
  EXPECT_EQ(error_of(SwayModelOptions{}), "");
}

TEST(SwayModelOptions, BuildsTheModelOfEachOption) {
  SwayModelOptions o;
  o.nonlinear = true;
  const std::optional<crane::SwayModel> nonlinear = o.model(7.0);
  ASSERT_TRUE(nonlinear);
  EXPECT_TRUE(nonlinear->nonlinear);
  EXPECT_TRUE(nonlinear->length.is_constant());
  EXPECT_DOUBLE_EQ(nonlinear->length.length(3.0), 7.0);
  o = {};
  o.hoist_speed = -0.5;
  const std::optional<crane::SwayModel> hoisted = o.model(7.0);
  ASSERT_TRUE(hoisted);
  EXPECT_FALSE(hoisted->nonlinear);
  EXPECT_DOUBLE_EQ(hoisted->length.length(2.0), 6.0);
  const std::string path = test::write_temp_file("t,L\n0,7\n10,5\n");
  o = {};
  o.length_profile = path;
  const std::optional<crane::SwayModel> profiled = o.model(7.0);
  ASSERT_TRUE(profiled);
  EXPECT_DOUBLE_EQ(profiled->length.length(5.0), 6.0);
  EXPECT_EQ(error_of(o, 10.0), "");
  EXPECT_EQ(error_of(o, 11.0),
            "length_profile " + path +
                " covers t = 0 .. 10 s, not the whole manoeuvre t = 0 .. 11 s (a profile is "
                "not extrapolated)");
  std::remove(path.c_str());
}

TEST(SwayModelOptions, ErrorsNameTheOptionInEachSpelling) {
  SwayModelOptions o;
  o.hoist_speed = 1000.0;
  EXPECT_EQ(error_of(o), "hoist_speed must be a finite speed of at most 100 m/s, got 1000");
  o.spelling = OptionSpelling::kFlag;
  EXPECT_EQ(error_of(o), "--hoist-speed must be a finite speed of at most 100 m/s, got 1000");
  o.hoist_speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(o), "--hoist-speed must be a finite speed of at most 100 m/s, got nan");
  o.hoist_speed = -100.0;  // the limit itself is accepted; the rope is then gone after 0.07 s
  EXPECT_EQ(error_of(o, 5.0), "--hoist-speed -100 m/s shortens the rope to -493 m within T = 5 s");
  o.hoist_speed = -1.0;
  EXPECT_EQ(error_of(o, 6.0), "");
  EXPECT_EQ(error_of(o, 7.0), "--hoist-speed -1 m/s shortens the rope to 0 m within T = 7 s");
  o.length_profile = "p.csv";
  EXPECT_EQ(error_of(o), "--hoist-speed and --length-profile exclude each other");
  o.hoist_speed.reset();
  o.length_profile = "";
  EXPECT_EQ(error_of(o), "--length-profile: the file name is empty");
  o.spelling = OptionSpelling::kKeyword;
  EXPECT_EQ(error_of(o), "length_profile: the file name is empty");
  o.length_profile = "/nonexistent/profile.csv";
  EXPECT_NE(error_of(o).find("/nonexistent/profile.csv"), std::string::npos);
}

}  // namespace
}  // namespace liftdyn
