#include "liftdyn/report/reproduction_report.hpp"

#include <gtest/gtest.h>

#include <string>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::report {
namespace {

const std::string& report() {
  static const std::string text = reproduction_report();
  return text;
}

// docs.reproduction_report_is_current (tests/CMakeLists.txt) compares the whole report with the
// committed docs/reproduction.md; these check what it must contain whatever the engine computes.
TEST(ReproductionReport, NoPlaceholderIsLeft) {
  EXPECT_EQ(report().find("{{"), std::string::npos);
  EXPECT_EQ(report().find("}}"), std::string::npos);
  EXPECT_EQ(report().rfind("# Reproduction report", 0), 0u);
}

TEST(ReproductionReport, EveryLiftOfTable1HasARow) {
  for (const LiftRecord& r : bundled_lift_table().lifts) {
    EXPECT_NE(report().find("| " + r.parameters.name + " | "), std::string::npos) << r.parameters.name;
  }
}

TEST(ReproductionReport, ShowsTheTimeDomainFigures) {
  for (const char* figure :
       {"docs/figures/fig8_time_response_damped.png", "docs/figures/fig9_time_response_undamped.png"}) {
    EXPECT_NE(report().find(figure), std::string::npos) << figure;
  }
}

}  // namespace
}  // namespace liftdyn::report
