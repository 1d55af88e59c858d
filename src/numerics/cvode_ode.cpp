#include "liftdyn/numerics/cvode_ode.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "internal/sundials_serial_ops.hpp"

namespace liftdyn::numerics {
namespace {

struct Data {
  const OdeRhs* rhs = nullptr;
  sunindextype n = 0;
  std::exception_ptr error;
  std::string last_error;
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  Data& data = *static_cast<Data*>(user);
  try {
    (*data.rhs)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    data.error = std::current_exception();
    return -1;  // unrecoverable: CVODE stops
  }
  const double* d = N_VGetArrayPointer(ydot);
  return std::all_of(d, d + data.n, [](double v) { return std::isfinite(v); }) ? 0 : -1;
}

void error_handler(int, const char*, const char*, char* message, void* user) {
  static_cast<Data*>(user)->last_error = message != nullptr ? message : "";
}

// Owns the SUNDIALS objects of one run.
struct Session {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* memory = nullptr;
  ~Session() {
    if (memory != nullptr) CVodeFree(&memory);
    if (solver != nullptr) SUNLinSolFree(solver);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

}  // namespace

CvodeOdeResult cvode_solve(const OdeRhs& rhs, const std::vector<double>& x0, double t0, double t_end,
                           const CvodeOdeOptions& options) {
  if (x0.empty()) throw std::invalid_argument("cvode_solve: the state must not be empty");
  if (!(std::isfinite(t0) && std::isfinite(t_end) && t_end >= t0))
    throw std::invalid_argument(
        fmt::format("cvode_solve: need finite t0 <= t_end, got {} and {}", t0, t_end));
  if (!(options.rtol >= 0.0) || !(options.atol > 0.0) || !(options.max_steps > 0))
    throw std::invalid_argument(
        fmt::format("cvode_solve: need rtol >= 0, atol > 0, max_steps > 0, got {}, {}, {}", options.rtol,
                    options.atol, options.max_steps));
  CvodeOdeResult result;
  result.x = x0;
  IntegrationSummary& summary = result.summary;
  summary.t_final = t0;
  if (t_end == t0) return result;
  Data data;
  data.rhs = &rhs;
  data.n = static_cast<sunindextype>(x0.size());
  Session s;
  const auto fail = [&](const char* what) {
    summary.status = IntegrationStatus::kSolverFailure;
    summary.message = fmt::format("CVODE set-up failed in {}", what);
    return result;
  };
  if (SUNContext_Create(nullptr, &s.context) != 0) return fail("SUNContext_Create");
  s.y = N_VNew_Serial(data.n, s.context);
  s.matrix = SUNDenseMatrix(data.n, data.n, s.context);
  if (s.y == nullptr || s.matrix == nullptr) return fail("N_VNew_Serial");
  liftdyn::detail::use_compiled_serial_ops(s.y);  // CVODE's work vectors are clones of y
  std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(s.y));
  s.solver = SUNLinSol_Dense(s.y, s.matrix, s.context);
  s.memory = CVodeCreate(options.adams ? CV_ADAMS : CV_BDF, s.context);
  if (s.solver == nullptr || s.memory == nullptr) return fail("CVodeCreate");
  if (CVodeSetErrHandlerFn(s.memory, error_handler, &data) != CV_SUCCESS) return fail("CVodeSetErrHandlerFn");
  if (CVodeInit(s.memory, rhs_callback, t0, s.y) != CV_SUCCESS) return fail("CVodeInit");
  if (CVodeSetUserData(s.memory, &data) != CV_SUCCESS) return fail("CVodeSetUserData");
  if (CVodeSStolerances(s.memory, options.rtol, options.atol) != CV_SUCCESS) return fail("CVodeSStolerances");
  if (CVodeSetLinearSolver(s.memory, s.solver, s.matrix) != CV_SUCCESS) return fail("CVodeSetLinearSolver");
  if (CVodeSetMaxNumSteps(s.memory, options.max_steps) != CV_SUCCESS) return fail("CVodeSetMaxNumSteps");
  if (CVodeSetStopTime(s.memory, t_end) != CV_SUCCESS) return fail("CVodeSetStopTime");
  sunrealtype t = t0;
  const int flag = CVode(s.memory, t_end, s.y, &t, CV_NORMAL);
  long value = 0;
  if (CVodeGetNumSteps(s.memory, &value) == CV_SUCCESS) summary.steps = value;
  if (CVodeGetNumErrTestFails(s.memory, &value) == CV_SUCCESS) summary.rejected_steps = value;
  if (CVodeGetNumRhsEvals(s.memory, &value) == CV_SUCCESS) summary.rhs_evaluations = value;
  summary.t_final = t;
  const double* y = N_VGetArrayPointer(s.y);
  std::copy(y, y + data.n, result.x.begin());
  if (data.error) std::rethrow_exception(data.error);
  if (flag >= 0) {
    summary.status = IntegrationStatus::kSuccess;
    summary.message = fmt::format("reached t = {} in {} steps", t, summary.steps);
  } else {
    summary.status = flag == CV_TOO_MUCH_WORK ? IntegrationStatus::kMaxSteps
                     : (flag == CV_RHSFUNC_FAIL || flag == CV_UNREC_RHSFUNC_ERR ||
                        flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR)
                         ? IntegrationStatus::kNonFiniteState
                         : IntegrationStatus::kSolverFailure;
    summary.message = fmt::format("CVODE stopped at t = {}: {}", t, data.last_error);
  }
  return result;
}

}  // namespace liftdyn::numerics
