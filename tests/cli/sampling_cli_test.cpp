// The sampling commands (`uncertainty`, `sobol`) at the program's surface: the sample limit, every
// sample failing, the two CSV blocks of `uncertainty` and the status of an interval that cannot be
// given (docs/cli.md); progress lines on a terminal only.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

const std::string kSpec = std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv";

/// The bundled lifts file with GouPitan2's t2 (column 16) set to 0.
std::string lifts_with_t2_zero() {
  std::ifstream in(std::string(LIFTDYN_DATA_DIR) + "/ship_lifts.csv");
  std::string line, text;
  while (std::getline(in, line)) {
    if (line.rfind("GouPitan2,", 0) == 0) {
      std::size_t at = 0;
      for (int comma = 0; comma < 15; ++comma) at = line.find(',', at) + 1;
      line = line.substr(0, at) + "0" + line.substr(line.find(',', at));
    }
    text += line + "\n";
  }
  return test::write_temp_file(text);
}

TEST(SamplingCli, SamplesAboveTheLimitAreRefusedBeforeAnyWork) {
  for (const char* command : {"uncertainty", "sobol"}) {
    const auto r = run_cli(std::string(command) + " --lift GouPitan2 --spec " + kSpec +
                           " --samples 1000000000000 --seed 1");
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_TRUE(r.out.empty()) << command;
    EXPECT_NE(r.err.find("samples must be <= 10000000000 (the sample limit; --max-samples raises it), got "
                         "1000000000000"),
              std::string::npos)
        << r.err;
  }
  // --max-samples lowers (or raises) the limit.
  const auto low =
      run_cli("uncertainty --lift GouPitan2 --spec " + kSpec + " --samples 300 --seed 1 --max-samples 200");
  EXPECT_EQ(low.exit_code, 2);
  EXPECT_NE(low.err.find("got 300"), std::string::npos) << low.err;
}

TEST(SamplingCli, EverySampleFailingIsANumericalFailureWithTheFirstReason) {
  const std::string lifts = lifts_with_t2_zero();
  const std::string spec =
      test::write_temp_file("parameter,distribution,p1,p2,p3,lower,upper\nK,lognormal,3.0e7,0.05,,,\n");
  const auto r = run_cli("uncertainty --lifts " + lifts + " --lift GouPitan2 --spec " + spec +
                         " --samples 100 --seed 1");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("all 100 samples failed: sample 0: t1 = 0 or t2 = 0"), std::string::npos) << r.err;
  const auto s =
      run_cli("sobol --lifts " + lifts + " --lift GouPitan2 --spec " + spec + " --samples 100 --seed 1");
  EXPECT_EQ(s.exit_code, 3);
  EXPECT_TRUE(s.out.empty()) << s.out;
  EXPECT_NE(s.err.find("all 100 rows failed"), std::string::npos) << s.err;
}

TEST(SamplingCli, UncertaintyCsvHasTheStatisticsThenTheHistogramBlock) {
  const auto r =
      run_cli("uncertainty --lift GouPitan2 --spec " + kSpec + " --samples 200 --seed 3 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t blank = r.out.find("\n\n");
  ASSERT_NE(blank, std::string::npos) << r.out;
  const std::string stats = r.out.substr(0, blank + 1), bins = r.out.substr(blank + 2);
  EXPECT_EQ(stats.substr(0, stats.find('\n')), "statistic,value,ci95_lower,ci95_upper,samples,count,status");
  EXPECT_EQ(bins.substr(0, bins.find('\n')), "bin_lower,bin_upper,count");
  EXPECT_EQ(stats.find("histogram"), std::string::npos);  // no bin rows among the statistics
  // 40 bins, each lower < upper and adjacent.
  std::istringstream lines(bins.substr(bins.find('\n') + 1));
  std::string line;
  int n = 0;
  double previous_upper = 0.0;
  while (std::getline(lines, line)) {
    const double lower = std::stod(line.substr(0, line.find(',')));
    const double upper = std::stod(line.substr(line.find(',') + 1));
    EXPECT_LT(lower, upper);
    if (n > 0) {
      EXPECT_EQ(lower, previous_upper);
    }
    previous_upper = upper;
    ++n;
  }
  EXPECT_EQ(n, 40);
  // q01 of 200 samples: no lower end (empty cell), the reason in the status column.
  const std::size_t q01 = stats.find("q01_a_cr,");
  ASSERT_NE(q01, std::string::npos);
  const std::string row = stats.substr(q01, stats.find('\n', q01) - q01);
  EXPECT_NE(row.find(",,"), std::string::npos) << row;
  EXPECT_NE(row.find("too few samples for the lower end (needs 368 found)"), std::string::npos) << row;
}

/// The program run with its stderr on a pseudo-terminal and its stdout into a file: (stdout, what
/// the terminal received).
std::pair<std::string, std::string> run_with_terminal_stderr(const std::string& arguments) {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return {"", "openpty failed"};
  char out_name[] = "/tmp/liftdyn_cli_out_XXXXXX";
  close(mkstemp(out_name));
  const pid_t child = fork();
  if (child == 0) {
    close(master);
    dup2(slave, 2);
    const std::string command = std::string(LIFTDYN_CLI) + " " + arguments + " >" + out_name + " </dev/null";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(slave);
  std::string terminal;
  char buffer[4096];
  for (ssize_t n; (n = read(master, buffer, sizeof buffer)) > 0;)
    terminal.append(buffer, static_cast<std::size_t>(n));
  close(master);  // read() fails with EIO once the child has closed the terminal
  int status = 0;
  waitpid(child, &status, 0);
  std::ifstream in(out_name);
  std::stringstream out;
  out << in.rdbuf();
  std::remove(out_name);
  return {out.str(), terminal};
}

TEST(SamplingCli, ProgressLinesGoToATerminalOnlyAndChangeNoOutput) {
  for (const std::string command : {"uncertainty", "sobol"}) {
    SCOPED_TRACE(command);
    const std::string arguments =
        command + " --lift GouPitan2 --spec " + kSpec + " --samples 3000 --seed 1 --format csv";
    const auto redirected = run_cli(arguments);
    ASSERT_EQ(redirected.exit_code, 0) << redirected.err;
    EXPECT_TRUE(redirected.err.empty()) << redirected.err;  // no progress into a file or a pipe
    const auto [out, terminal] = run_with_terminal_stderr(arguments);
    EXPECT_EQ(out, redirected.out);
    const std::string label = command == "uncertainty" ? "uncertainty samples: " : "sobol rows: ";
    EXPECT_NE(terminal.find(label + "0 of 3000"), std::string::npos) << terminal;
    EXPECT_NE(terminal.find(label + "3000 of 3000"), std::string::npos) << terminal;
  }
}

}  // namespace
}  // namespace liftdyn
