// Tests of `liftdyn state-space` (apps/liftdyn/state_space_command.cpp): the contract's JSON keys, the
// matrices of the library call to the last bit, the order of --inputs/--outputs, and clean errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "liftdyn/shiplift/state_space.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

template <class Matrix>
void expect_matrix(const nlohmann::json& rows, const Matrix& expected, const char* name) {
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(expected.rows())) << name;
  for (Eigen::Index i = 0; i < expected.rows(); ++i) {
    ASSERT_EQ(rows[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(expected.cols())) << name;
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      EXPECT_EQ(rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)].get<double>(), expected(i, j))
          << name << "(" << i << ", " << j << ")";
    }
  }
}

TEST(StateSpaceCommand, JsonCarriesTheLibraryMatricesWithNamesAndUnits) {
  const auto r = run_cli(
      "state-space --lift shuikou --a 10 --model appendix-a --inputs hoist-torque-2,ground-acceleration "
      "--outputs sloshing-moment,rope-force-1 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"A", "B", "C", "D", "states", "inputs", "outputs", "units"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["inputs"], nlohmann::json({"hoist-torque-2", "ground-acceleration"}));
  EXPECT_EQ(j["input_units"], nlohmann::json({"N m", "m/s^2"}));
  EXPECT_EQ(j["outputs"], nlohmann::json({"sloshing-moment", "rope-force-1"}));
  EXPECT_EQ(j["output_units"], nlohmann::json({"N m", "N"}));
  EXPECT_EQ(j["states"][4], "alpha_rate");
  EXPECT_EQ(j["state_units"][13], "m");
  const StateSpaceModel model =
      state_space(test::bundled_lifts().find("ShuiKou").parameters, 10.0,
                  {LoadInput::kHoistTorque2, LoadInput::kGroundAcceleration},
                  {ResponseOutput::kSloshingMoment, ResponseOutput::kRopeForce1}, ModelVariant::kAppendixA);
  expect_matrix(j["A"], model.A, "A");
  expect_matrix(j["B"], model.B, "B");
  expect_matrix(j["C"], model.C, "C");
  expect_matrix(j["D"], model.D, "D");
}

TEST(StateSpaceCommand, DefaultsToEveryInputAndOutput) {
  const auto r = run_cli("state-space --lift GouPitan2 --a 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inputs"].size(), every_load_input().size());
  EXPECT_EQ(j["outputs"].size(), every_response_output().size());
  EXPECT_EQ(j["B"][0].size(), every_load_input().size());
}

TEST(StateSpaceCommand, BadInputsGetCleanErrors) {
  test::expect_clean_error(run_cli("state-space --lift GouPitan2 --a 20 --inputs wind"), "--inputs: wind");
  test::expect_clean_error(run_cli("state-space --lift GouPitan2 --a 20 --outputs pitch"),
                           "--outputs: pitch");
  test::expect_clean_error(
      run_cli("state-space --lift GouPitan2 --a 20 --inputs chamber-moment,chamber-moment"),
      "input 'chamber-moment' is given twice");
  test::expect_clean_error(run_cli("state-space --lift GouPitan2 --a -1"), "--a");
  test::expect_clean_error(run_cli("state-space --lift GouPitan2 --a 20 --format csv"), "--format");
  test::expect_clean_error(run_cli("state-space --lift Nowhere --a 20"), "Nowhere");
}

}  // namespace
}  // namespace liftdyn
