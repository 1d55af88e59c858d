#pragma once
/// \file comparison.hpp
/// Every method side by side, the computations of `pendulum robustness`, `pendulum compare` and the
/// fixed-T durations of `pendulum time-optimal`, made once for both front ends (the program and the
/// Python module): the residual sway of every plan against a rope-length error, one row per plan with
/// its summary or the reason it has none, and the duration each fixed-T method needs under a bound.
/// Messages name the options in the front end's spelling (enum_names.hpp).

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/studies.hpp"
#include "liftdyn/crane/sway_model.hpp"
#include "liftdyn/enum_names.hpp"

namespace liftdyn::crane {

/// The rope-length errors of a robustness study: error_max and steps.
struct RobustnessOptions {
  double error_max = 0.2;  ///< Largest relative rope-length error [-], in (0, 1).
  int steps = 41;          ///< Errors evenly spaced from -error_max to +error_max, 2 .. kMaxGridPoints.
  OptionSpelling spelling = OptionSpelling::kKeyword;  ///< How the messages name the options.

  /// Throws std::invalid_argument("error_max must be in (0, 1), got 1.5"), or the grid's message
  /// naming steps (numerics/work_limits.hpp).
  void validate() const;
};

/// The residual sway of every plan against the relative rope-length error.
struct RobustnessTable {
  std::vector<double> length_error;           ///< [-], from -error_max to +error_max.
  std::vector<double> L_true;                 ///< L (1 + length_error) [m], L of the plans.
  std::vector<std::vector<double>> residual;  ///< residual[i][k]: residual_sway() of plan i [rad].
};

/// The table of `plans` (plans of one pendulum, e.g. plan_every_method()); options.validate() first.
/// Throws std::invalid_argument when `plans` is empty.
RobustnessTable robustness_table(const std::vector<Manoeuvre>& plans, const RobustnessOptions& options);

/// The relative rope-length error of a comparison's residual columns: -10 % and +10 %.
inline constexpr double kCompareLengthError = 0.1;

/// Throws std::invalid_argument("T must be finite and > 0, got 0") when request.T or request.u_max is
/// given and not finite and > 0 (the name in `spelling`): what every row of a comparison shares, so an
/// error rather than a refused row.
void require_shared_bounds(const ManoeuvreRequest& request, OptionSpelling spelling);

/// One row of a comparison: a usable plan's numbers, or why it has none.
struct MethodComparison {
  Method method = Method::kOptimal;
  std::optional<double> T;                  ///< [s]; an unusable optimal plan keeps its requested T.
  std::optional<ManoeuvreSummary> summary;  ///< Usable plans only (checked_summary()).
  std::optional<double> residual_minus10;   ///< residual_sway() at -kCompareLengthError [rad].
  std::optional<double> residual_plus10;    ///< residual_sway() at +kCompareLengthError [rad].
  std::optional<double> residual_model;     ///< model_response() residual on the model [rad].
  std::string status;   ///< "ok", "refused" (also a rope the plan's T cannot keep) or the plan's failure.
  std::string message;  ///< Empty when ok; else the refusal or the failure.
  /// The plan failed numerically (ill-conditioned, not converged): the program's exit code 3.
  bool numerical_failure = false;
  bool ok() const { return summary.has_value(); }
};

/// The rows of `plans` (plan_each_method()): `check_rope(T)` throws std::invalid_argument when the
/// model's rope cannot last a usable plan's T [s] (the row is then refused with its message);
/// residual_model is computed when `model` is given. Throws std::invalid_argument for a summary that
/// overflows (checked_summary()); a table without a usable row is the caller's to refuse.
std::vector<MethodComparison> compare_methods(const std::vector<MethodPlan>& plans,
                                              const TrolleyData& trolley,
                                              const std::optional<SwayModel>& model,
                                              const std::function<void(double)>& check_rope,
                                              OptionSpelling spelling);

/// The methods with a duration of their own (adaptive, digital, zv, zvd, ei), in that order.
inline constexpr Method kFixedTimeMethods[] = {Method::kAdaptive, Method::kDigital, Method::kZv, Method::kZvd,
                                               Method::kEi};

/// T [s] of each of kFixedTimeMethods for `request` (its method ignored) under its u_max, nothing where
/// the method refuses the bound (digital damping needs a first stage beyond T_n / 2).
std::vector<std::pair<Method, std::optional<double>>> fixed_method_durations(const ManoeuvreRequest& request);

}  // namespace liftdyn::crane
