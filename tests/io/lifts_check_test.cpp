// Tests of lifts_check.hpp: the --damping-ratio rule on every lift, the published keys of a table and
// the warnings of an undamped lift in each front end's spelling.
#include "liftdyn/io/lifts_check.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "liftdyn/shiplift/modal_damping.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

const std::string kHeader = "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3";
const std::string kParameters =
    "36.2,71,2.5,1.075e6,1.075e6,1.05e7,1.05e7,9.2e8,5.97e8,4.77e9,3e7,1.5e9,2.07,2,4";

LiftTable two_lifts() {
  std::istringstream in(kHeader + ",pub_a_cr,pub_n\n" + "Undamped," + kParameters + ",0,0,0,18.7,\n" +
                        "# a comment\nDamped," + kParameters + ",1e6,1e6,1e3,,1.9\n");
  return parse_lift_table(in, "lifts.csv");
}

TEST(LiftsCheck, DampingRatioReplacesEveryLiftsGammas) {
  const LiftTable table = two_lifts();
  EXPECT_EQ(with_damping_ratio(table, std::nullopt).lifts[1].parameters.gamma1, 1e6);
  const LiftTable damped = with_damping_ratio(table, 0.05);
  ASSERT_EQ(damped.lifts.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const LiftParameters expected = with_modal_damping(table.lifts[k].parameters, 0.05);
    EXPECT_EQ(damped.lifts[k].parameters.gamma1, expected.gamma1);
    EXPECT_EQ(damped.lifts[k].parameters.gamma3, expected.gamma3);
    EXPECT_GT(damped.lifts[k].parameters.gamma2, 0.0);
  }
  EXPECT_THROW((void)with_damping_ratio(table, -1.0), std::invalid_argument);
}

TEST(LiftsCheck, PublishedKeysOfAnyRow) {
  EXPECT_EQ(published_keys(two_lifts()), (std::set<std::string>{"a_cr", "n"}));
  EXPECT_EQ(published_keys(test::bundled_lifts()).count("a_dprime"), 1u);
}

TEST(LiftsCheck, UndampedLiftsAreWarnedOfInEachSpelling) {
  const LiftTable table = two_lifts();
  const std::vector<std::string> keyword = undamped_warnings(table, OptionSpelling::kKeyword);
  ASSERT_EQ(keyword.size(), 1u);
  EXPECT_EQ(keyword[0],
            "Undamped (line 2): gamma1 = gamma2 = gamma3 = 0: every mode undamped, stable_at_a0 will be "
            "unresolved: give gamma1..gamma3 or damping_ratio");
  const std::vector<std::string> flag = undamped_warnings(table, OptionSpelling::kFlag);
  ASSERT_EQ(flag.size(), 1u);
  EXPECT_NE(flag[0].find("give gamma1..gamma3 or --damping-ratio"), std::string::npos);
  EXPECT_TRUE(undamped_warnings(with_damping_ratio(table, 0.02), OptionSpelling::kFlag).empty());
  EXPECT_TRUE(undamped_warnings(test::bundled_lifts(), OptionSpelling::kFlag).empty());
}

}  // namespace
}  // namespace liftdyn
