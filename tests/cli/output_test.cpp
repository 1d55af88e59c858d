// Tests of the program's output layer (apps/liftdyn/output.hpp) over every command: the same fields
// under the same names in CSV and JSON, no repeated column or key, no inf or nan, `version`, `model`
// and `units` in every JSON document, loud write failures, exit codes and messages a user can act on.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "liftdyn/version.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using test::run_cli;
using Json = nlohmann::ordered_json;

/// Every command with the formats it offers (small sizes: the layer is tested, not the numbers).
const std::vector<std::pair<std::string, std::vector<std::string>>> kCommands = {
    {"batch --no-time", {"table", "csv", "json"}},
    {"stability --lift GouPitan2 --a 16", {"table", "csv", "json"}},
    {"stability --lift GouPitan2 --a 36.2 --undamped", {"csv", "json"}},
    {"critical --lift GouPitan2 --method eq18", {"table", "csv", "json"}},
    {"critical --lift GouPitan2 --method eigen", {"csv", "json"}},
    {"simulate --lift GouPitan2 --a 18.5 --t-end 2 --dt 0.5", {"table", "csv", "json"}},
    {"coeff-min --lift GouPitan2", {"table", "csv", "json"}},
    {"coeff-curve --lift GouPitan2 --steps 3", {"table", "csv", "json"}},
    {"optimize-hd --lift ShuiKou", {"table", "csv", "json"}},
    {"sweep --lift GouPitan2 --param t2 --from 1 --to 5 --steps 3", {"table", "csv", "json"}},
    {"sweep --lift GouPitan2 --param K --from 1e7 --to 5e7 --steps 3", {"csv", "json"}},
    {"sweep --lift GouPitan2 --param R --from 1 --to 3 --steps 3", {"csv", "json"}},
    {"sweep --lift ShuiKou --param d --from 0.032 --to 0.08 --steps 3", {"csv", "json"}},
    {"root-locus --lift GouPitan2 --from 10 --to 40 --steps 3", {"table", "csv", "json"}},
    {"pendulum constants --T-factor 1", {"table", "csv", "json"}},
    {"pendulum brake --method optimal --L 7 --V 1.05 --T 5.3", {"table", "csv", "json"}},
    {"pendulum accelerate --method digital --L 6 --V 1.3", {"table", "csv", "json"}},
    {"pendulum compare --L 7 --V 1.05", {"table", "csv", "json"}},
    {"pendulum robustness --L 6 --V 1.05 --steps 3", {"table", "csv", "json"}},
    {"lifts check " + std::string(LIFTDYN_DATA_DIR) + "/ship_lifts.csv", {"table", "csv", "json"}},
};

std::vector<std::string> csv_header(const std::string& out) {
  std::vector<std::string> names;
  const std::string line = out.substr(0, out.find('\n'));
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    names.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return names;
    start = comma + 1;
  }
}

/// JSON parsed with a check that no object repeats a key (nlohmann keeps the last one silently).
Json parse_without_repeated_keys(const std::string& text, const std::string& what) {
  std::vector<std::set<std::string>> open;
  return Json::parse(text, [&](int, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::object_start) open.emplace_back();
    if (event == Json::parse_event_t::object_end) open.pop_back();
    if (event == Json::parse_event_t::key) {
      EXPECT_TRUE(open.back().insert(parsed.get<std::string>()).second)
          << what << ": key " << parsed << " repeats";
    }
    return true;
  });
}

/// The names of the first array of objects in `j` (the rows a CSV carries), or empty.
std::vector<std::string> first_row_keys(const Json& j) {
  for (const auto& [key, value] : j.items()) {
    if (value.is_array() && !value.empty() && value.front().is_object()) {
      std::vector<std::string> names;
      for (const auto& [name, cell] : value.front().items()) names.push_back(name);
      return names;
    }
  }
  return {};
}

