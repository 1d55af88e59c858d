/// The reliability analysis of docs/reliability-analysis.md (`liftdyn reliability` and
/// `reliability-design`), thin over the library calls the program makes, run without the GIL: the
/// results as dicts with the program's JSON keys, which python/liftdyn/_reliability.py wraps.

#include "liftdyn/shiplift/reliability.hpp"

#include "bindings.hpp"
#include "liftdyn/shiplift/reliability_hd_design.hpp"

namespace liftdyn::python {
namespace {

py::object optional_number(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::none();
}

/// parameter -> value of the uncertain inputs, or None without a design point.
py::object per_parameter(const ReliabilityResult& r, bool importance) {
  if (r.design_points.empty()) return py::none();
  const ReliabilityDesignPoint& p = r.design_points[0];
  py::dict d;
  for (std::size_t i = 0; i < r.parameters.size(); ++i)
    d[py::str(r.parameters[i])] = importance ? p.importance[i] : p.x[i];
  return d;
}

py::dict problem_entries(const UncertaintyProblem& problem) {
  py::dict inputs;
  for (const UncertainInput& in : problem.inputs)
    inputs[model_input_name(in.input)] = in.distribution.describe();
  py::dict d;
  d["lift"] = problem.nominal.name;
  d["criterion"] = enum_name(problem.criterion);
  d["n_required"] = problem.n_required;
  d["inputs"] = inputs;
  return d;
}

ReliabilityOptions options(ReliabilityMethod method, std::uint64_t samples, std::uint64_t seed, int threads,
                           double target_cov, std::uint64_t max_samples) {
  ReliabilityOptions o;
  o.method = method;
  o.samples = samples;
  o.seed = seed;
  o.threads = threads;
  o.target_cov = target_cov;
  o.max_samples = max_samples;
  return o;
}

py::dict reliability_dict(const UncertaintyProblem& problem, const ReliabilityResult& r) {
  py::dict d = problem_entries(problem);
  py::list names;
  for (const std::string& name : r.parameters) names.append(name);
  d["parameters"] = names;
  d["method"] = enum_name(r.method);
  d["beta"] = optional_number(r.beta);
  d["pf"] = optional_number(r.pf);
  d["pf_ci95_lower"] = optional_number(r.pf_lower);
  d["pf_ci95_upper"] = optional_number(r.pf_upper);
  d["cov"] = optional_number(r.cov);
  d["design_point"] = per_parameter(r, false);
  d["importance"] = per_parameter(r, true);
  d["a_cr_at_design_point"] =
      r.design_points.empty() ? py::none() : py::object(py::float_(r.design_points[0].a_cr));
  d["form_status"] = enum_name(r.form_status);
  d["pf_form"] = optional_number(r.pf_form);
  d["pf_breitung"] = optional_number(r.pf_breitung);
  d["pf_hohenbichler"] = optional_number(r.pf_hohenbichler);
  d["pf_tvedt"] = optional_number(r.pf_tvedt);
  d["curvatures"] = r.curvatures;
  d["levels"] = r.levels;
  d["failing_samples"] = r.failing_samples;
  d["model_evaluations"] = r.model_evaluations;
  d["model_failures"] = r.model_failures;
  d["design_points"] = r.design_points.size();
  d["status"] = enum_name(r.status);
  d["message"] = r.message;
  return d;
}

/// The check's entries of a design (the program's pf_check* and cov_check).
void add_check(py::dict& d, const ReliabilityResult& c, std::uint64_t samples) {
  d["check_method"] = "importance";
  d["check_samples"] = samples;
  d["pf_check"] = optional_number(c.pf);
  d["pf_check_ci95_lower"] = optional_number(c.pf_lower);
  d["pf_check_ci95_upper"] = optional_number(c.pf_upper);
  d["cov_check"] = optional_number(c.cov);
}

}  // namespace

void bind_reliability(py::module_& m) {
  m.def(
      "_reliability",
      [](const LiftParameters& p, const std::string& spec, bool spec_is_text, const std::string& method,
         std::uint64_t samples, std::uint64_t seed, const std::string& criterion, double n_required,
         const std::string& model, int threads, double target_cov, std::uint64_t max_samples,
         int design_points) {
        const UncertaintyProblem problem =
            sampling_problem(p, spec, spec_is_text, 1, max_samples, seed, criterion, n_required, model);
        ReliabilityOptions o =
            options(parse_enum<ReliabilityMethod>(method), samples, seed, threads, target_cov, 0);
        o.max_design_points = design_points;
        ReliabilityResult r;
        {
          const py::gil_scoped_release release;
          r = run_reliability(problem, o);
        }
        py::dict d = reliability_dict(problem, r);
        d["samples"] = samples;
        d["seed"] = seed;
        return d;
      },
      py::arg("p"), py::arg("spec"), py::arg("spec_is_text"), py::arg("method"), py::arg("samples"),
      py::arg("seed"), py::arg("criterion"), py::arg("n_required"), py::arg("model"), py::arg("threads"),
      py::arg("target_cov"), py::arg("max_samples"), py::arg("design_points"));
  m.def(
      "_reliability_design",
      [](const LiftParameters& p, const std::string& spec, bool spec_is_text, double pf_target,
         const std::string& vary, std::uint64_t samples, std::uint64_t seed, const std::string& criterion,
         double n_required, const std::string& model, int threads, double H_min, double H_max, double d_min,
         double d_max, const std::string& cost) {
        const UncertaintyProblem problem = sampling_problem(
            p, spec, spec_is_text, 1, numerics::kDefaultMaxSamples, seed, criterion, n_required, model);
        const ReliabilityOptions check =
            options(ReliabilityMethod::kImportance, samples, seed, threads, 0.0, 0);
        py::dict d = problem_entries(problem);
        d["vary"] = vary;
        d["pf_target"] = pf_target;
        if (vary == "a0") {
          ReliabilityDesign r;
          {
            const py::gil_scoped_release release;
            r = reliability_design_a0(problem, pf_target, check);
          }
          d["a0"] = optional_number(r.a0);
          d["delta_a0"] = r.delta;
          d["beta_form"] = optional_number(r.beta_form);
          d["pf_form"] = optional_number(r.pf_form);
          add_check(d, r.check, samples);
          d["model_evaluations"] = r.model_evaluations;
          d["status"] = enum_name(r.status);
          d["message"] = r.message;
          return d;
        }
        if (vary != "H,d") throw std::invalid_argument("vary must be 'a0' or 'H,d', got '" + vary + "'");
        HdDesignOptions hd;
        hd.box = {H_min, H_max, d_min, d_max};
        hd.variant = problem.variant;
        const HdCost kind = parse_enum<HdCost>(cost);
        ReliabilityHdDesign r;
        {
          const py::gil_scoped_release release;
          r = reliability_design_hd(problem, pf_target, hd, check, kind);
        }
        if (r.status == ReliabilityStatus::kInfeasible) throw std::invalid_argument(r.message);
        d["cost"] = enum_name(kind);
        d["H"] = optional_number(r.H);
        d["d"] = optional_number(r.d);
        d["cost_value"] = optional_number(r.cost);
        d["a_cr"] = optional_number(r.a_cr);
        d["K"] = optional_number(r.K);
        d["R"] = optional_number(r.R);
        d["performance_measure"] = optional_number(r.performance);
        d["constraint_active"] = r.constraint_active;
        py::dict unconstrained;
        unconstrained["H"] = r.H_unconstrained;
        unconstrained["d"] = r.d_unconstrained;
        unconstrained["cost_value"] = r.cost_unconstrained;
        unconstrained["performance_measure"] = r.performance_unconstrained;
        d["unconstrained"] = unconstrained;
        d["beta_form"] = r.check.design_points.empty()
                             ? py::none()
                             : py::object(py::float_(r.check.design_points[0].beta));
        d["pf_form"] = optional_number(r.check.pf_form);
        d["design_point"] = per_parameter(r.check, false);
        d["importance"] = per_parameter(r.check, true);
        add_check(d, r.check, samples);
        d["model_evaluations"] = r.model_evaluations;
        d["status"] = enum_name(r.status);
        d["message"] = r.message;
        return d;
      },
      py::arg("p"), py::arg("spec"), py::arg("spec_is_text"), py::arg("pf_target"), py::arg("vary"),
      py::arg("samples"), py::arg("seed"), py::arg("criterion"), py::arg("n_required"), py::arg("model"),
      py::arg("threads"), py::arg("H_min"), py::arg("H_max"), py::arg("d_min"), py::arg("d_max"),
      py::arg("cost"));
  m.attr("DEFAULT_DESIGN_CHECK_SAMPLES") = kDesignCheckSamples;
  m.attr("DEFAULT_HD_BOX") = py::make_tuple(HdBox{}.H_min, HdBox{}.H_max, HdBox{}.d_min, HdBox{}.d_max);
}

}  // namespace liftdyn::python
