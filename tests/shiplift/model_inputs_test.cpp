#include "liftdyn/shiplift/model_inputs.hpp"

#include <gtest/gtest.h>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(ModelInputs, NamesIndicesAndRoundTripFollowTheLiftsFile) {
  const LiftParameters p = test::goupitan();
  const ModelInputs<double> x = model_inputs(p);
  for (int k = 0; k < kNumModelInputs; ++k) {
    SCOPED_TRACE(model_input_name(k));
    EXPECT_EQ(model_input_index(model_input_name(k)), k);
    EXPECT_EQ(x[k], parameter_value(p, model_input_name(k)));
    EXPECT_EQ(model_input_may_be_zero(k), k >= model_input_index("t1"));
  }
  EXPECT_EQ(model_input_index("H"), -1);
  ModelInputs<double> y = x;
  y.K = 1.0;
  const LiftParameters q = with_model_inputs(p, y);
  EXPECT_EQ(q.K, 1.0);
  EXPECT_EQ(q.name, p.name);
  EXPECT_EQ(q.H, p.H);
  EXPECT_EQ(convert_inputs<long double>(x).C, static_cast<long double>(p.C));
}

}  // namespace
}  // namespace liftdyn
