// `liftdyn report`: stdout, --output, and a clean error for a file it cannot write. That the output is
// the committed docs/reproduction.md is the ctest docs.reproduction_report_is_current.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(ReportCommand, OutputFileIsTheWholeReport) {
  const std::string path = test::write_temp_file("stale");
  const test::CliResult to_file = test::run_cli("report --output " + path);
  EXPECT_EQ(to_file.exit_code, 0) << to_file.err;
  EXPECT_TRUE(to_file.out.empty());
  std::ifstream in(path);
  std::stringstream written;
  written << in.rdbuf();
  std::remove(path.c_str());
  std::ifstream committed(std::string(LIFTDYN_DATA_DIR) + "/../docs/reproduction.md");
  std::stringstream expected;
  expected << committed.rdbuf();
  EXPECT_EQ(written.str().rfind("# Reproduction report", 0), 0u);
  EXPECT_EQ(written.str(), expected.str()) << "regenerate: liftdyn report --output docs/reproduction.md";
}

TEST(ReportCommand, UnwritableOutputIsACleanError) {
  test::expect_clean_error(test::run_cli("report --output /nonexistent-dir/report.md"),
                           "--output: cannot write '/nonexistent-dir/report.md'");
}

}  // namespace
}  // namespace liftdyn
