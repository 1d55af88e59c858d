#include "liftdyn/shiplift/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "internal/sundials_serial_ops.hpp"
#include "shiplift/lti_run_start.hpp"

namespace liftdyn {

void CvodeOptions::validate() const {
  StepControl::validate();
  if (max_order < 0) fail("max_order must be >= 0", max_order);
}

namespace {

// What CVODE's callbacks see through user_data.
struct CallbackData {
  const LtiProblem* problem = nullptr;
  const CvodeOptions* options = nullptr;
  StateMatrix rounding = StateMatrix::Zero();  // gamma_n |A|: |fl(A x) - A x| <= rounding |x|
  void* memory = nullptr;                      // the CVODE memory, for the current step size
  bool overflow = false;                       // a finite state gave a non-finite value (range of double)
  std::string last_error;                      // CVODE's last error message, captured instead of printed
};

int rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  Eigen::Map<const StateVector> x(N_VGetArrayPointer(y));
  Eigen::Map<StateVector> dxdt(N_VGetArrayPointer(ydot));
  dxdt.noalias() = data->problem->A.lazyProduct(x);  // unrolled (Eigen's gemv kernel: ~2x slower here)
  if (dxdt.allFinite()) return 0;
  data->overflow = data->overflow || x.allFinite();  // a finite A maps a finite x to a finite A x
  return 1;                                          // recoverable: CVODE retries with a smaller step
}

// The exact Jacobian of X' = A X is A (SUNDenseMatrix stores columns contiguously, like Eigen).
int jacobian(sunrealtype, N_Vector, N_Vector, SUNMatrix J, void* user_data, N_Vector, N_Vector, N_Vector) {
  const auto* data = static_cast<const CallbackData*>(user_data);
  Eigen::Map<StateMatrix>(SUNDenseMatrix_Data(J)) = data->problem->A;
  return 0;
}

// Error weights ewt_i = 1 / (atol + rtol |x_i| + h (gamma_n |A| |x|)_i): CVODE's weights plus the
// rounding floor of rk45_integrate (rk45.hpp): the error estimate of a step of length h carries about
// h (gamma_n |A| |x|)_i of pure rounding, which no step size removes.
int error_weights(N_Vector y, N_Vector ewt, void* user_data) {
  auto* data = static_cast<CallbackData*>(user_data);
  Eigen::Map<const StateVector> x(N_VGetArrayPointer(y));
  Eigen::Map<StateVector> w(N_VGetArrayPointer(ewt));
  sunrealtype h = 0.0;
  if (CVodeGetCurrentStep(data->memory, &h) != CV_SUCCESS) h = 0.0;
  const StateVector x_abs = x.cwiseAbs();
  w = (data->options->atol + data->options->rtol * x_abs.array() +
       std::abs(h) * data->rounding.lazyProduct(x_abs).array())
          .inverse()
          .matrix();
  if (w.allFinite() && (w.array() > 0.0).all()) return 0;
  data->overflow = true;  // (gamma_n |A| |x|)_i or rtol |x_i| left the range of double
  return -1;
}

// g = ||x||_w^2 / threshold^2 - 1 changes sign upwards when the stop norm reaches the threshold.
int root(sunrealtype, N_Vector y, sunrealtype* g, void* user_data) {
  const auto* data = static_cast<const CallbackData*>(user_data);
  Eigen::Map<const StateVector> x(N_VGetArrayPointer(y));
  const double ratio = data->problem->stop_norm(x) / data->problem->stop_threshold;
  g[0] = ratio * ratio - 1.0;
  return 0;
}

void error_handler(int, const char*, const char* function, char* message, void* user_data) {
  static_cast<CallbackData*>(user_data)->last_error = fmt::format("{}: {}", function, message);
}

// Owns the SUNDIALS objects of one run.
struct CvodeSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;        // BDF: Newton's dense direct solver
  SUNNonlinearSolver nonlinear = nullptr;  // Adams: the fixed-point iteration
  void* memory = nullptr;

  CvodeSession() = default;
  CvodeSession(const CvodeSession&) = delete;
  CvodeSession& operator=(const CvodeSession&) = delete;
  ~CvodeSession() {
    if (memory != nullptr) CVodeFree(&memory);
    if (nonlinear != nullptr) SUNNonlinSolFree(nonlinear);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string text = name != nullptr ? name : fmt::format("flag {}", flag);
  std::free(name);
  return text;
}

numerics::IntegrationStatus status_of_flag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return numerics::IntegrationStatus::kMaxSteps;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
      return numerics::IntegrationStatus::kNonFiniteState;
    default:
      return numerics::IntegrationStatus::kSolverFailure;
  }
}

}  // namespace

