#include "liftdyn/numerics/box_search.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>

namespace liftdyn::numerics {
namespace {

/// First trust-region radius of the local search in the unit cube the box is mapped to: a few DIRECT-L
/// cells, never reaching past the cube.
constexpr double kLocalInitialStep = 1e-2;

/// The objective on the unit cube, counting calls and remembering the best finite point.
struct ScaledProblem {
  const std::function<double(const std::vector<double>&)>* objective = nullptr;
  const std::vector<double>* lower = nullptr;
  const std::vector<double>* upper = nullptr;
  std::vector<double> x;  // work buffer in the original coordinates
  std::vector<double> best_u;
  double best_f = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  nlopt_opt running = nullptr;  // the optimiser calling us, stopped when the objective throws
  std::exception_ptr error;     // rethrown after nlopt_optimize returns (never through NLopt's C frames)

  double operator()(const double* u) {
    ++evaluations;
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = unscale(k, u[k]);
    const double f = (*objective)(x);
    if (!std::isfinite(f)) return std::numeric_limits<double>::infinity();
    if (f < best_f) {
      best_f = f;
      best_u.assign(u, u + x.size());
    }
    return f;
  }
  double unscale(std::size_t k, double u) const {
    const double v = (*lower)[k] + u * ((*upper)[k] - (*lower)[k]);
    return std::min(std::max(v, (*lower)[k]), (*upper)[k]);
  }
};

double nlopt_objective(unsigned /*n*/, const double* u, double* /*gradient: derivative-free only*/,
                       void* data) {
  auto& problem = *static_cast<ScaledProblem*>(data);
  try {
    return problem(u);
  } catch (...) {
    problem.error = std::current_exception();
    nlopt_force_stop(problem.running);
    return std::numeric_limits<double>::infinity();
  }
}

using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, decltype(&nlopt_destroy)>;

OptPtr make_opt(nlopt_algorithm algorithm, unsigned n, ScaledProblem& problem, int max_evaluations) {
  OptPtr opt(nlopt_create(algorithm, n), &nlopt_destroy);
  if (!opt) throw std::runtime_error("nlopt_create failed");
  nlopt_set_min_objective(opt.get(), nlopt_objective, &problem);
  nlopt_set_lower_bounds1(opt.get(), 0.0);
  nlopt_set_upper_bounds1(opt.get(), 1.0);
  nlopt_set_maxeval(opt.get(), max_evaluations);
  return opt;
}

nlopt_result run(nlopt_opt opt, ScaledProblem& problem, std::vector<double>& u) {
  problem.running = opt;
  double f = 0.0;
  const nlopt_result code = nlopt_optimize(opt, u.data(), &f);
  if (problem.error) std::rethrow_exception(problem.error);
  return code;
}

}  // namespace

std::string SearchSummary::brief_report() const {
  return fmt::format("{} after {} + {} evaluations (DIRECT-L: {}; polish: {})", enum_name(status),
                     global_evaluations, local_evaluations, global_result, local_result);
}

BoxMinimum minimize_on_box(const std::function<double(const std::vector<double>&)>& objective,
                           const std::vector<double>& lower, const std::vector<double>& upper,
                           const BoxSearchOptions& options) {
  const std::size_t n = lower.size();
  if (n == 0 || upper.size() != n) {
    throw std::invalid_argument(
        fmt::format("need n >= 1 lower and upper bounds, got {} and {}", lower.size(), upper.size()));
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(lower[k]) || !std::isfinite(upper[k]) || !(lower[k] < upper[k])) {
      throw std::invalid_argument(
          fmt::format("bound {} must be finite with lower < upper, got [{}, {}]", k, lower[k], upper[k]));
    }
  }
  if (options.global_max_evaluations < 10 || options.local_max_evaluations < 10) {
    throw std::invalid_argument(fmt::format("evaluation budgets must be >= 10, got {} and {}",
                                            options.global_max_evaluations, options.local_max_evaluations));
  }
  if (!(options.x_tolerance > 0.0) || !std::isfinite(options.x_tolerance)) {
    throw std::invalid_argument(
        fmt::format("x_tolerance must be finite and > 0, got {}", options.x_tolerance));
  }

  ScaledProblem problem;
  problem.objective = &objective;
  problem.lower = &lower;
  problem.upper = &upper;
  problem.x.resize(n);
  BoxMinimum result;
  const auto dim = static_cast<unsigned>(n);

  OptPtr global = make_opt(NLOPT_GN_DIRECT_L, dim, problem, options.global_max_evaluations);
  std::vector<double> u(n, 0.5);
  result.summary.global_result = nlopt_result_to_string(run(global.get(), problem, u));
  result.summary.global_evaluations = problem.evaluations;
  if (problem.best_u.empty()) {
    result.summary.local_result = "not run: no finite objective value";
    result.x.assign(n, std::numeric_limits<double>::quiet_NaN());
    result.f = std::numeric_limits<double>::quiet_NaN();
    return result;
  }

  OptPtr local =
      make_opt(n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, dim, problem, options.local_max_evaluations);
  nlopt_set_xtol_abs1(local.get(), options.x_tolerance);
  nlopt_set_initial_step1(local.get(), kLocalInitialStep);
  u = problem.best_u;
  const nlopt_result local_code = run(local.get(), problem, u);
  result.summary.local_result = nlopt_result_to_string(local_code);
  result.summary.local_evaluations = problem.evaluations - result.summary.global_evaluations;
  if (local_code == NLOPT_MAXEVAL_REACHED) {
    result.summary.status = SearchStatus::kEvaluationLimit;
  } else if (local_code == NLOPT_ROUNDOFF_LIMITED) {
    result.summary.status = SearchStatus::kRoundoffLimited;
  } else if (local_code > 0) {
    result.summary.status = SearchStatus::kConverged;
  } else {
    result.summary.status = SearchStatus::kFailed;
  }
  result.x.resize(n);
  for (std::size_t k = 0; k < n; ++k) result.x[k] = problem.unscale(k, problem.best_u[k]);
  result.f = problem.best_f;
  return result;
}

}  // namespace liftdyn::numerics
