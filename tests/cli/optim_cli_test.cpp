// Tests of the optimisation and study commands of the CLI: coeff-min, coeff-curve, optimize-hd, sweep,
// root-locus (contract keys and columns, thread independence of the bytes, clean errors).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

TEST(OptimCli, CoeffMinJsonHoldsAnArrayOfTheContractKeys) {
  const auto r = run_cli("coeff-min --lift goupitan2 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  const auto& j = doc["minima"];
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(j[k]["i"].get<int>(), static_cast<int>(10 + k));
    EXPECT_TRUE(j[k]["min"].is_number());
    EXPECT_TRUE(j[k]["argmin"].is_number());
  }
  EXPECT_LT(j[4]["min"].get<double>(), 0.0);  // b14 < 0 for small a: the lift is unstable there
  EXPECT_NEAR(doc["b14_root"].get<double>(), doc["a_cr_static"].get<double>(),
              1e-9 * doc["b14_root"].get<double>());
  EXPECT_EQ(header(run_cli("coeff-min --lift GouPitan2 --a-min 5 --a-max 50 --format csv").out),
            "i,min,argmin,scale,status,evaluations");
}

TEST(OptimCli, CoeffCurveCsvHasOneRowPerStep) {
  const auto r = run_cli("coeff-curve --lift GouPitan2 --a-max 30 --steps 31 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(header(r.out), "a,b10,b11,b12,b13,b14");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 32);
}

TEST(OptimCli, OptimizeHdJsonHasTheContractKeys) {
  const auto r = run_cli("optimize-hd --lift ShuiKou --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"H", "d", "a_min", "kkt", "exact"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["H"].get<double>(), 120.0);
  EXPECT_LE(j["d"].get<double>(), 0.08);
  EXPECT_EQ(j["exact"]["kkt"]["d"]["active"], "upper");
  EXPECT_EQ(j["exact"]["active_bounds"], nlohmann::json({"H_min", "d_max"}));
}

TEST(OptimCli, SweepCsvHeaderAndBytesDoNotDependOnThreads) {
  const std::string args = "sweep --lift GouPitan2 --param t2 --from 0 --to 10 --steps 11 --format csv";
  const auto one = run_cli(args + " --threads 1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(header(one.out).rfind("t2,a_cr_eq18,a_prime_eq23,a_dprime_eq29,a_cr_static,a_cr_eigen", 0), 0u)
      << header(one.out);
  EXPECT_NE(header(one.out).find(",status"), std::string::npos);
  EXPECT_EQ(std::count(one.out.begin(), one.out.end(), '\n'), 12);
  EXPECT_EQ(run_cli(args + " --threads 2").out, one.out);
  EXPECT_EQ(run_cli(args + " --threads 7").out, one.out);
  const auto invalid =
      run_cli("sweep --lift GouPitan2 --param K --from -1e7 --to 1e8 --steps 2 --format csv");
  ASSERT_EQ(invalid.exit_code, 0) << invalid.err;
  // The swept K is the first column; the K column of the stiffness used is left out (one name, one column).
  EXPECT_EQ(header(invalid.out).find(",K,"), std::string::npos) << header(invalid.out);
  EXPECT_NE(invalid.out.find("\n-10000000,,,,,,,,,,,\"invalid: "), std::string::npos) << invalid.out;
  EXPECT_EQ(invalid.out.find("nan"), std::string::npos);
}

TEST(OptimCli, RootLocusCsvAndCrossing) {
  const auto r = run_cli("root-locus --lift GouPitan2 --from 10 --to 30 --steps 21 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(header(r.out), "a,branch,re,im,crosses");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 21 * 14);
  const auto j = nlohmann::json::parse(
      run_cli("root-locus --lift GouPitan2 --from 10 --to 30 --steps 21 --format json").out);
  ASSERT_EQ(j["crossings"].size(), 1u);
  EXPECT_NEAR(j["crossings"][0]["a"].get<double>(), j["a_cr_eigen"].get<double>(), 1e-8);
}

TEST(OptimCli, BadInputGivesOneLineErrorAndNothingOnStdout) {
  test::expect_clean_error(run_cli("sweep --lift GouPitan2 --param bogus --from 0 --to 1 --steps 3"),
                           "unknown parameter 'bogus'");
  test::expect_clean_error(run_cli("sweep --lift GouPitan2 --param t2 --from 5 --to 1 --steps 3"),
                           "empty or inverted");
  test::expect_clean_error(run_cli("sweep --lift GouPitan2 --param t2 --from 1 --to 1 --steps 3"),
                           "empty or inverted");
  test::expect_clean_error(run_cli("sweep --lift GouPitan2 --param t2 --from 0 --to 1 --steps 1"),
                           "--steps: must be an integer from 2");
  test::expect_clean_error(run_cli("sweep --lift GouPitan2 --param t2 --from 0 --to 1 --steps 3 --set C"),
                           "--set");
  test::expect_clean_error(run_cli("sweep --lift GaoBazhou --param H --from 100 --to 200 --steps 3"),
                           "needs d");
  test::expect_clean_error(run_cli("optimize-hd --lift ShuiKou --H-min 200 --H-max 120"),
                           "empty or inverted");
  test::expect_clean_error(run_cli("optimize-hd --lift ShuiKou --d-min 0.08 --d-max 0.032"),
                           "empty or inverted");
  test::expect_clean_error(run_cli("optimize-hd --lift ShuiKou --d-min 0"), "--d-min");
  test::expect_clean_error(run_cli("optimize-hd --lift ShuiKou --d-max 0.3"), "Eq. (23)");
  test::expect_clean_error(run_cli("coeff-min --lift GouPitan2 --a-min 50 --a-max 10"), "empty or inverted");
  test::expect_clean_error(run_cli("coeff-min --lift GouPitan2 --a-min -1"), "--a-min");
  test::expect_clean_error(run_cli("coeff-curve --lift GouPitan2 --steps 1"),
                           "--steps: must be an integer from 2");
  test::expect_clean_error(run_cli("root-locus --lift GouPitan2 --from 30 --to 10 --steps 5"),
                           "empty or inverted");
  test::expect_clean_error(run_cli("root-locus --lift GouPitan2 --from 10 --to 30 --steps 5 --threads -1"),
                           "--threads");
}

}  // namespace
}  // namespace liftdyn
