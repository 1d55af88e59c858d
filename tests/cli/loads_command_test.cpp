// Tests of `liftdyn forced-response` and `liftdyn random-response` (apps/liftdyn/response_forced_command.cpp,
// response_random_command.cpp): the contract's columns, the library's numbers to the last bit, the peaks
// block, and clean errors (exit 2, nothing on stdout) and the unstable case (exit 3, no number).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "liftdyn/io/load_record_file.hpp"
#include "liftdyn/shiplift/random_response.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

const std::string kRecord = LIFTDYN_DATA_DIR "/synthetic_accelerogram.csv";

TEST(ForcedResponseCommand, CsvIsTheTimeHistoryThenThePeaksBlock) {
  const auto r = run_cli("forced-response --lift GouPitan2 --a 36.2 --input ground-acceleration --record " +
                         kRecord + " --outputs rope-force-1,chamber-pitch");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::split_lines(r.out);
  ASSERT_EQ(lines.size(), 4001u + 1 + 1 + 1 + 2);
  EXPECT_EQ(lines[0], "t,rope-force-1,chamber-pitch");
  EXPECT_EQ(lines[4002], "");
  EXPECT_EQ(lines[4003], "output,peak,peak_value,peak_time,unit");
  const LiftParameters p = test::goupitan();
  const StateSpaceModel m = state_space(p, 36.2, {LoadInput::kGroundAcceleration},
                                        {ResponseOutput::kRopeForce1, ResponseOutput::kChamberPitch});
  const ForcedResponse f = forced_response(m, 0, read_load_record(kRecord));
  EXPECT_EQ(lines[4001], fmt::format("40,{},{}", f.y(4000, 0), f.y(4000, 1)));
  EXPECT_EQ(lines[4004],
            fmt::format("rope-force-1,{},{},{},N", f.peaks[0].peak, f.peaks[0].value, f.peaks[0].time));
}

TEST(ForcedResponseCommand, JsonCarriesBothTables) {
  const auto r = run_cli("forced-response --lift GouPitan2 --a 36.2 --input chamber-moment --record " +
                         kRecord + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["response"].size(), 4001u);
  EXPECT_EQ(j["peaks"].size(), every_response_output().size());
  EXPECT_EQ(j["units"]["rope-force-1"], "N");
  EXPECT_EQ(j["status"], "success");
}

TEST(ForcedResponseCommand, BadRecordsAreCleanErrors) {
  const auto run = [](const std::string& content) {
    return run_cli("forced-response --lift GouPitan2 --a 36.2 --input ground-acceleration --record " +
                   test::write_temp_file(content));
  };
  test::expect_clean_error(run("t,value\n0,0\n0.1,1\n0.1,2\n"), ":4: t must increase, got 0.1 after 0.1");
  test::expect_clean_error(run("t,value\n0,0\n0.1,nan\n"), ":3: value:");
  test::expect_clean_error(run("t,value\n0,0\n0.1,0\n0.2,0\n9,0\n"), ":5: gap");
  test::expect_clean_error(run("t,value\n0,0\n"), "need at least 2 samples");
  test::expect_clean_error(
      run_cli(
          "forced-response --lift GouPitan2 --a 36.2 --input ground-acceleration --record /nonexistent.csv"),
      "cannot open the record");
}

TEST(RandomResponseCommand, RowsAreTheLibrarysStatistics) {
  const auto r = run_cli(
      "random-response --lift GouPitan2 --a 36.2 --input ground-acceleration --spectrum clough-penzien --S0 "
      "1e-3 "
      "--omega-g 15.6 --zeta-g 0.6 --omega-f 1.5 --zeta-f 0.6 --duration 20 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::split_lines(r.out);
  ASSERT_EQ(lines.size(), 1 + every_response_output().size());
  EXPECT_EQ(lines[0], "output,rms,unit,rms_rate,upcrossing_rate,peak_factor,expected_peak,status,message");
  const StateSpaceModel m =
      state_space(test::goupitan(), 36.2, {LoadInput::kGroundAcceleration}, every_response_output());
  const RandomResponse rr =
      random_response(m, 0, {SpectrumKind::kCloughPenzien, 1e-3, 15.6, 0.6, 1.5, 0.6}, 20.0);
  const OutputStatistics& pitch = rr.outputs[0];
  EXPECT_EQ(lines[1].rfind(fmt::format("chamber-pitch,{},rad,{},{},{},{},ok,", *pitch.rms, *pitch.rms_rate,
                                       *pitch.upcrossing_rate, *pitch.peak_factor, *pitch.expected_peak),
                           0),
            0u)
      << lines[1];
}

TEST(RandomResponseCommand, AnUnstableLiftGetsNoNumberAndExit3) {
  const auto r = run_cli(
      "random-response --lift ShuiKou --a 10 --input chamber-moment --spectrum white --S0 1 --format json");
  EXPECT_EQ(r.exit_code, 3);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unstable");
  for (const auto& row : j["outputs"]) {
    EXPECT_TRUE(row["rms"].is_null());
    EXPECT_EQ(row["status"], "unstable");
  }
}

TEST(RandomResponseCommand, FilterParametersMustMatchTheSpectrum) {
  const std::string base = "random-response --lift GouPitan2 --a 36.2 --input ground-acceleration --S0 1e-3 ";
  test::expect_clean_error(run_cli(base + "--spectrum kanai-tajimi --omega-g 15"),
                           "--spectrum kanai-tajimi needs --zeta-g");
  test::expect_clean_error(run_cli(base + "--spectrum white --omega-g 15"),
                           "--omega-g does not apply to --spectrum white");
  test::expect_clean_error(run_cli(base + "--spectrum kanai-tajimi --omega-g 15 --zeta-g 0.6 --omega-f 1"),
                           "--omega-f does not apply to --spectrum kanai-tajimi");
  test::expect_clean_error(run_cli(base + "--spectrum white --S0 -1"), "S0");
}

}  // namespace
}  // namespace liftdyn
