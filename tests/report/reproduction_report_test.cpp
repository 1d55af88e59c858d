#include "liftdyn/report/reproduction_report.hpp"

#include <gtest/gtest.h>

#include <string>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::report {
namespace {

// docs.reproduction_report_is_current (tests/CMakeLists.txt) compares the whole report with the
// committed docs/reproduction.md; this checks what it must contain whatever the engine computes (one
// test case: generating the report takes seconds).
TEST(ReproductionReport, IsCompleteMarkdownWithEveryLiftAndFigure) {
  const std::string report = reproduction_report();
  EXPECT_EQ(report.find("{{"), std::string::npos);
  EXPECT_EQ(report.find("}}"), std::string::npos);
  EXPECT_EQ(report.rfind("# Reproduction report", 0), 0u);
  for (const LiftRecord& r : bundled_lift_table().lifts) {
    EXPECT_NE(report.find("| " + r.parameters.name + " | "), std::string::npos) << r.parameters.name;
  }
  for (const char* figure :
       {"docs/figures/fig8_time_response_damped.png", "docs/figures/fig9_time_response_undamped.png"}) {
    EXPECT_NE(report.find(figure), std::string::npos) << figure;
  }
}

}  // namespace
}  // namespace liftdyn::report
