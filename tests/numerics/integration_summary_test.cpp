// Tests of the integration summary shared by every integrator
// (include/liftdyn/numerics/integration_summary.hpp).
#include "liftdyn/numerics/integration_summary.hpp"

#include <gtest/gtest.h>

namespace liftdyn::numerics {
namespace {

TEST(IntegrationSummary, FailedMeansTheIntegratorCouldNotGoOn) {
  IntegrationSummary summary;
  EXPECT_FALSE(summary.failed());
  summary.status = IntegrationStatus::kStopped;
  EXPECT_FALSE(summary.failed());
  for (IntegrationStatus status : {IntegrationStatus::kStepSizeUnderflow, IntegrationStatus::kMaxSteps,
                                   IntegrationStatus::kNonFiniteState, IntegrationStatus::kSolverFailure,
                                   IntegrationStatus::kOverflow}) {
    summary.status = status;
    EXPECT_TRUE(summary.failed()) << enum_name(status);
  }
  EXPECT_STREQ(enum_name(IntegrationStatus::kSolverFailure), "solver-failure");
  EXPECT_STREQ(enum_name(IntegrationStatus::kMaxSteps), "max-steps");
  EXPECT_STREQ(enum_name(IntegrationStatus::kOverflow), "overflow");
}

}  // namespace
}  // namespace liftdyn::numerics
