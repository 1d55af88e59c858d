/// The sampling studies of docs/uncertainty.md: the Monte Carlo distribution of a_cr (`uncertainty`)
/// and its Sobol indices (`sobol`), thin over the library calls the program makes, run without the GIL
/// with Ctrl-C and a progress callable (python_progress()). python/liftdyn/_sampling.py wraps the
/// dicts returned here in result objects.

#include <limits>
#include <sstream>

#include "bindings.hpp"
#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/global_sensitivity.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn::python {
namespace {

py::object optional(const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); }

py::dict estimate(const Estimate& e) {
  py::dict d;
  d["value"] = optional(e.value);
  d["ci95_lower"] = optional(e.lower);
  d["ci95_upper"] = optional(e.upper);
  d["status"] = e.status;
  return d;
}

/// The entries both results start with, as the program's outputs do: lift, criterion, inputs, seed.
py::dict problem_dict(const UncertaintyProblem& problem) {
  py::dict inputs;
  for (const UncertainInput& in : problem.inputs)
    inputs[model_input_name(in.input)] = in.distribution.describe();
  py::dict d;
  d["lift"] = problem.nominal.name;
  d["criterion"] = enum_name(problem.criterion);
  d["inputs"] = inputs;
  d["seed"] = problem.seed;
  return d;
}

py::dict uncertainty_dict(const UncertaintyProblem& problem, const UncertaintySummary& s) {
  py::dict d = problem_dict(problem);
  d["samples"] = s.samples;
  d["n_required"] = problem.n_required;
  d["found"] = s.found;
  d["no_crossing"] = s.no_crossing;
  d["unstable_at_maximum"] = s.unstable_at_maximum;
  d["failed"] = s.failed;
  py::dict failures;
  for (int k = 0; k < kSampleFailureKinds; ++k)
    failures[sample_failure_name(static_cast<SampleFailure>(k))] = s.failures[k];
  d["failures"] = failures;
  d["first_failure"] = s.failed == 0 ? py::object(py::none())
                                     : py::object(py::str(describe_sample_failure(problem, s.first_failed)));
  d["mean_a_cr"] = estimate(s.mean);
  d["sd_a_cr"] = estimate(s.sd);
  py::dict quantiles;
  for (const QuantileEstimate& q : s.quantiles) quantiles[py::float_(q.probability)] = estimate(q.a_cr);
  d["quantiles_a_cr"] = quantiles;
  d["unstable_at_a0"] = s.unstable_at_a0;
  d["below_required"] = s.below_required;
  d["decided"] = s.decided;
  d["p_unstable"] = estimate(s.p_unstable);
  d["p_below_required"] = estimate(s.p_below_required);
  std::vector<double> lower, upper;
  std::vector<std::uint64_t> count;
  for (const HistogramBin& b : s.histogram) {
    lower.push_back(b.lower);
    upper.push_back(b.upper);
    count.push_back(b.count);
  }
  d["histogram_lower"] = py::array_t<double>(static_cast<py::ssize_t>(lower.size()), lower.data());
  d["histogram_upper"] = py::array_t<double>(static_cast<py::ssize_t>(upper.size()), upper.data());
  d["histogram_count"] = py::array_t<std::uint64_t>(static_cast<py::ssize_t>(count.size()), count.data());
  d["outside_histogram"] = s.outside_histogram;
  d["below_histogram"] = s.below_histogram;
  d["above_histogram"] = s.above_histogram;
  return d;
}

py::dict sobol_dict(const UncertaintyProblem& problem, const numerics::SobolPlan& plan,
                    const numerics::SobolResult& r) {
  py::dict d = problem_dict(problem);
  d["samples"] = problem.samples;
  d["bootstrap"] = plan.bootstrap;
  d["model_evaluations"] = sobol_model_evaluations(problem);
  d["rows"] = r.rows;
  d["excluded_rows"] = r.excluded;
  d["ok"] = r.ok();
  d["status"] = r.message;
  d["mean"] = r.ok() ? optional(r.mean) : py::none();
  d["variance"] = r.ok() ? optional(r.variance) : py::none();
  py::list names;
  for (const UncertainInput& in : problem.inputs) names.append(model_input_name(in.input));
  d["parameters"] = names;
  const auto column = [&](const std::vector<numerics::SobolIndex>& v, auto member) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) out.mutable_at(static_cast<py::ssize_t>(i)) = member(v[i]);
    return out;
  };
  const auto statuses = [&](const std::vector<numerics::SobolIndex>& v) {
    py::list out;
    for (const numerics::SobolIndex& index : v) out.append(index.status);
    return out;
  };
  // An interval the library leaves empty (its status says why) is NaN here, as pandas marks a missing value.
  const double none = std::numeric_limits<double>::quiet_NaN();
  const auto estimate = [](const numerics::SobolIndex& i) { return i.estimate; };
  const auto lower = [none](const numerics::SobolIndex& i) { return i.lower.value_or(none); };
  const auto upper = [none](const numerics::SobolIndex& i) { return i.upper.value_or(none); };
  d["S1"] = column(r.first, estimate);
  d["S1_ci95_lower"] = column(r.first, lower);
  d["S1_ci95_upper"] = column(r.first, upper);
  d["S1_status"] = statuses(r.first);
  d["ST"] = column(r.total, estimate);
  d["ST_ci95_lower"] = column(r.total, lower);
  d["ST_ci95_upper"] = column(r.total, upper);
  d["ST_status"] = statuses(r.total);
  return d;
}

}  // namespace

