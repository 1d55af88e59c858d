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
  int bootstrap = numerics::SobolPlan{}.bootstrap;
  std::string format;
};

void print(const SobolCommand& command, const LiftTable& lifts, const UncertaintyProblem& problem,
           const numerics::SobolResult& r) {
  if (const std::string failure = sobol_failure(problem, r); !failure.empty())
    throw CommandFailure("sobol: " + failure, kExitNumerical);
  Document d = sampling_document(command.sampling, lifts, problem);
  d.title = fmt::format("Sobol indices of a_cr of {} (Saltelli 2010, Jansen)", problem.nominal.name);
  d.add("bootstrap", "", std::int64_t{command.bootstrap});
  d.add("bootstrap_blocks", "", std::int64_t(numerics::sobol_block_count(problem.samples)));
  std::vector<Entry> result = field_entries(r);
  insert_after(result, "excluded_rows",
               {"model_evaluations", "", std::int64_t(sobol_model_evaluations(problem))});
  d.add_entries(std::move(result));
  d.add_field_table("indices", sobol_index_rows(problem, r));
  d.notes = {
      "S1: first-order index (Saltelli 2010); ST: total index (Jansen); 95 % bootstrap-t block-bootstrap "
      "intervals, empty where the status says why (too few rows for the tails)."};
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
  const std::vector<double> all = gather_values(numerics::sobol_block_numbers(mine));
  if (!is_root_process()) return;
  print(command, lifts, problem,
        numerics::sobol_indices(plan, numerics::sobol_blocks_from_numbers(all, problem.inputs.size())));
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
