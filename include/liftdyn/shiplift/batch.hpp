#pragma once
/// \file batch.hpp
/// One row of the `batch` check: every critical distance of one lift, from the printed formulas and
/// from the model matrices, beside the published values of paper 1, Table 1.

#include <optional>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"

namespace liftdyn {

struct BatchOptions {
  ModelVariant variant = ModelVariant::kEq12;
  /// Fill a_cr_time_damped / a_cr_time_undamped (two time-domain bisections per lift).
  bool time_domain = false;
  /// Integrator of the time-domain bisections (exact by default: the fastest of the three, which agree).
  IntegratorOptions time_integrator = IntegratorOptions{}.with_kind(IntegratorKind::kExact);
};

struct BatchRow {
  std::string name;
  double a0 = 0.0;                           ///< [m]
  std::optional<double> a_cr_eq18;           ///< Eq. (18) as printed [m]
  std::optional<double> a_prime_eq23;        ///< Eq. (23) [m]
  double a_dprime_eq29 = 0.0;                ///< Eq. (29) [m]
  CriticalDistance a_cr_static;              ///< det S(a) = 0
  CriticalDistance a_cr_eigen;               ///< max Re(lambda) = 0, the row's damping
  std::optional<double> a_cr_time_damped;    ///< time-domain bisection, the row's damping [m]
  std::optional<double> a_cr_time_undamped;  ///< time-domain bisection, gamma = 0 [m]
  std::optional<double> n_eq18;              ///< a0 / a_cr_eq18
  std::optional<double> n_eigen;             ///< a0 / a_cr_eigen
  bool stable_at_a0 = false;                 ///< spectral verdict at a = a0 is stable
};

/// Evaluates the formula and matrix columns for one lift, and the time-domain columns when
/// options.time_domain (they stay empty when a bisection finds no critical distance).
BatchRow evaluate_batch_row(const LiftRecord& record, const BatchOptions& options = {});

/// Relative deviation 100 (engine / published - 1) [%] of an engine value from a published one; empty
/// when either is absent or not finite, the published value is 0, or the ratio overflows.
std::optional<double> deviation_percent(const std::optional<double>& engine,
                                        const std::optional<double>& published);

}  // namespace liftdyn