UncertaintyProblem sampling_problem(const LiftParameters& p, const std::string& spec, bool spec_is_text,
                                    std::uint64_t samples, std::uint64_t max_samples, std::uint64_t seed,
                                    const std::string& criterion, double n_required,
                                    const std::string& model) {
  numerics::require_samples(samples, max_samples);
  std::vector<UncertainInput> inputs;
  if (spec_is_text) {
    std::istringstream in(spec);
    inputs = parse_uncertainty_spec(in, "<spec>");
  } else {
    inputs = read_uncertainty_spec(spec);
  }
  return make_uncertainty_problem(p, std::move(inputs), parse_enum<UncertaintyCriterion>(criterion),
                                  parse_enum<ModelVariant>(model), samples, seed, n_required);
}

void bind_sampling(py::module_& m) {
  // A malformed spec is bad input: ValueError with the reader's message ("<spec>:2: column 'p2' ...").
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const UncertaintySpecError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def(
      "_uncertainty",
      [](const LiftParameters& p, const std::string& spec, bool spec_is_text, std::uint64_t samples,
         std::uint64_t seed, const std::string& criterion, double n_required, const std::string& model,
         int threads, std::uint64_t max_samples, const py::object& progress) {
        const UncertaintyProblem problem =
            sampling_problem(p, spec, spec_is_text, samples, max_samples, seed, criterion, n_required, model);
        const numerics::Progress report = python_progress(progress);
        UncertaintySummary summary;
        {
          const py::gil_scoped_release release;
          const UncertaintyPartial all =
              run_uncertainty_chunks(problem, 0, uncertainty_chunk_count(problem), threads, report);
          summary = summarize_uncertainty(problem, all);
        }
        return uncertainty_dict(problem, summary);
      },
      py::arg("p"), py::arg("spec"), py::arg("spec_is_text"), py::arg("samples"), py::arg("seed"),
      py::arg("criterion"), py::arg("n_required"), py::arg("model"), py::arg("threads"),
      py::arg("max_samples"), py::arg("progress"));
  m.def(
      "_sobol",
      [](const LiftParameters& p, const std::string& spec, bool spec_is_text, std::uint64_t samples,
         std::uint64_t seed, const std::string& criterion, const std::string& model, int bootstrap,
         int threads, std::uint64_t max_samples, const py::object& progress) {
        const UncertaintyProblem problem =
            sampling_problem(p, spec, spec_is_text, samples, max_samples, seed, criterion, 1.0, model);
        const numerics::SobolPlan plan = sobol_plan(problem, bootstrap);
        const numerics::Progress report = python_progress(progress);
        numerics::SobolResult result;
        {
          const py::gil_scoped_release release;
          result = numerics::sobol_indices(
              plan,
              run_sobol_blocks(problem, plan, 0, numerics::sobol_block_count(plan.samples), threads, report));
        }
        return sobol_dict(problem, plan, result);
      },
      py::arg("p"), py::arg("spec"), py::arg("spec_is_text"), py::arg("samples"), py::arg("seed"),
      py::arg("criterion"), py::arg("model"), py::arg("bootstrap"), py::arg("threads"),
      py::arg("max_samples"), py::arg("progress"));
  m.attr("DEFAULT_MAX_SAMPLES") = numerics::kDefaultMaxSamples;
  m.attr("DEFAULT_N_REQUIRED") = UncertaintyProblem{}.n_required;
  m.attr("DEFAULT_BOOTSTRAP") = numerics::SobolPlan{}.bootstrap;
}

}  // namespace liftdyn::python
