#pragma once
/// \file reliability.hpp
/// The probability of instability (or of a margin short of n_required) of a ship lift whose inputs
/// scatter as an uncertainty spec says: Pf = P(g <= 0), g = a0 - n_required a_cr (limit_state.hpp),
/// by FORM, SORM, importance sampling at the design point(s), subset simulation or plain Monte Carlo
/// (numerics/form.hpp, sorm.hpp, rare_event_sampling.hpp; methods and references in
/// docs/reliability-analysis.md), and the design for a target Pf (reliability_design_a0()).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/form.hpp"
#include "liftdyn/numerics/rare_event_sampling.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

enum class ReliabilityMethod { kForm, kSorm, kImportance, kSubset, kMonteCarlo };
/// "form", "sorm", "importance", "subset", "monte-carlo" (--method).
template <>
struct EnumNames<ReliabilityMethod> {
  static constexpr const char* kWhat = "method";
  static constexpr std::array kEntries{std::pair{ReliabilityMethod::kForm, "form"},
                                       std::pair{ReliabilityMethod::kSorm, "sorm"},
                                       std::pair{ReliabilityMethod::kImportance, "importance"},
                                       std::pair{ReliabilityMethod::kSubset, "subset"},
                                       std::pair{ReliabilityMethod::kMonteCarlo, "monte-carlo"}};
};

/// True for the sampling methods (importance, subset, Monte Carlo), which take samples and a seed; FORM
/// and SORM take neither.
bool is_sampling_method(ReliabilityMethod method);

/// Samples of the importance-sampling check of a design (reliability_design_a0(), reliability_design_hd())
/// unless the caller chooses: the default of `reliability-design --samples` and of Python's
/// reliability_design().
inline constexpr std::uint64_t kDesignCheckSamples = 4000;

/// Outcome of an analysis.
enum class ReliabilityStatus {
  kOk,               ///< pf (and its interval for the sampling methods) as computed.
  kBelowResolution,  ///< No failing sample, or g = 0 beyond |u| = 38.5: pf is empty, never 0; the message
                     ///< bounds it.
  kAllFail,          ///< Every sample of the first level fails (pf = 1 within its interval).
  kNotConverged,     ///< FORM did not converge: beta and pf are empty, the last iterate is reported.
  kDegenerate,       ///< FORM found no direction (grad g = 0 or g without value at the start).
  kSormInvalid,      ///< A curvature with 1 + beta kappa <= 0: no second-order formula applies.
  kInfeasible,       ///< reliability-design: no design of the box meets the target.
};
/// "ok", "below-resolution", "all-fail", "not-converged", "degenerate", "sorm-invalid", "infeasible".
template <>
struct EnumNames<ReliabilityStatus> {
  static constexpr const char* kWhat = "reliability status";
  static constexpr std::array kEntries{std::pair{ReliabilityStatus::kOk, "ok"},
                                       std::pair{ReliabilityStatus::kBelowResolution, "below-resolution"},
                                       std::pair{ReliabilityStatus::kAllFail, "all-fail"},
                                       std::pair{ReliabilityStatus::kNotConverged, "not-converged"},
                                       std::pair{ReliabilityStatus::kDegenerate, "degenerate"},
                                       std::pair{ReliabilityStatus::kSormInvalid, "sorm-invalid"},
                                       std::pair{ReliabilityStatus::kInfeasible, "infeasible"}};
};

struct ReliabilityOptions {
  ReliabilityMethod method = ReliabilityMethod::kForm;
  std::uint64_t samples = 0;  ///< Sampling methods: N (subset: a level), >= 1; FORM/SORM ignore it.
  std::uint64_t seed = 0;
  int threads = 0;
  double target_cov = 0.0;        ///< rare_event_sampling.hpp.
  std::uint64_t max_samples = 0;  ///< Most evaluations with target_cov (0: 1000 N).
  int max_design_points = 4;      ///< Multi-FORM (1: plain FORM).
  numerics::WorkSharing sharing;  ///< Processes sharing the sampling (rare_event_sampling.hpp).
  /// The sampling methods' options (rare_event_sampling.hpp) of these.
  numerics::RareEventOptions rare_event_options() const;
};

/// A design point in physical units.
struct ReliabilityDesignPoint {
  double beta = 0.0;
  std::vector<double> u;           ///< Standard normal coordinates of the uncertain inputs.
  std::vector<double> x;           ///< Their physical values [SI units of each input].
  std::vector<double> importance;  ///< alpha_i^2 (sum 1).
  double a_cr = 0.0;               ///< The criterion's a_cr there [m].
};

struct ReliabilityResult {
  ReliabilityMethod method = ReliabilityMethod::kForm;
  std::vector<std::string> parameters;  ///< The uncertain inputs, in spec order.
  std::optional<double> beta;  ///< FORM: sign(g(0)) |u*| (several points: -Phi^-1(pf)); else -Phi^-1(pf).
  std::optional<double> pf, pf_lower, pf_upper, cov;  ///< Intervals and cov: sampling methods only.
  std::vector<ReliabilityDesignPoint> design_points;  ///< FORM, SORM, importance; first = most probable.
  numerics::FormStatus form_status = numerics::FormStatus::kConverged;  ///< When FORM ran.
  std::optional<double> pf_form, pf_breitung, pf_hohenbichler,
      pf_tvedt;                         ///< SORM: each formula (sum over points).
  std::vector<double> curvatures;       ///< SORM: of the first design point.
  int levels = 0;                       ///< Subset simulation.
  std::uint64_t failing_samples = 0;    ///< Sampling methods (subset: at the last level).
  std::uint64_t model_evaluations = 0;  ///< Calls of g, FORM's included.
  std::uint64_t model_failures = 0;     ///< Calls where the criterion had no a_cr (counted as failed).
  ReliabilityStatus status = ReliabilityStatus::kOk;
  std::string message;
};

/// Checks the options (method-specific, e.g. subset samples a multiple of 10) and runs the analysis.
/// Throws std::invalid_argument naming a bad option.
ReliabilityResult run_reliability(const UncertaintyProblem& problem, const ReliabilityOptions& options);

/// The smallest mean of a0 with Pf <= pf_target: a0 (or its whole distribution, when the spec makes
/// it uncertain) shifted by delta, which adds delta to g. delta from the performance-measure approach
/// (min g on |u| = beta_t, beta_t = -Phi^-1(pf_target), by the advanced-mean-value iteration), refined
/// by the secant method on FORM's beta(delta) = beta_t; checked by importance sampling at the final
/// design point with `check` (samples, seed, threads).
struct ReliabilityDesign {
  std::optional<double> a0;                  ///< Mean of a0 at the design [m].
  double delta = 0.0;                        ///< Shift of a0 from the spec or the lift [m].
  std::optional<double> beta_form, pf_form;  ///< FORM at the design.
  ReliabilityResult check;                   ///< Importance sampling at the design.
  std::uint64_t model_evaluations = 0;
  ReliabilityStatus status = ReliabilityStatus::kOk;
  std::string message;
};
ReliabilityDesign reliability_design_a0(const UncertaintyProblem& problem, double pf_target,
                                        const ReliabilityOptions& check);

}  // namespace liftdyn
