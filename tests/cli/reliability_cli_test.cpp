// `liftdyn reliability` and `reliability-design` at the program's surface: the contract's JSON keys,
// the statuses, the same bytes for any --threads, --output, and the errors (exit 2, nothing on stdout).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;

const std::string kSpec = std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv";
const std::string kBase =
    "reliability --lift GouPitan2 --spec " + kSpec + " --n-required 1.85 --format json ";

TEST(ReliabilityCli, EveryMethodHasTheContractKeysAndAgrees) {
  const char* keys[] = {"method",  "beta",         "pf",         "pf_ci95_lower",     "pf_ci95_upper",
                        "cov",     "design_point", "importance", "model_evaluations", "status",
                        "message", "version",      "units"};
  double sorm_pf = 0.0;
  for (const std::string m : {"sorm", "form", "importance", "subset", "monte-carlo"}) {
    const std::string samples = m == "monte-carlo"           ? " --samples 100000"
                                : m == "form" || m == "sorm" ? ""
                                                             : " --samples 2000";
    const auto r = run_cli(kBase + "--method " + m + samples);
    ASSERT_EQ(r.exit_code, 0) << m << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* k : keys) EXPECT_TRUE(j.contains(k)) << m << " " << k;
    EXPECT_EQ(j["method"], m);
    EXPECT_EQ(j["status"], "ok") << j["message"];
    EXPECT_EQ(j["units"]["pf"], "-");
    if (m == "sorm") sorm_pf = j["pf"].get<double>();
    if (m == "form" || m == "sorm") {
      EXPECT_TRUE(j["pf_ci95_lower"].is_null());
      EXPECT_NEAR(j["design_point"]["K"].get<double>(), 2.62e7, 0.01e7);
      EXPECT_EQ(j["units"]["K"], "N/m");
    } else {
      EXPECT_LE(j["pf_ci95_lower"].get<double>(), sorm_pf) << m;
      EXPECT_GE(j["pf_ci95_upper"].get<double>(), sorm_pf) << m;
      EXPECT_GT(j["cov"].get<double>(), 0.0);
    }
    if (m == "subset" || m == "monte-carlo") {
      EXPECT_TRUE(j["design_point"].is_null());
    }
  }
}

TEST(ReliabilityCli, SameBytesForOneAndTwoThreadsAndInAnOutputFile) {
  for (const std::string m :
       {"importance --samples 1000", "subset --samples 1000", "monte-carlo --samples 3000"}) {
    const auto a = run_cli(kBase + "--method " + m + " --threads 1 --seed 7");
    const auto b = run_cli(kBase + "--method " + m + " --threads 2 --seed 7");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    EXPECT_EQ(a.out, b.out) << m;
    const auto c = run_cli(kBase + "--method " + m + " --threads 2 --seed 8");
    EXPECT_NE(a.out, c.out) << m;  // the seed matters
  }
  const std::string file = test::write_temp_file("");
  const auto w = run_cli(kBase + "--method form --output " + file);
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_TRUE(w.out.empty());
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), run_cli(kBase + "--method form").out);
  const auto bad = run_cli(kBase + "--method form --output /nonexistent-dir/x.json");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(bad.out.empty());
}