/// Scalar leaves of a document without rows, as the one-row CSV names them.
void flat_names(const Json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [key, value] : j.items()) {
    if (prefix.empty() && (key == "version" || key == "model" || key == "units")) continue;
    if (value.is_object()) {
      flat_names(value, prefix + key + ".", out);
    } else if (value.is_array() && (value.empty() || value.front().is_number())) {
      for (std::size_t i = 0; i < value.size(); ++i) out.push_back(prefix + key + "_" + std::to_string(i));
    } else {
      out.push_back(prefix + key);
    }
  }
}

TEST(Output, EveryCommandAndFormatHasUniqueNamesNoInfNanAndTheSameFieldsInCsvAndJson) {
  for (const auto& [command, formats] : kCommands) {
    std::vector<std::string> csv;
    Json json;
    for (const std::string& format : formats) {
      const auto r = run_cli(command + " --format " + format);
      ASSERT_EQ(r.exit_code, 0) << command << " --format " << format << ": " << r.err;
      EXPECT_TRUE(r.err.empty()) << r.err;
      for (const char* bad : {"inf", "nan", "NaN", "Inf"}) {
        for (std::size_t at = r.out.find(bad); at != std::string::npos; at = r.out.find(bad, at + 1)) {
          const bool in_word = (at > 0 && std::isalpha(static_cast<unsigned char>(r.out[at - 1]))) ||
                               std::isalpha(static_cast<unsigned char>(r.out[at + std::string(bad).size()]));
          EXPECT_TRUE(in_word) << command << " --format " << format << " prints " << bad;
        }
      }
      if (format == "csv") {
        csv = csv_header(r.out);
        EXPECT_EQ(std::set<std::string>(csv.begin(), csv.end()).size(), csv.size())
            << command << ": repeated CSV column in " << r.out.substr(0, r.out.find('\n'));
      }
      if (format == "json") {
        json = parse_without_repeated_keys(r.out, command);
        EXPECT_EQ(json["version"], version()) << command;
        EXPECT_TRUE(json["model"].is_string() && !json["model"].get<std::string>().empty()) << command;
        ASSERT_TRUE(json["units"].is_object()) << command;
        for (const auto& [key, unit] : json["units"].items())
          EXPECT_TRUE(unit.is_string() && !unit.get<std::string>().empty()) << command << ": " << key;
      }
    }
    if (csv.empty() || json.is_null()) continue;
    std::vector<std::string> expected = first_row_keys(json);
    if (expected.empty()) flat_names(json, "", expected);
    EXPECT_EQ(csv, expected) << command << ": the CSV and the JSON carry different fields";
  }
}

TEST(Output, UnitsAreStatedForTheNumbersOfTheContract) {
  const Json batch = Json::parse(run_cli("batch --no-time --format json").out);
  EXPECT_EQ(batch["units"]["a_cr_eq18"], "m");
  EXPECT_EQ(batch["units"]["n_eigen"], "-");
  EXPECT_EQ(batch["units"]["dev_a_cr_eq18_pct"], "%");
  const Json simulate =
      Json::parse(run_cli("simulate --lift GouPitan2 --a 20 --t-end 1 --dt 1 --format json").out);
  EXPECT_EQ(simulate["units"]["t"], "s");
  EXPECT_EQ(simulate["units"]["alpha"], "rad");
  EXPECT_EQ(simulate["units"]["y1"], "m");
  EXPECT_EQ(simulate["trajectory"].size(), 2u);
  const Json brake =
      Json::parse(run_cli("pendulum brake --method adaptive --L 7 --V 1.05 --format json").out);
  EXPECT_EQ(brake["units"]["F_d"], "N");
  EXPECT_EQ(brake["units"]["psi_dot"], "rad/s");
  EXPECT_TRUE(brake.contains("cost") && brake.contains("trajectory"));  // the summary and the rows
  const std::string table = run_cli("simulate --lift GouPitan2 --a 20 --t-end 1 --dt 1").out;
  EXPECT_NE(table.find("alpha [rad]"), std::string::npos) << table;
}

