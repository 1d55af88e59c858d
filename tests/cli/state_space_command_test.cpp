// Tests of `liftdyn state-space` and `liftdyn frequency-response` (apps/liftdyn/state_space_command.cpp,
// frequency_response_command.cpp): the contract's JSON keys, the
// matrices of the library call to the last bit, the order of --inputs/--outputs, and clean errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "liftdyn/shiplift/frequency_response.hpp"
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

TEST(FrequencyResponseCommand, CsvIsTheLibraryResponseAndJsonCarriesTheNorm) {
  const auto csv = run_cli(
      "frequency-response --lift GouPitan2 --a 36.2 --input ground-acceleration --output chamber-pitch "
      "--from 0 --to 1 --steps 11 --format csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  const auto lines = test::split_lines(csv.out);
  ASSERT_EQ(lines.size(), 12u) << csv.out;
  EXPECT_EQ(lines[0], "omega,magnitude,phase");
  const LiftParameters p = test::goupitan();
  const StateSpaceModel model =
      state_space(p, 36.2, {LoadInput::kGroundAcceleration}, {ResponseOutput::kChamberPitch});
  const FrequencyResponse expected = frequency_response(model, 0, 0, 0.0, 1.0, 11);
  for (std::size_t k = 0; k < 11; ++k) {
    double omega = 0.0, magnitude = 0.0, phase = 0.0;
    ASSERT_EQ(std::sscanf(lines[k + 1].c_str(), "%lf,%lf,%lf", &omega, &magnitude, &phase), 3)
        << lines[k + 1];
    EXPECT_EQ(omega, expected.omega[k]);
    EXPECT_EQ(magnitude, expected.magnitude[k]);
    EXPECT_EQ(phase, expected.phase[k]);
  }
  const auto json = run_cli(
      "frequency-response --lift GouPitan2 --a 36.2 --input ground-acceleration --output chamber-pitch "
      "--from 0 --to 1 --steps 11 --format json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["hinf_status"], "ok");
  EXPECT_EQ(j["hinf_norm"].get<double>(), expected.hinf.norm);
  EXPECT_EQ(j["units"]["magnitude"], "rad/(m/s^2)");
  EXPECT_GE(j["hinf_norm"].get<double>(), j["peak_magnitude"].get<double>());
}

TEST(FrequencyResponseCommand, UnstableLiftHasANullNormWithItsStatus) {
  const auto r = run_cli(
      "frequency-response --lift GouPitan2 --a 5 --input chamber-moment --output chamber-pitch --from 0 --to "
      "1 "
      "--steps 3 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hinf_status"], "unstable");
  EXPECT_TRUE(j["hinf_norm"].is_null());
  EXPECT_TRUE(j["hinf_omega"].is_null());
}

TEST(FrequencyResponseCommand, BadArgumentsGetCleanErrors) {
  const std::string base = "frequency-response --lift GouPitan2 --a 30 ";
  test::expect_clean_error(run_cli(base + "--input wind --output chamber-pitch --from 0 --to 1 --steps 3"),
                           "--input: wind");
  test::expect_clean_error(run_cli(base + "--input chamber-moment --output x --from 0 --to 1 --steps 3"),
                           "--output: x");
  test::expect_clean_error(
      run_cli(base + "--input chamber-moment --output chamber-pitch --from 2 --to 1 --steps 3"),
      "to must be");
  test::expect_clean_error(
      run_cli(base + "--input chamber-moment --output chamber-pitch --from -1 --to 1 --steps 3"), "--from");
  test::expect_clean_error(
      run_cli(base + "--input chamber-moment --output chamber-pitch --from 0 --to 1 --steps 1"), "--steps");
  test::expect_clean_error(run_cli(base + "--input chamber-moment --output chamber-pitch --from 0 --to 1"),
                           "--steps");
}

}  // namespace
}  // namespace liftdyn
