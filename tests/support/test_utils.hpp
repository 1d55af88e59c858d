#pragma once
/// Helpers shared by the tests: relative comparisons that print both sides, the bundled data, and
/// running the command-line program.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "liftdyn/io/lift_data.hpp"

namespace liftdyn::test {

/// |actual - expected| <= rel * |expected|, with both printed on failure.
inline ::testing::AssertionResult RelNear(double actual, double expected, double rel) {
  const double error = std::abs(actual - expected);
  if (error <= rel * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected
                                       << ": relative error " << error / std::abs(expected) << " > " << rel;
}

/// The lifts file shipped in data/ (the same bytes the library embeds).
inline LiftTable bundled_lifts() {
  return read_lift_table(std::string(LIFTDYN_DATA_DIR) + "/ship_lifts.csv");
}

inline LiftParameters goupitan() { return bundled_lifts().find("GouPitan2").parameters; }

/// Designs of an independent check with some gammas 0, as lifts-file rows: X08 (gamma2 = 0) and X16
/// (gamma1 = gamma2 = 0) are stable at a0 with spectral abscissae -9.5e-10 and -3.5e-10 (80-digit
/// reference); X28 (gamma1 = gamma3 = 0) has Hurwitz determinants Delta_10..13 that double precision
/// cannot sign near a = 14.0079 m.
inline LiftTable partly_damped_designs() {
  std::istringstream in(
      "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3\n"
      "X08,90.9038967825739,106.59789772089181,0.800600129718539,520395.9612998984,450537.8770606609,"
      "4047282.828772225,8021692.412012892,277351057.5360837,410208809.58627725,1965556319.6516798,"
      "44792425.98780858,1621990731.1547558,2.892476184538241,5.166073877231077,1.1001384675840846,"
      "6638264.573401951,0,317939.4165198073\n"
      "X16,36.72913144191532,171.2047467275194,0.8346253096939598,1686119.9867367786,379998.41638014914,"
      "7437485.296088464,15604335.454839762,1877555579.6976087,625860194.5032084,3509686070.5490775,"
      "53439280.63839829,843964335.8110467,1.2424816961130487,5.863954359455607,2.0356517620534103,0,0,"
      "898199.842467538\n"
      "X28,13.898204130043016,119.24223314977777,1.0369587684361918,1325538.228207688,1386256.5242669184,"
      "9092623.142309023,19079534.78228338,356020949.7632542,352153269.1578255,1935361113.3733234,"
      "19824407.951413516,2388304841.7096148,1.0017319400106544,0.8042754416821032,3.5037933722726233,0,"
      "257849731.12260562,0\n");
  return parse_lift_table(in, "partly damped designs");
}

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs the liftdyn program with `arguments` (a shell-quoted string), capturing stdout and stderr.
inline CliResult run_cli(const std::string& arguments) {
  char out_name[] = "/tmp/liftdyn_cli_out_XXXXXX";
  char err_name[] = "/tmp/liftdyn_cli_err_XXXXXX";
  const int out_fd = mkstemp(out_name);
  const int err_fd = mkstemp(err_name);
  close(out_fd);
  close(err_fd);
  const std::string command =
      std::string(LIFTDYN_CLI) + " " + arguments + " >" + out_name + " 2>" + err_name + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const char* name) {
    std::ifstream in(name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  result.out = slurp(out_name);
  result.err = slurp(err_name);
  std::remove(out_name);
  std::remove(err_name);
  return result;
}

/// A failed command as the contract wants it: exit code 2, nothing on stdout, one line on stderr that
/// contains `fragment`.
inline void expect_clean_error(const CliResult& r, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "stderr: " << r.err;
}

/// The lines of `text`, without their newlines.
inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Writes `content` to a fresh temporary file and returns its path.
inline std::string write_temp_file(const std::string& content) {
  char name[] = "/tmp/liftdyn_test_XXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  std::ofstream(name) << content;
  return name;
}

}  // namespace liftdyn::test
