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
