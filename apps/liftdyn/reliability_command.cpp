#include <fmt/format.h>

#include <tuple>

#include "commands.hpp"
#include "distributed.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "liftdyn/shiplift/reliability.hpp"
#include "liftdyn/shiplift/reliability_hd_design.hpp"
#include "options.hpp"
#include "output.hpp"
#include "threads_option.hpp"

namespace liftdyn::cli {
namespace {

/// The options both commands share: the lift, the spec, the limit state and the sampling.
struct ReliabilityInputs {
  LiftOptions lift;
  std::string spec;
  std::string criterion = "static";
  double n_required = 1.0;
  std::optional<std::uint64_t> samples;
  std::optional<std::uint64_t> max_samples;  ///< Not given: 1000 --samples with --target-cov.
  std::uint64_t seed = 0;
  std::optional<double> target_cov;
  int threads = 0;
  std::optional<std::string> output;
  std::string format;

  UncertaintyProblem problem(const LiftTable& lifts) const {
    const LiftParameters nominal = lifts.find(lift.lift).parameters;
    return make_uncertainty_problem(nominal, read_uncertainty_spec(spec),
                                    parse_enum<UncertaintyCriterion>(criterion), lift.variant(), 1, seed,
                                    n_required);
  }
  ReliabilityOptions options(ReliabilityMethod method) const {
    ReliabilityOptions o;
    o.method = method;
    // Under mpirun the sampling is split over the ranks (each gets every block before the sums, so
    // every rank holds the same estimate and rank 0 prints it).
    if (process_count() > 1) {
      o.sharing.range = [](std::uint64_t count) { return rank_range(count); };
      o.sharing.all_gather = [](const std::vector<double>& mine) { return all_gather_numbers(mine); };
    }
    o.samples = samples.value_or(0);
    o.seed = seed;
    o.threads = threads;
    o.target_cov = target_cov.value_or(0.0);
    // With --target-cov the rounds stop at --max-samples evaluations (default 1000 N: the library's).
    o.max_samples = max_samples.value_or(0);
    if (samples) numerics::require_samples(*samples, max_samples.value_or(numerics::kDefaultMaxSamples));
    return o;
  }
  /// The document's first entries: the lift, the limit state and the spec's inputs.
  Document document(const LiftTable& lifts, const UncertaintyProblem& problem) const {
    Document d = lift.document(lifts);
    d.add("lift", "", problem.nominal.name);
    d.add("criterion", "", enum_name(problem.criterion));
    d.add("n_required", "-", problem.n_required);
    d.add("spec", "", spec);
    Group inputs;
    for (const UncertainInput& in : problem.inputs)
      inputs.entries.push_back({model_input_name(in.input), "", in.distribution.describe()});
    d.add("inputs", "", inputs);
    return d;
  }
};

void add_inputs_options(CLI::App* sub, ReliabilityInputs& in) {
  add_lift_options(sub, in.lift);
  sub->add_option("--spec", in.spec, "uncertainty spec CSV (the format of `uncertainty`, docs/cli.md)")
      ->required();
  sub->add_option("--criterion", in.criterion,
                  "a_cr of the limit state: static (det S = 0, default), eigen or eq18")
      ->check(CLI::IsMember(enum_name_list<UncertaintyCriterion>()));
  sub->add_option("--n-required", in.n_required,
                  "required safety factor: failure where a0 <= n_required a_cr (default 1: instability)")
      ->check(positive_finite());
  sub->add_option(
         "--max-samples", in.max_samples,
         "most samples of a run: --samples above it is refused, --target-cov stops there (default 1e10 and "
         "1000 --samples)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  sub->add_option("--seed", in.seed, "seed of the counter-based generator (0 .. 2^64 - 1, default 0)")
      ->check(unsigned_64_integer());
  sub->add_option("--target-cov", in.target_cov,
                  "sampling: add rounds of --samples (subset: double them) until the c.o.v. is <= C")
      ->check(positive_finite());
  add_threads_option(sub, in.threads);
  add_output_option(sub, in.output);
  add_format_option(sub, in.format, {"table", "json", "csv"});
}

struct ReliabilityCommand {
  ReliabilityInputs in;
  std::string method;
  int design_points = 4;
};

/// parameter -> value of each uncertain input, with its unit (or none: the importance factors, [-], share
/// their names with the design point, and one name has one unit in a document).
Group per_parameter(const std::vector<std::string>& names, const std::vector<double>& values, bool units) {
  Group g;
  for (std::size_t i = 0; i < names.size(); ++i)
    g.entries.push_back({names[i], units ? parameter_unit(names[i]) : "", values[i]});
  return g;
}

/// `design_point` and `importance` (the first design point's), or nothing for each without one.
void add_design_point(Document& d, const ReliabilityResult& r) {
  if (r.design_points.empty()) {
    d.add("design_point", "", nullptr);
    d.add("importance", "", nullptr);
    return;
  }
  d.add("design_point", "", per_parameter(r.parameters, r.design_points[0].x, true));
  d.add("importance", "", per_parameter(r.parameters, r.design_points[0].importance, false));
}

void run(const ReliabilityCommand& command) {
  const ReliabilityMethod method = parse_enum<ReliabilityMethod>(command.method);
  const ReliabilityInputs& in = command.in;
  if (is_sampling_method(method) && !in.samples)
    throw std::invalid_argument(fmt::format("--samples is required for --method {}", command.method));
  if (!is_sampling_method(method) && (in.samples || in.target_cov))
    throw std::invalid_argument(fmt::format("--{} applies to the sampling methods, not to --method {}",
                                            in.samples ? "samples" : "target-cov", command.method));
  const LiftTable lifts = in.lift.load();
  const UncertaintyProblem problem = in.problem(lifts);
  ReliabilityOptions options = in.options(method);
  options.max_design_points = command.design_points;
  const ReliabilityResult r = run_reliability(problem, options);
  Document d = in.document(lifts, problem);
  d.title = fmt::format("probability that a0 <= {} a_cr ({}) for {}", problem.n_required,
                        enum_name(problem.criterion), problem.nominal.name);
  d.add("method", "", enum_name(r.method));
  if (is_sampling_method(method)) {
    d.add("samples", "", std::int64_t(options.samples));
    d.add("seed", "", std::to_string(options.seed));
  }
  d.add("beta", "-", number(r.beta));
  d.add("pf", "-", number(r.pf));
  d.add("pf_ci95_lower", "-", number(r.pf_lower));
  d.add("pf_ci95_upper", "-", number(r.pf_upper));
  d.add("cov", "-", number(r.cov));
  add_design_point(d, r);
  d.add("a_cr_at_design_point", "m", r.design_points.empty() ? Value() : Value(r.design_points[0].a_cr));
  if (method == ReliabilityMethod::kForm || method == ReliabilityMethod::kSorm ||
      method == ReliabilityMethod::kImportance)
    d.add("form_status", "", enum_name(r.form_status));
  if (method != ReliabilityMethod::kForm && method != ReliabilityMethod::kSubset &&
      method != ReliabilityMethod::kMonteCarlo)
    d.add("pf_form", "-", number(r.pf_form));
  if (method == ReliabilityMethod::kSorm) {
    d.add("pf_breitung", "-", number(r.pf_breitung));
    d.add("pf_hohenbichler", "-", number(r.pf_hohenbichler));
    d.add("pf_tvedt", "-", number(r.pf_tvedt));
    d.add("curvatures", "-", Numbers(r.curvatures));
  }
  if (method == ReliabilityMethod::kSubset) d.add("levels", "", std::int64_t(r.levels));
  if (is_sampling_method(method)) d.add("failing_samples", "", std::int64_t(r.failing_samples));
  d.add("model_evaluations", "", std::int64_t(r.model_evaluations));
  d.add("model_failures", "", std::int64_t(r.model_failures));
  d.add("status", "", enum_name(r.status));
  d.add("message", "", r.message);
  if (r.design_points.size() > 1) {  // multi-FORM found more than the first (design_point above)
    Table& points = d.add_table("design_points");
    points.columns = {{"beta", "-"}};
    for (const std::string& name : r.parameters) points.columns.push_back({name, parameter_unit(name)});
    for (const std::string& name : r.parameters) points.columns.push_back({"alpha2_" + name, "-"});
    for (const ReliabilityDesignPoint& p : r.design_points) {
      std::vector<Value> row = {p.beta};
      for (double x : p.x) row.emplace_back(x);
      for (double a : p.importance) row.emplace_back(a);
      points.add_row(std::move(row));
    }
  }
  d.notes = {
      "Pf = P(a0 <= n_required a_cr) with the spec's inputs mapped to standard normal space; FORM/SORM have "
      "no interval (asymptotic),",
      "the sampling methods a 95 % interval; an empty pf is never 0: the message says what bounds it "
      "(docs/reliability-analysis.md)."};
  if (r.status == ReliabilityStatus::kNotConverged || r.status == ReliabilityStatus::kDegenerate ||
      r.status == ReliabilityStatus::kSormInvalid)
    d.numerical_failure = "reliability: " + r.message;
  emit(d, parse_format(in.format), in.output);
}

struct DesignCommand {
  ReliabilityInputs in;
  double pf_target = 0.0;
  std::string vary;
  HdBox box;
  bool box_given = false;
  std::optional<std::string> cost;
};

/// The importance-sampling check of a design's document.
void add_check(Document& d, const ReliabilityOptions& check, const ReliabilityResult& c) {
  d.add("check_method", "", "importance");
  d.add("check_samples", "", std::int64_t(check.samples));
  d.add("seed", "", std::to_string(check.seed));
  d.add("pf_check", "-", number(c.pf));
  d.add("pf_check_ci95_lower", "-", number(c.pf_lower));
  d.add("pf_check_ci95_upper", "-", number(c.pf_upper));
  d.add("cov_check", "-", number(c.cov));
}

void run_design_hd(const DesignCommand& command) {
  const ReliabilityInputs& in = command.in;
  const LiftTable lifts = in.lift.load();
  const UncertaintyProblem problem = in.problem(lifts);
  ReliabilityOptions check = in.options(ReliabilityMethod::kImportance);
  if (!in.samples) check.samples = kDesignCheckSamples;
  HdDesignOptions hd;
  hd.box = command.box;
  hd.variant = problem.variant;
  const HdCost cost = parse_enum<HdCost>(command.cost.value_or("a-cr"));
  const ReliabilityHdDesign r = reliability_design_hd(problem, command.pf_target, hd, check, cost);
  if (r.status == ReliabilityStatus::kInfeasible) throw std::invalid_argument(r.message);
  Document d = in.document(lifts, problem);
  d.title = fmt::format("(H, d) of least {} for {} with P(a0 <= {} a_cr) <= {}",
                        cost == HdCost::kRopeVolume ? "rope volume" : "a(H, d)", problem.nominal.name,
                        problem.n_required, command.pf_target);
  d.add("vary", "", command.vary);
  d.add("pf_target", "-", command.pf_target);
  d.add("beta_target", "-", -numerics::normal_quantile(command.pf_target));
  d.add("box", "", field_group(hd.box));
  d.add_fields(hd);  // the rope group, as optimize-hd's
  d.add("cost", "", enum_name(cost));
  d.add("H", "m", number(r.H));
  d.add("d", "m", number(r.d));
  d.add("cost_value", cost == HdCost::kRopeVolume ? "m^3" : "m", number(r.cost));
  d.add("a_cr", "m", number(r.a_cr));
  d.add("K", "N/m", number(r.K));
  d.add("R", "m", number(r.R));
  d.add("performance_measure", "m", number(r.performance));
  d.add("constraint_active", "", r.constraint_active);
  d.add("unconstrained", "",
        Group{{{"H", "m", r.H_unconstrained},
               {"d", "m", r.d_unconstrained},
               {"cost_value", cost == HdCost::kRopeVolume ? "m^3" : "m", r.cost_unconstrained},
               {"performance_measure", "m", number(r.performance_unconstrained)}}});
  const ReliabilityResult& c = r.check;
  d.add("beta_form", "-", c.design_points.empty() ? Value() : Value(c.design_points[0].beta));
  d.add("pf_form", "-", number(c.pf_form));
  add_design_point(d, c);
  add_check(d, check, c);
  d.add("model_evaluations", "", std::int64_t(r.model_evaluations));
  d.add("status", "", enum_name(r.status));
  d.add("message", "", r.message);
  d.notes = {
      "a(H, d): the criterion's a_cr of the nominal lift with K by Eq. (32) and R = hoist_diameter_ratio d / "
      "2 "
      "(optimize-hd); the spec's K and R keep their relative scatter",
      "constraint: the performance measure min g over |u| = beta_target is >= 0 (inverse FORM; "
      "docs/reliability-analysis.md)"};
  if (r.status == ReliabilityStatus::kNotConverged) d.numerical_failure = "reliability-design: " + r.message;
  emit(d, parse_format(in.format), in.output);
}

void run_design(const DesignCommand& command) {
  const ReliabilityInputs& in = command.in;
  if (command.vary != "a0" && command.vary != "H,d")
    throw std::invalid_argument(fmt::format("--vary {}: must be a0 or H,d", command.vary));
  if (command.vary == "H,d") return run_design_hd(command);
  if (command.box_given || command.cost)
    throw std::invalid_argument(
        "--H-min, --H-max, --d-min, --d-max and --cost apply to --vary H,d, not to --vary a0");
  const LiftTable lifts = in.lift.load();
  const UncertaintyProblem problem = in.problem(lifts);
  ReliabilityOptions check = in.options(ReliabilityMethod::kImportance);
  if (!in.samples) check.samples = kDesignCheckSamples;
  const ReliabilityDesign r = reliability_design_a0(problem, command.pf_target, check);
  Document d = in.document(lifts, problem);
  d.title = fmt::format("smallest mean a0 of {} with P(a0 <= {} a_cr) <= {}", problem.nominal.name,
                        problem.n_required, command.pf_target);
  d.add("vary", "", command.vary);
  d.add("pf_target", "-", command.pf_target);
  d.add("beta_target", "-", -numerics::normal_quantile(command.pf_target));
  d.add("a0", "m", number(r.a0));
  d.add("delta_a0", "m", r.delta);
  d.add("beta_form", "-", number(r.beta_form));
  d.add("pf_form", "-", number(r.pf_form));
  add_check(d, check, r.check);
  d.add("model_evaluations", "", std::int64_t(r.model_evaluations));
  d.add("status", "", enum_name(r.status));
  d.add("message", "", r.message);
  if (r.status == ReliabilityStatus::kNotConverged) d.numerical_failure = "reliability-design: " + r.message;
  emit(d, parse_format(in.format), in.output);
}

}  // namespace

void register_reliability_command(CLI::App& app) {
  auto [sub, command] = add_command<ReliabilityCommand>(
      app, "reliability",
      "probability that a0 <= n_required a_cr by FORM, SORM, importance or subset sampling, or Monte Carlo",
      run);
  sub->add_option("--method", command->method, "form, sorm, importance, subset or monte-carlo")
      ->required()
      ->check(CLI::IsMember(enum_name_list<ReliabilityMethod>()));
  sub->add_option("--samples", command->in.samples,
                  "sampling methods: samples N >= 1 (subset: a level, a multiple of 10)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  sub->add_option("--design-points", command->design_points,
                  "most design points of the multi-FORM search (default 4; 1: plain FORM)")
      ->check(integer_at_least(1));
  add_inputs_options(sub, command->in);
}

void register_reliability_design_command(CLI::App& app) {
  auto [sub, command] = add_command<DesignCommand>(
      app, "reliability-design",
      "smallest mean a0, or (H, d) of least a(H, d), with Pf <= P (inverse FORM), checked by importance "
      "sampling",
      run_design);
  sub->add_option("--pf-target", command->pf_target, "target probability P in (0, 0.5)")
      ->required()
      ->check(positive_finite());
  sub->add_option(
         "--vary", command->vary,
         "the design variables: a0 (its mean) or H,d (lifting height and rope diameter, as optimize-hd)")
      ->required();
  for (auto [flag, value, text] :
       {std::tuple{"--H-min", &command->box.H_min, "--vary H,d: smallest lifting height [m] (default 120)"},
        std::tuple{"--H-max", &command->box.H_max, "--vary H,d: largest lifting height [m] (default 200)"},
        std::tuple{"--d-min", &command->box.d_min, "--vary H,d: smallest rope diameter [m] (default 0.032)"},
        std::tuple{"--d-max", &command->box.d_max,
                   "--vary H,d: largest rope diameter [m] (default 0.080)"}}) {
    sub->add_option_function<double>(
           flag,
           [value = value, given = &command->box_given](double v) {
             *value = v;
             *given = true;
           },
           text)
        ->check(positive_finite());
  }
  sub->add_option("--cost", command->cost,
                  "--vary H,d: the cost minimised, a-cr (a(H, d), optimize-hd's objective; default) or rope "
                  "(rope volume N pi d^2 / 4 H)")
      ->check(CLI::IsMember(enum_name_list<HdCost>()));
  sub->add_option("--samples", command->in.samples,
                  fmt::format("samples of the importance-sampling check (default {})", kDesignCheckSamples))
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 62));
  add_inputs_options(sub, command->in);
}

}  // namespace liftdyn::cli