TEST(ReliabilityCli, BelowResolutionIsAStatusNeverAZero) {
  const auto r = run_cli("reliability --lift GouPitan2 --spec " + kSpec +
                         " --method monte-carlo --samples 1000 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "below-resolution");
  EXPECT_TRUE(j["pf"].is_null());
  EXPECT_TRUE(j["beta"].is_null());
  EXPECT_NEAR(j["pf_ci95_upper"].get<double>(), 3.68e-3, 1e-5);
  EXPECT_NE(j["message"].get<std::string>().find("Pf < 0.00368"), std::string::npos);
  // FORM resolves it: Pf ~ 4e-146 at n_required = 1.
  const auto f = nlohmann::json::parse(
      run_cli("reliability --lift GouPitan2 --spec " + kSpec + " --method form --format json").out);
  EXPECT_GT(f["beta"].get<double>(), 20.0);
}

TEST(ReliabilityCli, BadOptionsExitTwoNamingTheFieldAndNothingOnStdout) {
  const std::string base = "reliability --lift GouPitan2 --spec " + kSpec + " ";
  const std::pair<std::string, std::string> cases[] = {
      {"--method bogus", "--method: bogus not in {form,sorm,importance,subset,monte-carlo}"},
      {"--method form --n-required 0", "--n-required: must be a finite number > 0, got 0"},
      {"--method form --n-required -2", "--n-required"},
      {"--method subset --samples 105", "multiple of 10"},
      {"--method importance", "--samples is required for --method importance"},
      {"--method form --samples 10", "--samples applies to the sampling methods"},
      {"--method importance --samples 0", "--samples"},
      {"--method monte-carlo --samples 10 --target-cov -1", "--target-cov"},
      {"--method monte-carlo --samples 100000000000", "samples must be <= 10000000000"},
      {"--method form --criterion nope", "--criterion"},
      {"--method form --design-points 0", "--design-points"},
  };
  for (const auto& [args, text] : cases) {
    const auto r = run_cli(base + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_NE(r.err.find(text), std::string::npos) << args << ": " << r.err;
  }
  const auto nowhere = run_cli("reliability --lift Nowhere --method form --spec " + kSpec);
  EXPECT_EQ(nowhere.exit_code, 2);
  EXPECT_NE(nowhere.err.find("Nowhere"), std::string::npos) << nowhere.err;
  const std::string spec =
      test::write_temp_file("parameter,distribution,p1,p2,p3,lower,upper\nK,uniform,5,1,,,\n");
  const auto s = run_cli("reliability --lift GouPitan2 --method form --spec " + spec);
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find(":2: column 'p2'"), std::string::npos) << s.err;
}

TEST(ReliabilityCli, DesignOfA0HasTheContractKeysAndMeetsTheTarget) {
  const auto r = run_cli("reliability-design --lift GouPitan2 --spec " + kSpec +
                         " --n-required 1.85 --pf-target 1e-4 --vary a0 --samples 2000 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k :
       {"a0", "pf_form", "pf_check", "pf_check_ci95_lower", "pf_check_ci95_upper", "status", "message"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["pf_form"].get<double>(), 1e-4, 1e-10);
  EXPECT_LT(j["pf_check_ci95_lower"].get<double>(), 1.15e-4);
  EXPECT_GT(j["pf_check_ci95_upper"].get<double>(), 0.85e-4);
  EXPECT_GT(j["a0"].get<double>(), 36.2);
  // The design checked the other way: reliability at the shifted a0 gives the target.
  const std::string spec = test::write_temp_file(
      "parameter,distribution,p1,p2,p3,lower,upper\na0,normal," + std::to_string(j["a0"].get<double>()) +
      ",0.025,,,\nCs,normal,4.77e9,1.2e8,,,\nK,lognormal,3.0e7,0.05,,,\nC,lognormal,1.5e9,0.10,,,\n"
      "R,uniform,2.0587,2.0794,,,\nt1,triangular,1.6,2.0,2.4,,\n");
  const auto f = nlohmann::json::parse(run_cli("reliability --lift GouPitan2 --spec " + spec +
                                               " --n-required 1.85 --method form --format json")
                                           .out);
  EXPECT_NEAR(f["pf"].get<double>() / 1e-4, 1.0, 1e-4);
  for (const std::pair<std::string, std::string>& bad :
       {std::pair<std::string, std::string>{"--pf-target 0.7 --vary a0",
                                            "pf-target must be in (0, 0.5), got 0.7"},
        {"--pf-target 0 --vary a0", "--pf-target"},
        {"--pf-target 1e-3 --vary H", "--vary H: must be a0 or H,d"},
        {"--pf-target 1e-3 --vary a0 --H-min 130", "apply to --vary H,d, not to --vary a0"},
        {"--pf-target 1e-3 --vary a0 --cost rope", "apply to --vary H,d, not to --vary a0"},
        {"--pf-target 1e-3", "--vary is required"}}) {
    const auto e = run_cli("reliability-design --lift GouPitan2 --spec " + kSpec + " " + bad.first);
    EXPECT_EQ(e.exit_code, 2) << bad.first;
    EXPECT_TRUE(e.out.empty());
    EXPECT_NE(e.err.find(bad.second), std::string::npos) << e.err;
  }
}

TEST(ReliabilityCli, DesignOfHdHasTheContractKeysAndLiesOnTheTarget) {
  const auto r =
      run_cli("reliability-design --lift GouPitan2 --spec " + kSpec +
              " --n-required 1.85 --pf-target 1e-4 --vary H,d --cost rope --samples 2000 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"H", "d", "pf_form", "pf_check", "pf_check_ci95_lower", "pf_check_ci95_upper",
                        "status", "message", "constraint_active", "performance_measure", "importance"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["units"]["H"], "m");
  EXPECT_EQ(j["units"]["cost_value"], "m^3");
  EXPECT_TRUE(j["constraint_active"].get<bool>());
  EXPECT_NEAR(j["pf_form"].get<double>() / 1e-4, 1.0, 1e-6);
  EXPECT_NEAR(j["H"].get<double>(), 120.0, 1e-9);
  EXPECT_LT(j["pf_check_ci95_lower"].get<double>(), 1.25e-4);
  EXPECT_GT(j["pf_check_ci95_upper"].get<double>(), 0.8e-4);
  // The default cost, a(H, d), is optimize-hd's: its optimum (120 m, 80 mm) meets the target.
  const auto a = nlohmann::json::parse(run_cli("reliability-design --lift GouPitan2 --spec " + kSpec +
                                               " --n-required 1.85 --pf-target 1e-4 --vary H,d --samples 500 "
                                               "--format json")
                                           .out);
  EXPECT_EQ(a["cost"], "a-cr");
  EXPECT_FALSE(a["constraint_active"].get<bool>());
  EXPECT_NEAR(a["d"].get<double>(), 0.08, 1e-9);
  for (const std::pair<std::string, std::string>& bad :
       {std::pair<std::string, std::string>{
            "--n-required 3.3 --pf-target 1e-4",
            "no (H, d) in the box H = [120, 200] m, d = [0.032, 0.08] m meets Pf <= "
            "0.0001 (beta >= 3.71902): the most reliable design found, H = 120 m, "
            "d = 0.08 m, has FORM Pf = "},
        {"--pf-target 0.7", "pf-target must be in (0, 0.5), got 0.7"},
        {"--pf-target 1e-4 --H-min 200 --H-max 120", "the H range [200, 120] is empty or inverted"},
        {"--pf-target 1e-4 --d-max 0.2", "Eq. (23) has no real value"},
        {"--pf-target 1e-4 --d-min -1", "--d-min"},
        {"--pf-target 1e-4 --cost gold", "--cost: gold not in {a-cr,rope}"}}) {
    const auto e =
        run_cli("reliability-design --lift GouPitan2 --vary H,d --spec " + kSpec + " " + bad.first);
    EXPECT_EQ(e.exit_code, 2) << bad.first;
    EXPECT_TRUE(e.out.empty()) << bad.first;
    EXPECT_NE(e.err.find(bad.second), std::string::npos) << e.err;
  }
}

}  // namespace
}  // namespace liftdyn