TEST(Output, CsvAndJsonHaveFullPrecision) {
  const auto csv = test::split_lines(run_cli("critical --lift GouPitan2 --method static --format csv").out);
  ASSERT_EQ(csv.size(), 2u);
  const Json json = Json::parse(run_cli("critical --lift GouPitan2 --method static --format json").out);
  // a_cr is the fifth column; its text reads back as exactly the JSON number (round-trip precision).
  std::vector<std::string> cells;
  std::stringstream row(csv[1]);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  ASSERT_GT(cells.size(), 4u);
  EXPECT_EQ(std::stod(cells[4]), json["a_cr"].get<double>()) << csv[1];
  EXPECT_GE(cells[4].size(), 15u) << "fewer digits than a round trip needs: " << cells[4];
}

TEST(Output, ValuesThatCannotBeComputedAreEmptyWithAStatusNeverInf) {
  const std::string header =
      "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3,pub_a_cr,pub_a_prime\n";
  const std::string row = ",36.2,71,2.5,1.075e6,1.075e6,1.05e7,1.05e7,9.2e8,5.97e8,";
  const std::string file =
      test::write_temp_file(header + "HugePub" + row + "4.77e9,3e7,1.5e9,2.069,2,4,0,0,0,1e308,18.09\n" +
                            "HugeCs" + row + "1e308,3e7,1.5e9,2.069,2,4,0,0,0,18.73,18.09\n");
  for (const std::string format : {"csv", "json"}) {
    const auto r = run_cli("batch --no-time --lifts " + file + " --format " + format);
    EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
    if (format == "json") {
      const Json j = Json::parse(r.out);
      EXPECT_NEAR(j["lifts"][0]["dev_a_cr_eq18_pct"].get<double>(), -100.0, 1e-9);
      EXPECT_TRUE(j["lifts"][1]["a_prime_eq23"].is_null());
      EXPECT_EQ(j["lifts"][1]["a_prime_eq23_status"], "no-real-value");
      EXPECT_TRUE(j["lifts"][1]["dev_a_prime_pct"].is_null());
    }
  }
  std::remove(file.c_str());
}

/// Runs the program with stdout sent to `stdout_redirection` (e.g. ">/dev/full"); exit code and stderr.
std::pair<int, std::string> run_with_stdout(const std::string& arguments,
                                            const std::string& stdout_redirection) {
  const std::string err = test::write_temp_file("");
  const int status = std::system(
      (std::string(LIFTDYN_CLI) + " " + arguments + " " + stdout_redirection + " 2>" + err + " </dev/null")
          .c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(err.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

TEST(Output, AFailedWriteIsAnErrorWithAMessage) {
  for (const std::string target : {">/dev/full", ">&-"}) {
    const auto [code, err] = run_with_stdout("batch --no-time --format csv", target);
    EXPECT_EQ(code, 2) << target;
    EXPECT_NE(err.find("liftdyn: error: cannot write the output to stdout"), std::string::npos)
        << target << ": " << err;
  }
  // The same command with a writable stdout succeeds: the failure above is the write's.
  EXPECT_EQ(run_with_stdout("batch --no-time --format csv", ">/dev/null").first, 0);
}

TEST(Output, NumericalFailureExitsThreeAfterSayingWhich) {
  const auto r = run_cli("optimize-hd --lift GouPitan2 --H-max 1e300 --format json");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("static search found no optimum"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("nan"), std::string::npos) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["exact"]["status"], "failed");
  EXPECT_TRUE(j["exact"]["H"].is_null());
}

TEST(Output, VersionAndHelpNameTheExitCodes) {
  const auto v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, std::string(version()) + "\n");
  const auto help = run_cli("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Exit codes: 0 success; 2 bad usage or input"), std::string::npos) << help.out;
}