LtiResult cvode_integrate(const LtiProblem& problem, const CvodeOptions& options,
                          const LtiObserver& observer) {
  options.validate();
  if (auto finished = detail::start_lti_run(problem, observer, "cvode_integrate")) return *finished;
  LtiResult result{{}, problem.x0};
  numerics::IntegrationSummary& summary = result.summary;
  CallbackData data;
  data.problem = &problem;
  data.options = &options;
  data.rounding = problem.rounding_bound();
  CvodeSession session;

  auto collect_counters = [&]() {
    if (session.memory == nullptr) return;
    long value = 0;
    if (CVodeGetNumSteps(session.memory, &value) == CV_SUCCESS) summary.steps = value;
    if (CVodeGetNumErrTestFails(session.memory, &value) == CV_SUCCESS) summary.rejected_steps = value;
    if (CVodeGetNumRhsEvals(session.memory, &value) == CV_SUCCESS) summary.rhs_evaluations = value;
    if (session.solver != nullptr && CVodeGetNumLinSolvSetups(session.memory, &value) == CV_SUCCESS)
      summary.linear_solver_setups = value;
  };
  auto finish = [&](numerics::IntegrationStatus status, double t, std::string message) {
    collect_counters();
    return result.finish(status, t, std::move(message));
  };
  // A failed SUNDIALS set-up call is a solver failure with CVODE's message.
  auto setup_failed = [&](const char* call, int flag) {
    return finish(numerics::IntegrationStatus::kSolverFailure, 0.0,
                  fmt::format("CVODE set-up failed in {} ({}){}{}", call, flag_name(flag),
                              data.last_error.empty() ? "" : ": ", data.last_error));
  };

  const bool grid = problem.output_step > 0.0 && observer;

  if (SUNContext_Create(nullptr, &session.context) != 0)
    return finish(numerics::IntegrationStatus::kSolverFailure, 0.0, "SUNContext_Create failed");
  // Adams on the lightly damped lift is non-stiff: its corrector converges by fixed-point iteration
  // (one evaluation of A x per iteration), and a Newton iteration would only add the linear solves.
  // BDF, for stiff problems, keeps Newton with the dense solver and the exact Jacobian A.
  const bool newton = options.method == CvodeMethod::kBdf;
  session.y = N_VNew_Serial(kNumStates, session.context);
  if (session.y == nullptr)
    return finish(numerics::IntegrationStatus::kSolverFailure, 0.0,
                  "SUNDIALS could not allocate the state vector");
  detail::use_compiled_serial_ops(session.y);  // CVODE's work vectors are clones of y
  Eigen::Map<StateVector> y(N_VGetArrayPointer(session.y));
  y = problem.x0;
  if (newton) {
    session.matrix = SUNDenseMatrix(kNumStates, kNumStates, session.context);
    if (session.matrix != nullptr)
      session.solver = SUNLinSol_Dense(session.y, session.matrix, session.context);
  } else {
    session.nonlinear = SUNNonlinSol_FixedPoint(session.y, 0, session.context);
  }
  session.memory = CVodeCreate(newton ? CV_BDF : CV_ADAMS, session.context);
  if ((newton ? session.solver == nullptr : session.nonlinear == nullptr) || session.memory == nullptr)
    return finish(numerics::IntegrationStatus::kSolverFailure, 0.0,
                  "SUNDIALS could not create the nonlinear or linear solver or CVODE");

  void* memory = session.memory;
  data.memory = memory;
  int flag = CVodeSetErrHandlerFn(memory, error_handler, &data);
  if (flag != CV_SUCCESS) return setup_failed("CVodeSetErrHandlerFn", flag);
  if ((flag = CVodeInit(memory, rhs, 0.0, session.y)) != CV_SUCCESS) return setup_failed("CVodeInit", flag);
  if ((flag = CVodeSetUserData(memory, &data)) != CV_SUCCESS) return setup_failed("CVodeSetUserData", flag);
  if ((flag = CVodeWFtolerances(memory, error_weights)) != CV_SUCCESS)
    return setup_failed("CVodeWFtolerances", flag);
  if (newton) {
    if ((flag = CVodeSetLinearSolver(memory, session.solver, session.matrix)) != CV_SUCCESS)
      return setup_failed("CVodeSetLinearSolver", flag);
    if ((flag = CVodeSetJacFn(memory, jacobian)) != CV_SUCCESS) return setup_failed("CVodeSetJacFn", flag);
    // The Jacobian of X' = A X is the constant A: evaluated once, never again (only I - gamma A is
    // refactored when the step size changes).
    if ((flag = CVodeSetJacEvalFrequency(memory, std::numeric_limits<long>::max())) != CV_SUCCESS)
      return setup_failed("CVodeSetJacEvalFrequency", flag);
  } else if ((flag = CVodeSetNonlinearSolver(memory, session.nonlinear)) != CV_SUCCESS) {
    return setup_failed("CVodeSetNonlinearSolver", flag);
  }
  if ((flag = CVodeSetStopTime(memory, problem.t_end)) != CV_SUCCESS)
    return setup_failed("CVodeSetStopTime", flag);
  if (options.initial_step > 0.0 && (flag = CVodeSetInitStep(memory, options.initial_step)) != CV_SUCCESS)
    return setup_failed("CVodeSetInitStep", flag);
  if (options.min_step > 0.0 && (flag = CVodeSetMinStep(memory, options.min_step)) != CV_SUCCESS)
    return setup_failed("CVodeSetMinStep", flag);
  if (std::isfinite(options.max_step) && (flag = CVodeSetMaxStep(memory, options.max_step)) != CV_SUCCESS)
    return setup_failed("CVodeSetMaxStep", flag);
  if (options.max_order > 0 && (flag = CVodeSetMaxOrd(memory, options.max_order)) != CV_SUCCESS)
    return setup_failed("CVodeSetMaxOrd", flag);
  if (std::isfinite(problem.stop_threshold)) {
    if ((flag = CVodeRootInit(memory, 1, root)) != CV_SUCCESS) return setup_failed("CVodeRootInit", flag);
    if ((flag = CVodeSetNoInactiveRootWarn(memory)) != CV_SUCCESS)
      return setup_failed("CVodeSetNoInactiveRootWarn", flag);
  }

  const long points = grid ? numerics::time_grid_size(problem.t_end, problem.output_step) : 1;
  double t = 0.0;
  for (long k = 1; k <= points; ++k) {
    const bool on_grid = grid && k < points;
    const double t_out =
        on_grid ? numerics::time_grid_point(k, problem.t_end, problem.output_step) : problem.t_end;
    if (t_out <= t) break;  // the last grid point was t_end
    // max_steps is for the whole run; CVODE's limit is per call: give it what is left.
    long taken = 0;
    if ((flag = CVodeGetNumSteps(memory, &taken)) != CV_SUCCESS)
      return setup_failed("CVodeGetNumSteps", flag);
    if (taken >= options.max_steps)
      return finish(numerics::IntegrationStatus::kMaxSteps, t,
                    fmt::format("CVODE reached max_steps = {} at t = {} s", options.max_steps, t));
    if ((flag = CVodeSetMaxNumSteps(memory, options.max_steps - taken)) != CV_SUCCESS)
      return setup_failed("CVodeSetMaxNumSteps", flag);
    flag = CVode(memory, t_out, session.y, &t, CV_NORMAL);
    if (flag < 0) {
      if (y.allFinite()) result.x_final = y;  // CVODE returns the last successful state
      if (data.overflow)
        return finish(numerics::IntegrationStatus::kOverflow, t,
                      fmt::format("the state overflows the range of double after t = {} s", t));
      return finish(status_of_flag(flag), t,
                    fmt::format("CVODE {} at t = {} s{}{}", flag_name(flag), t,
                                data.last_error.empty() ? "" : ": ", data.last_error));
    }
    if (!y.allFinite())
      return finish(numerics::IntegrationStatus::kOverflow, t,
                    fmt::format("the state overflows the range of double at t = {} s", t));
    result.x_final = y;
    if (flag == CV_ROOT_RETURN)
      return finish(
          numerics::IntegrationStatus::kStopped, t,
          fmt::format("stop threshold {:g} reached at t = {} s (CVODE root)", problem.stop_threshold, t));
    if (on_grid && !observer(t, result.x_final))
      return finish(numerics::IntegrationStatus::kStopped, t,
                    fmt::format("stopped by the observer at t = {} s", t));
  }
  collect_counters();
  return finish(
      numerics::IntegrationStatus::kSuccess, t,
      fmt::format("reached t = {} s in {} CVODE {} steps ({} error-test failures, {} rhs evaluations)", t,
                  summary.steps, enum_name(options.method), summary.rejected_steps, summary.rhs_evaluations));
}

}  // namespace liftdyn
