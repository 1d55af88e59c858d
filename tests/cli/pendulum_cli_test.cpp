// Tests of `liftdyn pendulum ...` (contract: constants, brake, accelerate; plus robustness and
// compare): headers, values against the library, errors on stderr with nothing on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "support/test_utils.hpp"

namespace liftdyn::crane {
namespace {

using test::CliResult;
using test::run_cli;

TEST(PendulumCli, ConstantsCsvReproducesTheLibrary) {
  const CliResult r = run_cli("pendulum constants --T-factor 1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = test::split_lines(r.out);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0], "L,V,C1,C2,C3,C4,C5,C6");
  // Row 1 is L = 6, V = 5/6: C1 printed with 10 significant digits.
  const double C1 = std::stod(rows[1].substr(rows[1].find(',', 2) + 1));
  const Pendulum p{6.0};
  EXPECT_NEAR(C1, integration_constants(p, Task::kBrake, 5.0 / 6.0, p.period())[0], 1e-10);
}

TEST(PendulumCli, BrakeCsvHeaderAndEnds) {
  const CliResult r = run_cli("pendulum brake --method digital --L 7 --V 1.05 --dt 0.05 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = test::split_lines(r.out);
  ASSERT_GT(rows.size(), 3u);
  EXPECT_EQ(rows[0], "t,psi,psi_dot,v,u,F_d");
  EXPECT_EQ(rows[1].substr(0, 2), "0,");
}

TEST(PendulumCli, JsonSummaryOfOptimal) {
  const CliResult r = run_cli("pendulum accelerate --method optimal --L 7 --V 1.05 --T 5.3 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"T", "cost", "psi_max", "residual_psi", "residual_psi_dot", "F_max"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["T"].get<double>(), 5.3);
  EXPECT_LT(std::abs(j["residual_psi"].get<double>()), 1e-9);
  EXPECT_EQ(j["optimal"]["shooting"]["status"], "converged");
  ManoeuvreRequest request;
  request.task = Task::kAccelerate;
  request.method = Method::kOptimal;
  request.pendulum.L = 7.0;
  request.V = 1.05;
  request.T = 5.3;
  EXPECT_NEAR(j["cost"].get<double>(), summarize(plan_manoeuvre(request), TrolleyData{}).cost, 1e-12);
}

TEST(PendulumCli, StudiesHaveTheirColumns) {
  const CliResult robust = run_cli("pendulum robustness --L 7 --V 1.05 --steps 5 --format csv");
  ASSERT_EQ(robust.exit_code, 0) << robust.err;
  EXPECT_EQ(test::split_lines(robust.out).at(0), "length_error,L_true,adaptive,digital,optimal,zv,zvd,ei");
  EXPECT_EQ(test::split_lines(robust.out).size(), 6u);
  const CliResult compare = run_cli("pendulum compare --L 7 --V 1.05 --format csv");
  ASSERT_EQ(compare.exit_code, 0) << compare.err;
  EXPECT_EQ(test::split_lines(compare.out).at(0),
            "method,T,u_peak,psi_max,cost,F_max,residual_minus10,residual_plus10,status,message");
  EXPECT_EQ(test::split_lines(compare.out).size(), 8u);  // six methods, optimal also at the digital T
  const CliResult given_T = run_cli("pendulum compare --L 7 --V 1.05 --T 4 --format csv");
  EXPECT_EQ(test::split_lines(given_T.out).size(), 7u);
}

// One method that cannot meet the request gets its row with a status and message; the others keep theirs.
TEST(PendulumCli, CompareGivesEveryMethodItsRow) {
  // The default T = 3.98 s is below the 4.39 s the bound needs: the optimal plan at T is infeasible.
  const CliResult r = run_cli("pendulum compare --L 7 --V 1.05 --u-max 0.3 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> rows = test::split_lines(r.out);
  ASSERT_EQ(rows.size(), 9u);  // six methods, optimal at the digital T, time-optimal
  EXPECT_EQ(rows[1].rfind("adaptive,", 0), 0u);
  EXPECT_NE(rows[1].find(",ok,"), std::string::npos);
  EXPECT_EQ(rows[7].rfind("optimal,3.98", 0), 0u) << rows[7];
  EXPECT_NE(rows[7].find(",infeasible,\"u_max = 0.3 m/s^2 cannot be met in T = 3.98"), std::string::npos)
      << rows[7];
  EXPECT_NE(rows[7].find("shortest feasible T for that bound is 4.38679 s"), std::string::npos);
  EXPECT_EQ(rows[8].rfind("time-optimal,4.38678", 0), 0u) << rows[8];
  // The optimal plan at T = 1e12 s is ill-conditioned, a numerical failure: every row, then exit 3.
  const CliResult long_T = run_cli("pendulum compare --L 6 --V 1.05 --T 1e12 --format json");
  EXPECT_EQ(long_T.exit_code, 3) << long_T.err;
  const auto methods = nlohmann::json::parse(long_T.out).at("methods");
  ASSERT_EQ(methods.size(), 6u);
  EXPECT_EQ(methods[0].at("status"), "ok");
  EXPECT_EQ(methods[2].at("status"), "ill-conditioned");
  EXPECT_TRUE(methods[2].at("u_peak").is_null());
  EXPECT_NE(long_T.err.find(
                "optimal: the optimal boundary-value problem overflows for L = 6 m and T = 1000000000000 s"),
            std::string::npos)
      << long_T.err;
}

// A profile is not extrapolated: one that does not cover [0, T] is refused, as is an empty path.
TEST(PendulumCli, LengthProfileMustCoverTheManoeuvre) {
  const std::string late = test::write_temp_file("t,L\n100,7\n200,6\n");
  const std::string brief = test::write_temp_file("t,L\n0,7\n0.1,6.9\n");
  const std::string whole = test::write_temp_file("t,L\n0,7\n20,6\n");
  for (const auto& [args, text] : std::vector<std::pair<std::string, std::string>>{
           {"pendulum brake --method adaptive --L 7 --V 1.05 --length-profile " + late,
            "covers t = 100 .. 200 s"},
           {"pendulum compare --L 7 --V 1.05 --length-profile " + brief, "covers t = 0 .. 0.1 s"},
           {"pendulum brake --method adaptive --L 7 --V 1.05 --length-profile ''",
            "--length-profile: the file name is empty"}}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_NE(r.err.find(text), std::string::npos) << args << ": " << r.err;
  }
  EXPECT_EQ(run_cli("pendulum brake --method adaptive --L 7 --V 1.05 --length-profile " + whole).exit_code,
            0);
}

TEST(PendulumCli, BadInputIsOneLineOnStderrAndNothingOnStdout) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"pendulum brake --method adaptive --L -1 --V 1", "-1"},
      {"pendulum brake --method adaptive --L 7 --V -2 --format csv", "-2"},
      {"pendulum brake --method optimal --L 7 --V 1 --T 0 --format csv", "T must be finite and > 0, got 0"},
      {"pendulum brake --method optimal --L 7 --V 1 --T 0.02 --format json", "ill-conditioned"},
      {"pendulum brake --method sideways --L 7 --V 1", "sideways"},
      {"pendulum brake --method digital --L 7 --V 1.05 --u-max 0.1 --format csv", "u_max = 0.1"},
      {"pendulum brake --method optimal --L 7 --V 1.05 --T 5 --u-max 0.05 --format csv",
       "u_max = 0.05 m/s^2 cannot be met in T = 5 s"},
      // Issue 10 item 6: these differed between Release and Debug (an SVD of a non-finite matrix).
      {"pendulum brake --method optimal --L 1e-300 --V 1.05 --T 5 --format json", "L = 1e-300 m"},
      {"pendulum brake --method optimal --L 6 --V 1.05 --T 1e4 --format json", "L = 6 m and T = 10000 s"},
      {"pendulum brake --method optimal --L 6 --V 1.05 --T 1e12 --format json", "T = 1000000000000 s"},
      {"pendulum compare --L 0 --V 1.05", "L must be"},
      {"pendulum compare --L 7 --V 1.05 --T -1", "--T must be finite and > 0, got -1"},
      {"pendulum compare --L 7 --V 1.05 --u-max nan", "--u-max must be finite and > 0, got nan"},
      {"pendulum brake --method optimal --L 6 --V 1.05 --T 300 --format json", "T = 300 s is too long"},
      {"pendulum brake --method adaptive --L 6 --V 1e300 --format json", "--V 1e+300 m/s is out of range"},
      {"pendulum brake --method adaptive --L 1e-300 --V 1 --format json", "--L 1e-300 m"},
      {"pendulum time-optimal --L 7 --V 1e300 --u-max 1", "natural periods"},
      {"pendulum brake --method optimal --L 7 --V 1.05 --T 5 --hoist-speed -2", "--hoist-speed -2 m/s"},
      {"pendulum brake --method adaptive --L 7 --V 1.05 --length-profile /nonexistent.csv",
       "/nonexistent.csv"},
      {"pendulum constants --T-factor 0.001 --format csv", "0.001"},
  };
  for (const auto& [args, text] : cases) {
    const CliResult r = run_cli(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_TRUE(r.out.empty()) << args << " wrote: " << r.out;
    EXPECT_EQ(test::split_lines(r.err).size(), 1u) << args << ": " << r.err;
    EXPECT_NE(r.err.find("liftdyn: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace liftdyn::crane