TEST(Output, MessagesNameWhatIsWrong) {
  test::expect_clean_error(
      run_cli("sweep --lift GouPitan2 --param t2 --from 1 --to 2 --steps 2 --threads abc"),
      "--threads: 'abc' is not an integer");
  test::expect_clean_error(run_cli("coeff-min --lift GouPitan2 --a-min -1"),
                           "--a-min: must be a finite number >= 0, got -1");
  test::expect_clean_error(run_cli("pendulum swing"), "unknown command 'pendulum swing'");
  test::expect_clean_error(run_cli("--frob"), "unknown option '--frob'");
  test::expect_clean_error(run_cli("pendulum brake --frob"),
                           "unknown option '--frob' for 'liftdyn pendulum brake'");
  test::expect_clean_error(run_cli("pendulum"), "a command is required after 'liftdyn pendulum'");
  for (const auto& r :
       {run_cli("--frob"), run_cli("pendulum swing"), run_cli("coeff-min --lift GouPitan2 --a-min -1")}) {
    EXPECT_EQ(r.err.find("A subcommand is required"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("1797"), std::string::npos) << r.err;
  }
}

TEST(Output, DampingRatioReplacesTheGammasByTheBundledRule) {
  // The bundled gammas are the 2 % rule: replacing them by it changes no byte of the batch.
  EXPECT_EQ(run_cli("batch --no-time --format csv --damping-ratio 0.02").out,
            run_cli("batch --no-time --format csv").out);
  const Json two = Json::parse(run_cli("stability --lift GouPitan2 --a 36.2 --format json").out);
  const Json five =
      Json::parse(run_cli("stability --lift GouPitan2 --a 36.2 --damping-ratio 0.05 --format json").out);
  EXPECT_EQ(five["damping_ratio"], 0.05);
  EXPECT_LT(five["spectral_abscissa"].get<double>(), 2.0 * two["spectral_abscissa"].get<double>());
  test::expect_clean_error(run_cli("batch --no-time --damping-ratio -1"), "--damping-ratio");
}

TEST(Output, LiftsCheckPrintsWhatTheEngineReadsFromTheTemplate) {
  const std::string templ = std::string(LIFTDYN_DATA_DIR) + "/lift_template.csv";
  const auto r = run_cli("lifts check " + templ + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["lifts"].size(), 1u);
  EXPECT_EQ(j["lifts"][0]["name"], "MyLift");
  EXPECT_EQ(j["lifts"][0]["K"], 3e7);
  EXPECT_EQ(j["lifts"][0]["gamma1"], 0.0);
  EXPECT_TRUE(j["lifts"][0]["d"].is_null());
  EXPECT_EQ(j["units"]["K"], "N/m");
  // Its gammas are 0: a warning (stderr and the JSON's warnings), not an error; none for the bundled lifts.
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("give gamma1..gamma3 or --damping-ratio"),
            std::string::npos);
  EXPECT_NE(r.err.find("warning: MyLift"), std::string::npos) << r.err;
  const auto bundled =
      run_cli("lifts check " + std::string(LIFTDYN_DATA_DIR) + "/ship_lifts.csv --format json");
  EXPECT_TRUE(Json::parse(bundled.out)["warnings"].empty());
  EXPECT_EQ(bundled.err, "");
  EXPECT_TRUE(
      Json::parse(run_cli("lifts check " + templ + " --damping-ratio 0.02 --format json").out)["warnings"]
          .empty());
  // batch on it: stable_at_a0 unresolved with the cause, in CSV and JSON (the string "unresolved").
  const Json batch = Json::parse(run_cli("batch --no-time --lifts " + templ + " --format json").out);
  EXPECT_EQ(batch["lifts"][0]["stable_at_a0"], "unresolved");
  EXPECT_NE(batch["lifts"][0]["message"].get<std::string>().find("undamped modes"), std::string::npos);
  const Json damped =
      Json::parse(run_cli("batch --no-time --damping-ratio 0.02 --lifts " + templ + " --format json").out);
  EXPECT_TRUE(damped["lifts"][0]["stable_at_a0"].is_boolean());
  // The template works with every lift command as its comments say.
  const auto c = run_cli("critical --lift MyLift --method static --lifts " + templ + " --damping-ratio 0.02");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  const std::string bad = test::write_temp_file("name,a0\nX,1\n");
  test::expect_clean_error(run_cli("lifts check " + bad), "missing required column");
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace liftdyn
