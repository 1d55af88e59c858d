#pragma once
/// \file cvode_integrator.hpp
/// SUNDIALS CVODE 6.4 (variable-order, variable-step BDF or Adams-Moulton) applied to the linear lift
/// model X' = A X, with root finding for the stop threshold. Adams solves its corrector by fixed-point
/// iteration (no linear solver); BDF by Newton iteration with a dense direct solver fed the exact
/// Jacobian A once. SUNDIALS types stay in src/cvode_integrator.cpp.

#include <limits>
#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/step_control.hpp"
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

/// Options of cvode_integrate. StepControl (numerics/step_control.hpp) for CVODE:
/// - rtol, atol: CVODE accepts a step of size h when its local error estimate e satisfies
///   sqrt( (1/n) sum_i ( e_i / (rtol |x_i| + atol + h r_i) )^2 ) <= 1, with the rounding floor
///   r = LtiProblem::rounding_bound() |x| of RK45 (per-component weights, CVodeWFtolerances);
/// - max_steps counts CVODE's internal steps over the whole run (CVodeSetMaxNumSteps is set to what
///   is left before each output interval; CVODE's own default of 500 per interval is far too few);
/// - initial_step (CVodeSetInitStep; 0: CVODE estimates it), min_step (CVodeSetMinStep), max_step
///   (CVodeSetMaxStep; infinity: not set).
struct CvodeOptions : numerics::StepControl {
  /// Adams by default: the lift is a lightly damped oscillator, where BDF of order > 2 loses stability
  /// near the imaginary axis and stays at low order (measured in bench/time_bench.cpp). On GouPitan2
  /// Adams' step is set by the stability of its fixed-point iteration (h |lambda_max| ~ 0.66), not by
  /// the tolerances (docs/benchmarks.md).
  CvodeMethod method = CvodeMethod::kAdams;
  /// Maximum order, >= 0; 0 keeps CVODE's maximum (5 for BDF, 12 for Adams) (CVodeSetMaxOrd).
  int max_order = 0;

  /// StepControl::validate(), then max_order: throws std::invalid_argument("max_order must be >= 0,
  /// got -1") for the first bad field.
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
