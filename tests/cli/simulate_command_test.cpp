// Tests of the time-domain commands of the CLI: `simulate`, `critical --method time` and the time
// columns of `batch` (apps/liftdyn/simulate_command.cpp, critical_command.cpp, batch_command.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

TEST(SimulateCommand, CsvHasTheContractColumnsAndOneRowPerDt) {
  for (const std::string integrator : {"rk45", "cvode", "exact"}) {
    const auto r = run_cli("simulate --lift goupitan2 --a 20 --t-end 2 --dt 0.5 --format csv --integrator " +
                           integrator);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // progress only on a terminal
    const auto lines = test::split_lines(r.out);
    ASSERT_EQ(lines.size(), 6u) << r.out;  // header + t = 0, 0.5, 1, 1.5, 2
    EXPECT_EQ(lines[0], "t,phi1,phi2,alpha,theta,y1,y2,y3");
    // t = 0 row: the disturbance of paper 1, Sec. 4 in rad.
    EXPECT_EQ(lines[1].rfind("0,0,0,0.0041887902", 0), 0u) << lines[1];
    EXPECT_EQ(lines[5].rfind("2,", 0), 0u) << lines[5];
  }
}

TEST(SimulateCommand, InitialStateFlagsAndUndamped) {
  const auto r = run_cli(
      "simulate --lift GouPitan2 --a 20 --t-end 1 --dt 1 --alpha0 0 --theta0 0 --y10 0.01 "
      "--undamped --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = test::split_lines(r.out);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "0,0,0,0,0,0.01,0,0");
}

TEST(SimulateCommand, StopOnDivergenceSaysWhereOnStderrAndExitsZero) {
  const auto r = run_cli("simulate --lift GouPitan2 --a 16 --stop-on-divergence --format csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stopped on divergence at t = 26.7"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 268) << "header and rows t = 0 .. 26.7 s";
  const auto full = run_cli("simulate --lift GouPitan2 --a 16 --format csv");
  EXPECT_EQ(full.exit_code, 0) << full.err;
  EXPECT_EQ(std::count(full.out.begin(), full.out.end(), '\n'), 1 + 5001);
  const auto overflow =
      run_cli("simulate --lift GouPitan2 --a 1 --alpha0 1e200 --t-end 1000 --integrator exact");
  EXPECT_NE(overflow.exit_code, 0);
  EXPECT_TRUE(overflow.out.empty());
  EXPECT_NE(overflow.err.find("beyond the range of double"), std::string::npos) << overflow.err;
}

TEST(SimulateCommand, ErrorsAreCleanAndNameTheProblem) {
  auto expect_error = [](const test::CliResult& r, const std::string& fragment) {
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  };
  expect_error(run_cli("simulate --lift GouPitan2 --a 20 --integrator euler"), "--integrator");
  expect_error(run_cli("simulate --lift GouPitan2 --a -1"), "--a");
  expect_error(run_cli("simulate --lift GouPitan2 --a 20 --dt 0"), "--dt");
  expect_error(run_cli("simulate --lift GouPitan2 --a 20 --t-end 1 --alpha0 nan"),
               "--alpha0: must be a finite number");
}

TEST(CriticalCommand, TimeMethodMatchesEigenWithinTheAgreementBand) {
  const double eigen = a_cr_eigen(test::goupitan()).a_cr;
  for (const std::string integrator : {"rk45", "exact"}) {
    const auto r =
        run_cli("critical --lift GouPitan2 --method time --format json --integrator " + integrator);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], "time");
    EXPECT_EQ(j["integrator"], integrator);
    EXPECT_EQ(j["status"], "found");
    EXPECT_TRUE(test::RelNear(j["a_cr"].get<double>(), eigen, 2e-3));
  }
}

TEST(BatchCommand, TimeColumnsAreFilled) {
  const auto r = run_cli("batch --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["lifts"].size(), 7u);
  for (const auto& row : j["lifts"]) {
    ASSERT_TRUE(row["a_cr_time_damped"].is_number()) << row["name"];
    ASSERT_TRUE(row["a_cr_time_undamped"].is_number()) << row["name"];
    const double eigen = row["a_cr_eigen"].get<double>();
    EXPECT_TRUE(test::RelNear(row["a_cr_time_damped"].get<double>(), eigen, 2e-3)) << row["name"];
    EXPECT_TRUE(test::RelNear(row["a_cr_time_undamped"].get<double>(), eigen, 2e-3)) << row["name"];
  }
  const auto no_time = nlohmann::json::parse(run_cli("batch --no-time --format json").out);
  EXPECT_TRUE(no_time["lifts"][0]["a_cr_time_damped"].is_null());
}

/// Everything `command` (a shell command line) prints on stdout.
std::string read_command(const std::string& command) {
  std::string text;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    pclose(pipe);
  }
  return text;
}

TEST(Progress, ShownOnStderrOnlyWhenItIsATerminal) {
  // util-linux `script` runs the program on a pseudo-terminal and copies what it prints.
  if (std::system("test -x /usr/bin/script") != 0) GTEST_SKIP() << "/usr/bin/script not available";
  // A chroot or container without /dev/pts cannot open a pseudo-terminal: nothing to test there.
  if (std::system("/usr/bin/script -qec true /dev/null >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no pseudo-terminal can be opened here";
  }
  const std::string arguments = "critical --lift GouPitan2 --method time --integrator exact";
  const std::string command =
      "/usr/bin/script -qec '" + std::string(LIFTDYN_CLI) + " " + arguments + "' /dev/null";
  const std::string terminal = read_command(command);
  EXPECT_NE(terminal.find("critical --method time: run 1"), std::string::npos) << terminal;
  EXPECT_NE(terminal.find("a_cr = 18.01"), std::string::npos) << terminal;
  const auto piped = run_cli(arguments);  // stderr redirected to a file: silent
  EXPECT_EQ(piped.exit_code, 0);
  EXPECT_TRUE(piped.err.empty()) << piped.err;
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(Progress, SweepAndBatchShowCountRateAndTimeLeftOnATerminalOnly) {
  if (std::system("/usr/bin/script -qec true /dev/null >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no pseudo-terminal can be opened here (or no /usr/bin/script)";
  }
  for (const std::string arguments :
       {"sweep --lift GouPitan2 --param t2 --from 1 --to 5 --steps 2000 --format csv",
        "batch --format csv"}) {
    const std::string command =
        "/usr/bin/script -qec '" + std::string(LIFTDYN_CLI) + " " + arguments + " >/dev/null' /dev/null";
    const std::string terminal = read_command(command);
    const std::string label = arguments.substr(0, arguments.find(' ')) + ": ";
    EXPECT_NE(terminal.find(label), std::string::npos) << arguments << ": " << terminal;
    EXPECT_NE(terminal.find("/s, about "), std::string::npos) << arguments << ": " << terminal;
    EXPECT_NE(terminal.find(" s left)"), std::string::npos) << arguments << ": " << terminal;
    const auto piped = run_cli(arguments);
    EXPECT_EQ(piped.exit_code, 0);
    EXPECT_TRUE(piped.err.empty()) << piped.err;
  }
}

}  // namespace
}  // namespace liftdyn
