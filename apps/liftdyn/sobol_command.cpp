#include <fmt/format.h>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/shiplift/global_sensitivity.hpp"
#include "output.hpp"
#include "sampling_options.hpp"

namespace liftdyn::cli {
namespace {

struct SobolCommand {
  SamplingOptions sampling;
  int bootstrap = 1000;
  std::string format;
};

/// Block sums as 6 + 2k doubles each, for the gather.
std::vector<double> flatten(const std::vector<numerics::SobolBlockSums>& blocks) {
  std::vector<double> flat;
  for (const auto& b : blocks) {
    flat.insert(flat.end(), {b.rows, b.excluded, b.sum_a, b.sum_a2, b.sum_b, b.sum_b2});
    flat.insert(flat.end(), b.first.begin(), b.first.end());
    flat.insert(flat.end(), b.total.begin(), b.total.end());
  }
  return flat;
}

std::vector<numerics::SobolBlockSums> unflatten(const std::vector<double>& flat, std::size_t k) {
  std::vector<numerics::SobolBlockSums> blocks;
  const std::size_t stride = 6 + 2 * k;
  for (std::size_t at = 0; at + stride <= flat.size(); at += stride) {
    numerics::SobolBlockSums b;
    b.rows = flat[at];
    b.excluded = flat[at + 1];
    b.sum_a = flat[at + 2];
    b.sum_a2 = flat[at + 3];
    b.sum_b = flat[at + 4];
    b.sum_b2 = flat[at + 5];
    b.first.assign(flat.begin() + static_cast<std::ptrdiff_t>(at + 6),
                   flat.begin() + static_cast<std::ptrdiff_t>(at + 6 + k));
    b.total.assign(flat.begin() + static_cast<std::ptrdiff_t>(at + 6 + k),
                   flat.begin() + static_cast<std::ptrdiff_t>(at + stride));
    blocks.push_back(b);
  }
  return blocks;
}

void print(const SobolCommand& command, const UncertaintyProblem& problem, const numerics::SobolResult& r) {
  const std::vector<std::string> columns = {
      "parameter", "S1", "S1_ci95_lower", "S1_ci95_upper", "ST", "ST_ci95_lower", "ST_ci95_upper"};
  auto values = [&](std::size_t i) {
    return std::vector<std::optional<double>>{r.first[i].estimate, r.first[i].lower, r.first[i].upper,
                                              r.total[i].estimate, r.total[i].lower, r.total[i].upper};
  };
  if (command.format == "json") {
    nlohmann::json out = sampling_header(command.sampling, problem);
    out["units"] = {{"S1", "1"}, {"ST", "1"}, {"mean", "m"}, {"variance", "m^2"}};
    out["bootstrap"] = command.bootstrap;
    out["rows"] = r.rows;
    out["excluded_rows"] = r.excluded;
    out["model_evaluations"] = problem.samples * (problem.inputs.size() + 2);
    out["mean"] = json_number(r.ok ? std::optional<double>(r.mean) : std::nullopt);
    out["variance"] = json_number(r.ok ? std::optional<double>(r.variance) : std::nullopt);
    out["status"] = r.ok ? "ok" : "no variance: fewer than 2 rows with a value, or a_cr constant";
    nlohmann::json indices = nlohmann::json::array();
    for (std::size_t i = 0; r.ok && i < problem.inputs.size(); ++i) {
      nlohmann::json row = {{"parameter", model_input_name(problem.inputs[i].input)}};
      const auto v = values(i);
      for (std::size_t c = 0; c < v.size(); ++c) row[columns[c + 1]] = json_number(v[c]);
      indices.push_back(row);
    }
    out["indices"] = indices;
    emit(out.dump(2) + "\n");
    return;
  }
  TextTable table;
  table.columns = columns;
  for (std::size_t i = 0; i < problem.inputs.size(); ++i) {
    std::vector<std::string> cells = {model_input_name(problem.inputs[i].input)};
    if (r.ok) {
      for (const auto& v : values(i)) cells.push_back(format_number(v));
    } else {
      cells.resize(columns.size());
    }
    table.rows.push_back(cells);
  }
  if (command.format == "csv") {
    emit(render_csv(table));
    return;
  }
  std::string text = sampling_summary(command.sampling, problem);
  text += fmt::format(
      "Saltelli sampling: {} rows x {} model evaluations, {} excluded (no a_cr); {} bootstrap "
      "replicates over {} blocks\n",
      r.rows + r.excluded, problem.inputs.size() + 2, r.excluded, command.bootstrap,
      numerics::sobol_block_count(problem.samples));
  text += r.ok ? fmt::format("mean a_cr {} m, variance {} m^2\n\n", format_number(r.mean),
                             format_number(r.variance))
               : "no variance: the indices are undefined\n\n";
  text += render_table(table);
  text +=
      "\nS1: first-order index (Saltelli 2010); ST: total index (Jansen); 95 % block-bootstrap intervals.\n";
  emit(text);
}

void run(const SobolCommand& command) {
  const UncertaintyProblem problem = command.sampling.problem(1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, command.bootstrap);
  const auto [first, end] = rank_range(numerics::sobol_block_count(plan.samples));
  const std::vector<double> all =
      gather_values(flatten(run_sobol_blocks(problem, plan, first, end, command.sampling.threads)));
  if (!is_root_process()) return;
  print(command, problem, numerics::sobol_indices(plan, unflatten(all, problem.inputs.size())));
}

}  // namespace

void register_sobol_command(CLI::App& app) {
  auto command = std::make_shared<SobolCommand>();
  CLI::App* sub =
      app.add_subcommand("sobol", "first-order and total Sobol indices of a_cr over the spec's inputs");
  add_sampling_options(sub, command->sampling);
  sub->add_option("--bootstrap", command->bootstrap,
                  "bootstrap replicates for the intervals (>= 10, default 1000)")
      ->check(CLI::Range(10, 100000));
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
