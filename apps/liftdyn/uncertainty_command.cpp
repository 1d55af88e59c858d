#include <fmt/format.h>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"
#include "options.hpp"
#include "output.hpp"
#include "sampling_options.hpp"

namespace liftdyn::cli {
namespace {

struct UncertaintyCommand {
  SamplingOptions sampling;
  double n_required = 1.0;
  std::string format;
};

/// Every rank computes its chunks; rank 0 gets all of them (two gathers and one sum per run).
UncertaintyPartial gather_partial(const UncertaintyProblem& problem, int threads) {
  const auto [first, end] = rank_range(uncertainty_chunk_count(problem));
  const UncertaintyPartial mine = run_uncertainty_chunks(problem, first, end, threads);
  UncertaintyPartial all;
  all.first_chunk = 0;
  all.chunks = gather_values(mine.chunks);
  all.histogram = sum_counts(mine.histogram);
  return all;
}

std::string quantile_name(double p) { return fmt::format("q{:02.0f}", 100.0 * p); }

void print(const UncertaintyCommand& command, const LiftTable& lifts, const UncertaintyProblem& problem,
           const UncertaintySummary& s) {
  Document d = sampling_document(command.sampling, lifts, problem);
  d.title = fmt::format("Monte Carlo distribution of a_cr of {}", problem.nominal.name);
  d.add("n_required", "-", problem.n_required);
  d.add("outcomes", "",
        Group{{{"found", "", std::int64_t(s.found)},
               {"no_crossing", "", std::int64_t(s.no_crossing)},
               {"unstable_at_maximum", "", std::int64_t(s.unstable_at_maximum)},
               {"failed", "", std::int64_t(s.failed)}}});
  d.add("outside_histogram", "", std::int64_t(s.outside_histogram));
  // One table (the CSV): the statistics, then one `histogram` row per bin (value = bin centre,
  // [ci95_lower, ci95_upper) = the bin's edges, count = its samples). a_cr values in m, probabilities -.
  Table& table = d.add_table("statistics");
  table.columns = {{"statistic", ""},        {"value", "m or -"}, {"ci95_lower", "m or -"},
                   {"ci95_upper", "m or -"}, {"samples", ""},     {"count", ""}};
  auto row = [&](const std::string& name, const Estimate& e, std::uint64_t n, Value count) {
    table.add_row({name, number(e.value), number(e.lower), number(e.upper), std::int64_t(n), count});
  };
  row("mean_a_cr", s.mean, s.found, nullptr);
  row("sd_a_cr", s.sd, s.found, nullptr);
  for (const QuantileEstimate& q : s.quantiles)
    row(quantile_name(q.probability) + "_a_cr", q.a_cr, s.found, nullptr);
  row("p_unstable", s.p_unstable, s.decided, std::int64_t(s.unstable_at_a0));
  row("p_below_required", s.p_below_required, s.decided, std::int64_t(s.below_required));
  for (const HistogramBin& b : s.histogram)
    table.add_row({"histogram", 0.5 * (b.lower + b.upper), b.lower, b.upper, std::int64_t(s.found),
                   std::int64_t(b.count)});
  d.notes = {
      "P(a0 <= a_cr): the as-built a0 is unstable; P(a0 / a_cr < n_required): the margin falls short."};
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
