#pragma once
/// \file integrator.hpp
/// One entry point for the three integrators of the linear lift model X' = A X (paper 1, Eq. 14):
/// Dormand-Prince RK45, SUNDIALS CVODE and the exact propagator exp(A h).

#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/rk45_options.hpp"
#include "liftdyn/shiplift/cvode_integrator.hpp"
#include "liftdyn/shiplift/exact_propagator.hpp"
#include "liftdyn/shiplift/lti_problem.hpp"

namespace liftdyn {

/// Which integrator integrate_lti uses.
enum class IntegratorKind { kRk45, kCvode, kExact };

/// The integrator and the options of each; only the options of `kind` are used.
struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::kRk45;
  numerics::Rk45Options rk45;
  CvodeOptions cvode;
  ExactPropagatorOptions exact;

  /// Validates the options of `kind` (the ones integrate_lti uses); throws std::invalid_argument.
  void validate() const;

  /// The same options with another kind.
  IntegratorOptions with_kind(IntegratorKind other) const {
    IntegratorOptions copy = *this;
    copy.kind = other;
    return copy;
  }
};

/// Integrates the problem with the chosen integrator; see LtiProblem for the grid, the stop threshold
/// and the observer, and each integrator's header for its summary. Invalid input throws
/// std::invalid_argument; numerical failures are statuses of the summary.
LtiResult integrate_lti(const LtiProblem& problem, const IntegratorOptions& options,
                        const LtiObserver& observer = {});

/// RK45 on the problem (numerics::rk45_integrate with X' = A X; grid samples from the dense output).
LtiResult rk45_integrate_lti(const LtiProblem& problem, const numerics::Rk45Options& options,
                             const LtiObserver& observer = {});

}  // namespace liftdyn

namespace liftdyn {

/// Names of IntegratorKind (enum_names.hpp).
template <>
struct EnumNames<IntegratorKind> {
  static constexpr const char* kWhat = "integrator";
  static constexpr std::array kEntries{std::pair{IntegratorKind::kRk45, "rk45"},
                                       std::pair{IntegratorKind::kCvode, "cvode"},
                                       std::pair{IntegratorKind::kExact, "exact"}};
};

}  // namespace liftdyn
