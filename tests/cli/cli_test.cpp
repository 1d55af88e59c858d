// Tests of the command-line program (apps/liftdyn): the contract's commands, formats and errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

TEST(Cli, BatchCsvHasTheContractColumnsAndSevenRows) {
  const auto r = run_cli("batch --no-time --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(
      header.rfind("name,a0,a_cr_eq18,a_prime_eq23,a_dprime_eq29,a_cr_static,a_cr_eigen,a_cr_time_damped,"
                   "a_cr_time_undamped,n_eq18,n_eigen,stable_at_a0",
                   0),
      0u)
      << header;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 8);
}

TEST(Cli, StabilityJsonHasTheContractKeys) {
  const auto r = run_cli("stability --lift goupitan2 --a 36.2 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"eigenvalues", "spectral_abscissa", "coefficients", "sign_changes", "hurwitz_positive", "verdict"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["eigenvalues"].size(), 14u);
  EXPECT_EQ(j["coefficients"].size(), 15u);
  EXPECT_EQ(j["coefficients"][0].get<double>(), 1.0);
  EXPECT_EQ(j["verdict"], "stable");
  EXPECT_EQ(
      run_cli("stability --lift GouPitan2 --a 36.2 --undamped --format json").out.find("\"marginal\"") ==
          std::string::npos,
      false);
}

TEST(Cli, CriticalMethodsAgree) {
  const auto s =
      nlohmann::json::parse(run_cli("critical --lift GouPitan2 --method static --format json").out);
  const auto e = nlohmann::json::parse(run_cli("critical --lift GouPitan2 --method eigen --format json").out);
  const auto q = nlohmann::json::parse(run_cli("critical --lift GouPitan2 --method eq18 --format json").out);
  EXPECT_EQ(s["method"], "static");
  EXPECT_NEAR(s["a_cr"].get<double>(), e["a_cr"].get<double>(), 1e-6 * s["a_cr"].get<double>());
  EXPECT_NEAR(q["a_cr"].get<double>(), 18.24, 0.01);
  const auto a = nlohmann::json::parse(
      run_cli("critical --lift GouPitan2 --method static --model appendix-a --format json").out);
  EXPECT_EQ(a["model"], "appendix-a");
}

TEST(Cli, BadInputGivesOneLineErrorAndNothingOnStdout) {
  test::expect_clean_error(run_cli("stability --lift Atlantis --a 20"), "unknown lift 'Atlantis'");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a 0"), "--a");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a -5"), "--a");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a abc"), "--a");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a 1e308"), "overflow");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a inf"), "--a");
  test::expect_clean_error(run_cli("stability --lift GouPitan2 --a 20 --bogus"), "--bogus");
  test::expect_clean_error(run_cli("critical --lift GouPitan2 --method magic"), "--method");
  test::expect_clean_error(run_cli("batch --no-time --lifts /nonexistent.csv"),
                           "/nonexistent.csv: cannot open");
  test::expect_clean_error(run_cli("batch --no-time --model eq99"), "--model");
  test::expect_clean_error(run_cli("frobnicate"), "frobnicate");
  const std::string bad = test::write_temp_file(
      "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3\n"
      "X,36.2,71,2.5,1e6,1e6,1e7,1e7,9e8,6e8,4.8e9,nan,1.5e9,2,2,4,0,0,0\n");
  test::expect_clean_error(run_cli("batch --no-time --lifts " + bad), ":2: column 'K' (field 12)");
  std::remove(bad.c_str());
}

TEST(Cli, ModelThatOverflowsIsRefusedInTheSameWordsEverywhere) {
  // K = 1e308: K R^2 (1 + t2) overflows at every a. Every command that needs the matrices says so, with
  // exit 2 and nothing on stdout; none prints a spectral abscissa or blames t1 or t2.
  const std::string file = test::write_temp_file(
      "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3\n"
      "Big,9.5231,48.844,3.082,2.686583e+06,2.511111e+06,1.325576e+07,1.282258e+07,6.716051e+08,"
      "1.527152e+08,9.721778e+08,1e308,1.075635e+09,1.79101,3.3352,7.0739,1.553851e+07,3.943469e+07,"
      "6.106753e+05\n");
  const std::string words = "makes the model matrices overflow (non-finite entries)";
  for (const char* command : {"sensitivity", "sensitivity --format csv", "sensitivity --a 20",
                              "stability --a 9.5231", "critical --method eigen", "critical --method time"}) {
    SCOPED_TRACE(command);
    test::expect_clean_error(run_cli(std::string(command) + " --lifts " + file + " --lift Big"), words);
  }
  const auto batch = run_cli("batch --lifts " + file + " --format csv");
  EXPECT_EQ(batch.exit_code, 2);
  EXPECT_NE(batch.out.find(words), std::string::npos) << batch.out;
  std::remove(file.c_str());
}

}  // namespace
}  // namespace liftdyn
