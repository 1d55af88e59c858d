#include <fmt/format.h>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "sampling_options.hpp"

namespace liftdyn::cli {
namespace {

struct UncertaintyCommand {
  SamplingOptions sampling;
  double n_required = UncertaintyProblem{}.n_required;
  std::string format;
};

/// Every rank computes its chunks; rank 0 gets all of them (two gathers and one sum per run) and shows
/// its own samples' progress on a terminal.
UncertaintyPartial gather_partial(const UncertaintyProblem& problem, int threads) {
  const auto [first, end] = rank_range(uncertainty_chunk_count(problem));
  Progress progress;
  const UncertaintyPartial mine = run_uncertainty_chunks(problem, first, end, threads,
                                                         terminal_progress(progress, "uncertainty samples"));
  progress.clear();
  UncertaintyPartial all;
  all.first_chunk = 0;
  all.chunks = gather_values(mine.chunks);
  all.histogram = sum_counts(mine.histogram);
  return all;
}

void print(const UncertaintyCommand& command, const LiftTable& lifts, const UncertaintyProblem& problem,
           const UncertaintySummary& s) {
  if (s.failed == s.samples) {
    throw CommandFailure(fmt::format("uncertainty: all {} samples failed: {}", s.samples,
                                     describe_sample_failure(problem, s.first_failed)),
                         kExitNumerical);
  }
  Document d = sampling_document(command.sampling, lifts, problem);
  d.title = fmt::format("Monte Carlo distribution of a_cr of {}", problem.nominal.name);
  d.add("n_required", "-", problem.n_required);
  std::vector<Entry> counts = field_entries(s);
  insert_after(counts, "failures", {"failure_message", "", uncertainty_failure_message(problem, s)});
  d.add_entries(std::move(counts));
  // The statistics (the CSV's first block): a_cr values in m, probabilities -; an interval end that
  // cannot be given honestly is empty and `status` says why.
  d.add_field_table("statistics", uncertainty_statistics(s));
  // The histogram of the found samples: its own table (CSV: a second block after a blank line).
  d.add_field_table("histogram", s.histogram).csv_block = true;
  d.notes = {"P(a0 <= a_cr): the as-built a0 is unstable; P(a0 / a_cr < n_required): the margin falls short.",
             "Intervals 95 %: quantiles from exact order-statistic ranks, probabilities Clopper-Pearson, "
             "mean and sd "
             "by the studentized bootstrap (docs/uncertainty.md)."};
  emit(d, parse_format(command.format), command.sampling.output);
}

void run(const UncertaintyCommand& command) {
  const LiftTable lifts = command.sampling.lift.load();
  const UncertaintyProblem problem = command.sampling.problem(lifts, command.n_required);
  const UncertaintyPartial all = gather_partial(problem, command.sampling.threads);
  if (!is_root_process()) return;
  print(command, lifts, problem, summarize_uncertainty(problem, all));
}

}  // namespace

void register_uncertainty_command(CLI::App& app) {
  auto [sub, command] = add_command<UncertaintyCommand>(
      app, "uncertainty",
      "Monte Carlo distribution of a_cr and the probability that a0 or its margin falls short", run);
  add_sampling_options(sub, command->sampling);
  sub->add_option("--n-required", command->n_required, "required safety factor n = a0 / a_cr (default 1)")
      ->check(positive_finite());
  add_format_option(sub, command->format, {"table", "csv", "json"});
}

}  // namespace liftdyn::cli
