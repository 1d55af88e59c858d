#pragma once
/// \file cvode_integrator.hpp
/// SUNDIALS CVODE 6.4 (variable-order, variable-step BDF or Adams-Moulton) applied to the linear lift
/// model X' = A X, with root finding for the stop threshold. Adams solves its corrector by fixed-point
/// iteration (no linear solver); BDF by Newton iteration with a dense direct solver fed the exact
/// Jacobian A once. SUNDIALS types stay in src/cvode_integrator.cpp.

#include <limits>
#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/lti_problem.hpp"

namespace liftdyn {

/// Linear multistep family of CVODE.
enum class CvodeMethod {
  /// Backward differentiation formulas, orders 1-5 (CV_BDF), for stiff problems: Newton iteration,
  /// dense LU of I - gamma A (refactored when gamma changes by 30 %, CVODE's default).
  kBdf,
  /// Adams-Moulton, orders 1-12 (CV_ADAMS), for non-stiff problems: fixed-point iteration
  /// (SUNNonlinSol_FixedPoint), about two evaluations of A x per step and no linear system.
  kAdams,
};

/// Options of cvode_integrate.
struct CvodeOptions {
  /// Adams by default: the lift is a lightly damped oscillator, where BDF of order > 2 loses stability
  /// near the imaginary axis and stays at low order (measured in bench/time_bench.cpp). On GouPitan2
  /// Adams' step is set by the stability of its fixed-point iteration (h |lambda_max| ~ 0.66), not by
  /// the tolerances (docs/benchmarks.md).
  CvodeMethod method = CvodeMethod::kAdams;
  /// Relative tolerance rtol [-], >= 0. CVODE accepts a step of size h when its local error estimate e
  /// satisfies sqrt( (1/n) sum_i ( e_i / (rtol |x_i| + atol + h r_i) )^2 ) <= 1, with the rounding
  /// floor r = LtiProblem::rounding_bound() |x| of RK45 (per-component weights, CVodeWFtolerances).
  double rtol = 1e-6;
  /// Absolute tolerance atol [state units], > 0 (see rtol).
  double atol = 1e-9;
  /// Maximum number of internal steps per output interval, > 0 (CVodeSetMaxNumSteps; CVODE's
  /// default of 500 is far too few for 500 s). Exceeding it gives kMaxSteps.
  long max_steps = 1'000'000;
  /// First step [s], >= 0; 0 lets CVODE estimate it (CVodeSetInitStep).
  double initial_step = 0.0;
  /// Smallest step [s], >= 0 (CVodeSetMinStep).
  double min_step = 0.0;
  /// Largest step [s], > 0; infinity (the default) means no limit, as for Rk45Options (CVodeSetMaxStep).
  double max_step = std::numeric_limits<double>::infinity();
  /// Maximum order, >= 0; 0 keeps CVODE's maximum (5 for BDF, 12 for Adams) (CVodeSetMaxOrd).
  int max_order = 0;

  /// Throws std::invalid_argument("rtol must be >= 0, got -1") for the first bad field.
  void validate() const;
};

/// Integrates the problem with CVODE. CVODE's error flags come back as statuses with CVODE's own
/// message: CV_TOO_MUCH_WORK is kMaxSteps, a state or derivative that leaves the range of double (from a
/// finite state) is kOverflow, a non-finite x0 kNonFiniteState, every other failure (CV_TOO_MUCH_ACC,
/// CV_ERR_FAILURE, CV_CONV_FAILURE, ...) is kSolverFailure; nothing is printed. Summary: steps = CVODE steps,
/// rejected_steps = error-test failures, rhs_evaluations = f evaluations, linear_solver_setups = LU
/// factorizations (BDF; 0 for Adams). Invalid problems or options throw std::invalid_argument.
LtiResult cvode_integrate(const LtiProblem& problem, const CvodeOptions& options,
                          const LtiObserver& observer = {});

}  // namespace liftdyn

namespace liftdyn {

/// Names of CvodeMethod (enum_names.hpp).
template <>
struct EnumNames<CvodeMethod> {
  static constexpr const char* kWhat = "CVODE method";
  static constexpr std::array kEntries{std::pair{CvodeMethod::kBdf, "bdf"},
                                       std::pair{CvodeMethod::kAdams, "adams"}};
};

}  // namespace liftdyn
