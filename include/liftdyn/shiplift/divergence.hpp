#pragma once
/// \file divergence.hpp
/// Time-domain stability verdict of one run and the bisection on the distance of the lifting points a
/// between diverging and non-diverging runs (paper 1, Sec. 4: the critical distance is the smallest a
/// whose response does not diverge).
///
/// The rule. A run integrates X' = A X from x0 for t_end (500 s, Sec. 4) and watches the norm
/// ||x(t)||_w = sqrt(sum_j w_j x_j^2). The default weights select the chamber pitch alpha and the
/// free-surface angle theta, ||x||_w = sqrt(alpha^2 + theta^2) [rad]: the two angles of the paper's
/// disturbance, and alpha is the angle that "begins to diverge firstly" (Sec. 4). The plain norm of
/// the SI state would be dominated by the fast rope and shaft oscillations, which mix m, rad and
/// velocities and hide a slowly growing pitch mode.
///   - diverging: ||x(t)||_w >= growth_factor * ||x0||_w (default 2: the pitch angles reach twice
///     the initial disturbance) at some t <= t_end. The run stops there (CVODE root, RK45 step end,
///     exact-propagator step end): divergence is certain, since a bounded response from the paper's
///     disturbance keeps ||x||_w within about 1.15 ||x0||_w for the bundled lifts (tested).
///   - otherwise not diverging, reported as converging when the largest norm on the last fifth of the
///     run is below half the largest norm on the first fifth (sampled every sample_step), and as
///     bounded when it is not. The undamped stable model neither grows nor decays, so its runs end
///     "bounded"; both verdicts count as stable, which is the eigenvalue criterion max Re(lambda) <= tol
///     of the undamped model. A mode growing so slowly that e^(sigma t_end) stays below the factor is
///     not seen: the bisection then lands slightly below the eigenvalue a_cr, by the a-distance at which
///     sigma(a) t_end ~ ln(growth_factor) (a few mm for GouPitan, see docs/reproduction.md).

#include <functional>
#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/integrator.hpp"
#include "liftdyn/shiplift/simulation.hpp"

namespace liftdyn {

/// Parameters of the divergence rule (see the file comment).
struct DivergenceRule {
  double t_end = kPaperSimulationTime;         ///< Simulated time [s], > 0 (paper 1, Sec. 4: 500 s).
  double growth_factor = 2.0;                  ///< Diverging once ||x||_w >= growth_factor ||x0||_w; > 1.
  double sample_step = 1.0;                    ///< Sampling of the norm for converging/bounded [s], > 0.
  StateVector weights = pitch_norm_weights();  ///< Norm weights w_j >= 0 [1 / unit of x_j^2].

  /// Throws std::invalid_argument("growth_factor must be > 1, got 1").
  void validate() const;
};

/// Verdict of one run.
enum class RunVerdict {
  kDiverging,   ///< The norm reached growth_factor ||x0||_w; the run stopped there.
  kConverging,  ///< Not diverging and decaying (last-fifth maximum < half the first-fifth maximum).
  kBounded,     ///< Not diverging and not decaying (the undamped stable model).
  kFailed,      ///< The integrator failed (summary says why); no verdict.
};

/// One classified run.
struct DivergenceRun {
  RunVerdict verdict = RunVerdict::kFailed;
  double max_growth = 0.0;  ///< Largest ||x||_w / ||x0||_w seen at the samples and at the stop [-].
  LtiResult integration;    ///< Summary (t_final: where divergence was decided) and final state.
};

/// Classifies the run of X' = A X from x0 (||x0||_w > 0). Throws std::invalid_argument for an invalid
/// rule, a zero initial norm or invalid integrator options.
DivergenceRun classify_run(const StateMatrix& A, const StateVector& x0, const DivergenceRule& rule,
                           const IntegratorOptions& integrator);

/// Options of bisect_divergence.
struct DivergenceBisectionOptions {
  DivergenceRule rule;
  IntegratorOptions integrator;
  /// Final width of the bracket [m], finite and > 0 (1 mm). A width below what double resolves at the
  /// bracket (4 ulp(a_stable)) is clamped to it, and the message says so: a midpoint between two
  /// neighbouring doubles is one of them, and the bisection would never end.
  double tolerance = 1e-3;
  double a_min = 1e-3;  ///< Smallest a probed while searching the bracket [m], > 0.
  double a_max = 1e3;   ///< Largest a probed while searching the bracket [m], > a_min.
  int max_runs = 200;   ///< Cap on the time-domain runs, > 0; reaching it gives kMaxRuns.
  /// Called after every run with the run count and the current bracket [a_diverging, a_stable] (0 or
  /// infinity while that end is unknown); may print progress. Empty: nothing is called.
  std::function<void(int runs, double a_diverging, double a_stable)> progress;

  /// Throws std::invalid_argument("time-domain bisection: tolerance must be finite and > 0, got 0") for
  /// the first bad field (the rule's and the integrator's included).
  void validate() const;
};

/// Outcome of bisect_divergence.
enum class BisectionStatus {
  kFound,               ///< a_cr bracketed to the tolerance.
  kNoDivergence,        ///< No run diverged down to a_min.
  kDivergingAtMaximum,  ///< Runs diverge up to a_max.
  kFailed,              ///< A run failed (message has the integrator's message).
  kMaxRuns,             ///< max_runs runs were made before the bracket reached the tolerance.
};

struct DivergenceBisection {
  BisectionStatus status = BisectionStatus::kFailed;
  double a_cr = 0.0;         ///< The smallest non-diverging a found, = a_stable [m] (paper's convention).
  double a_diverging = 0.0;  ///< The largest diverging a found [m]; a_cr - a_diverging <= tolerance.
  double tolerance = 0.0;    ///< The bracket width used [m]: the option, or its clamp (see there).
  int runs = 0;              ///< Time-domain runs made.
  long rhs_evaluations = 0;  ///< Right-hand-side evaluations over all runs.
  std::string message;       ///< One line: the result or why there is none.
};

/// Finds the critical a of the family A(a) by bisection between diverging and non-diverging runs from
/// x0. The bracket is found from a_start (> 0): doubled while the run diverges, halved while it does
/// not. Assumes one stability boundary: diverging below a_cr, stable above (paper 1, Figs. 8-9).
DivergenceBisection bisect_divergence(const std::function<StateMatrix(double a)>& state_matrix_at,
                                      const StateVector& x0, double a_start,
                                      const DivergenceBisectionOptions& options);

}  // namespace liftdyn

namespace liftdyn {

/// Names of RunVerdict (enum_names.hpp).
template <>
struct EnumNames<RunVerdict> {
  static constexpr const char* kWhat = "run verdict";
  static constexpr std::array kEntries{
      std::pair{RunVerdict::kDiverging, "diverging"}, std::pair{RunVerdict::kConverging, "converging"},
      std::pair{RunVerdict::kBounded, "bounded"}, std::pair{RunVerdict::kFailed, "failed"}};
};

/// Names of BisectionStatus (enum_names.hpp).
template <>
struct EnumNames<BisectionStatus> {
  static constexpr const char* kWhat = "bisection status";
  static constexpr std::array kEntries{
      std::pair{BisectionStatus::kFound, "found"}, std::pair{BisectionStatus::kNoDivergence, "no-divergence"},
      std::pair{BisectionStatus::kDivergingAtMaximum, "diverging-at-maximum"},
      std::pair{BisectionStatus::kFailed, "failed"}, std::pair{BisectionStatus::kMaxRuns, "max-runs"}};
};

}  // namespace liftdyn
