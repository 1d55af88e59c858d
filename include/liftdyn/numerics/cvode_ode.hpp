#pragma once
/// \file cvode_ode.hpp
/// SUNDIALS CVODE 6.4 for a general ODE x' = f(t, x) of any (runtime) dimension: Adams-Moulton
/// (non-stiff) or BDF (stiff), Newton iteration with a dense linear solver and CVODE's
/// difference-quotient Jacobian. An independent integrator to cross-check RK45 results of any model.
/// No SUNDIALS type appears here (they stay in src/numerics/cvode_ode.cpp).

#include <functional>
#include <vector>

#include "liftdyn/numerics/integration_summary.hpp"

namespace liftdyn::numerics {

/// f(t, x, dxdt): writes x'(t) into dxdt; both arrays have the problem's dimension.
using OdeRhs = std::function<void(double t, const double* x, double* dxdt)>;

/// Options of cvode_solve().
struct CvodeOdeOptions {
  bool adams = true;           ///< CV_ADAMS (orders 1-12) if true, else CV_BDF (orders 1-5).
  double rtol = 1e-10;         ///< Relative tolerance [-], >= 0 (CVodeSStolerances).
  double atol = 1e-12;         ///< Absolute tolerance [state units], > 0.
  long max_steps = 1'000'000;  ///< Internal steps at most (CVodeSetMaxNumSteps), > 0.
};

/// Outcome of cvode_solve(): the summary (steps, f evaluations, CVODE's message on failure) and the
/// state at summary.t_final.
struct CvodeOdeResult {
  IntegrationSummary summary;
  std::vector<double> x;
};

/// Integrates from x(t0) = x0 to t_end >= t0. CVODE failures are statuses (kMaxSteps for
/// CV_TOO_MUCH_WORK, kNonFiniteState when f returns NaN or inf, kSolverFailure otherwise); an exception
/// thrown by rhs is rethrown after CVODE is released. Throws std::invalid_argument for an empty x0,
/// t_end < t0 or non-finite times, or bad options.
CvodeOdeResult cvode_solve(const OdeRhs& rhs, const std::vector<double>& x0, double t0, double t_end,
                           const CvodeOdeOptions& options = {});

}  // namespace liftdyn::numerics
