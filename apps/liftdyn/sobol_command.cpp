#include <fmt/format.h>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/shiplift/global_sensitivity.hpp"
#include "output.hpp"
#include "progress.hpp"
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

void print(const SobolCommand& command, const LiftTable& lifts, const UncertaintyProblem& problem,
           const numerics::SobolResult& r) {
  if (r.rows == 0) {
    throw CommandFailure(fmt::format("sobol: all {} rows failed: no row has an a_cr at all of its {} points",
                                     problem.samples, problem.inputs.size() + 2),
                         kExitNumerical);
  }
  Document d = sampling_document(command.sampling, lifts, problem);
  d.title = fmt::format("Sobol indices of a_cr of {} (Saltelli 2010, Jansen)", problem.nominal.name);
  d.add("bootstrap", "", std::int64_t{command.bootstrap});
  d.add("bootstrap_blocks", "", std::int64_t(numerics::sobol_block_count(problem.samples)));
  d.add("rows", "", std::int64_t(r.rows));
  d.add("excluded_rows", "", std::int64_t(r.excluded));
  d.add("model_evaluations", "", std::int64_t(problem.samples * (problem.inputs.size() + 2)));
  d.add("mean", "m", r.ok ? number(r.mean) : Value());
  d.add("variance", "m^2", r.ok ? number(r.variance) : Value());
  d.add("status", "", r.status);
  Table& table = d.add_table("indices");
  table.columns = {{"parameter", ""},      {"S1", "-"}, {"S1_ci95_lower", "-"},
                   {"S1_ci95_upper", "-"}, {"ST", "-"}, {"ST_ci95_lower", "-"},
                   {"ST_ci95_upper", "-"}};
  for (std::size_t i = 0; i < problem.inputs.size(); ++i) {
    const std::string name = model_input_name(problem.inputs[i].input);
    if (!r.ok) {
      table.add_row({name, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr});
      continue;
    }
    table.add_row({name, number(r.first[i].estimate), number(r.first[i].lower), number(r.first[i].upper),
                   number(r.total[i].estimate), number(r.total[i].lower), number(r.total[i].upper)});
  }
  d.notes = {
      "S1: first-order index (Saltelli 2010); ST: total index (Jansen); 95 % block-bootstrap intervals."};
  emit(d, parse_format(command.format), command.sampling.output);
}

void run(const SobolCommand& command) {
  const LiftTable lifts = command.sampling.lift.load();
  const UncertaintyProblem problem = command.sampling.problem(lifts, 1.0);
  const numerics::SobolPlan plan = sobol_plan(problem, command.bootstrap);
  const auto [first, end] = rank_range(numerics::sobol_block_count(plan.samples));
  Progress progress;
  const std::vector<numerics::SobolBlockSums> mine = run_sobol_blocks(
      problem, plan, first, end, command.sampling.threads, terminal_progress(progress, "sobol rows"));
  progress.clear();
  const std::vector<double> all = gather_values(flatten(mine));
  if (!is_root_process()) return;
  print(command, lifts, problem, numerics::sobol_indices(plan, unflatten(all, problem.inputs.size())));
}

}  // namespace

void register_sobol_command(CLI::App& app) {
  auto [sub, command] = add_command<SobolCommand>(
      app, "sobol", "first-order and total Sobol indices of a_cr over the spec's inputs", run);
  add_sampling_options(sub, command->sampling);
  sub->add_option("--bootstrap", command->bootstrap,
                  "bootstrap replicates for the intervals (>= 10, default 1000)")
      ->check(CLI::Range(10, 100000));
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
