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

nlohmann::json estimate_json(const Estimate& e) {
  return {{"value", json_number(e.value)},
          {"ci95_lower", json_number(e.lower)},
          {"ci95_upper", json_number(e.upper)}};
}

std::string quantile_name(double p) { return fmt::format("q{:02.0f}", 100.0 * p); }

void print(const UncertaintyCommand& command, const UncertaintyProblem& problem,
           const UncertaintySummary& s) {
  const std::string criterion = uncertainty_criterion_name(problem.criterion);
  if (command.format == "json") {
    nlohmann::json quantiles = nlohmann::json::array();
    for (const QuantileEstimate& q : s.quantiles) {
      nlohmann::json e = estimate_json(q.a_cr);
      e["probability"] = q.probability;
      quantiles.push_back(e);
    }
    nlohmann::json histogram = nlohmann::json::array();
    for (const HistogramBin& b : s.histogram)
      histogram.push_back({{"lower", b.lower}, {"upper", b.upper}, {"count", b.count}});
    nlohmann::json p_unstable = estimate_json(s.p_unstable), p_below = estimate_json(s.p_below_required);
    p_unstable["count"] = s.unstable_at_a0;
    p_below["count"] = s.below_required;
    nlohmann::json out = sampling_header(command.sampling, problem);
    out["units"] = {{"a_cr", "m"},
                    {"mean", "m"},
                    {"sd", "m"},
                    {"quantiles", "m"},
                    {"histogram", "m"},
                    {"p_unstable", "1"},
                    {"p_below_required", "1"},
                    {"n_required", "1"}};
    out["n_required"] = problem.n_required;
    out["outcomes"] = {{"found", s.found},
                       {"no_crossing", s.no_crossing},
                       {"unstable_at_maximum", s.unstable_at_maximum},
                       {"failed", s.failed}};
    out["mean"] = estimate_json(s.mean);
    out["sd"] = estimate_json(s.sd);
    out["quantiles"] = quantiles;
    out["p_unstable"] = p_unstable;
    out["p_below_required"] = p_below;
    out["probability_samples"] = s.decided;
    out["histogram"] = histogram;
    out["outside_histogram"] = s.outside_histogram;
    emit(out.dump(2) + "\n");
    return;
  }
  TextTable table;
  table.columns = {"statistic", "value", "ci95_lower", "ci95_upper", "samples", "count"};
  auto row = [&](const std::string& name, const Estimate& e, std::uint64_t n, const std::string& count) {
    table.rows.push_back({name, format_number(e.value), format_number(e.lower), format_number(e.upper),
                          std::to_string(n), count});
  };
  row("mean_a_cr", s.mean, s.found, "");
  row("sd_a_cr", s.sd, s.found, "");
  for (const QuantileEstimate& q : s.quantiles)
    row(quantile_name(q.probability) + "_a_cr", q.a_cr, s.found, "");
  row("p_unstable", s.p_unstable, s.decided, std::to_string(s.unstable_at_a0));
  row("p_below_required", s.p_below_required, s.decided, std::to_string(s.below_required));
  if (command.format == "csv") {
    // Histogram rows: value = bin centre, [ci95_lower, ci95_upper) = the bin's edges, count = its samples.
    for (const HistogramBin& b : s.histogram) {
      table.rows.push_back({"histogram", format_number(0.5 * (b.lower + b.upper)), format_number(b.lower),
                            format_number(b.upper), std::to_string(s.found), std::to_string(b.count)});
    }
    emit(render_csv(table));
    return;
  }
  std::string text = sampling_summary(command.sampling, problem);
  text += fmt::format(
      "n_required {}; outcomes: {} found, {} stable on the whole range, {} unstable on the whole "
      "range, {} failed\n\n",
      format_number(problem.n_required), s.found, s.no_crossing, s.unstable_at_maximum, s.failed);
  text += render_table(table);
  text += fmt::format(
      "\nP(a0 <= a_cr): the as-built a0 is unstable; P(a0 / a_cr < n_required): the margin falls short.\n"
      "Histogram ({} bins, {} found samples outside): --format csv or json.\n",
      s.histogram.size(), s.outside_histogram);
  emit(text);
}

void run(const UncertaintyCommand& command) {
  const UncertaintyProblem problem = command.sampling.problem(command.n_required);
  const UncertaintyPartial all = gather_partial(problem, command.sampling.threads);
  if (!is_root_process()) return;
  print(command, problem, summarize_uncertainty(problem, all));
}

}  // namespace

void register_uncertainty_command(CLI::App& app) {
  auto command = std::make_shared<UncertaintyCommand>();
  CLI::App* sub = app.add_subcommand(
      "uncertainty",
      "Monte Carlo distribution of a_cr and the probability that a0 or its margin falls short");
  add_sampling_options(sub, command->sampling);
  sub->add_option("--n-required", command->n_required, "required safety factor n = a0 / a_cr (default 1)")
      ->check(positive_finite());
  add_format_option(sub, command->format, {"table", "csv", "json"});
  sub->callback([command] { run(*command); });
}

}  // namespace liftdyn::cli
