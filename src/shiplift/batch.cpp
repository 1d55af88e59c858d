#include "liftdyn/shiplift/batch.hpp"

#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

BatchRow evaluate_batch_row(const LiftRecord& record, const BatchOptions& options) {
  const LiftParameters& p = record.parameters;
  BatchRow row;
  row.name = p.name;
  row.a0 = p.a0;
  row.a_cr_eq18 = a_cr_eq18(p);
  row.a_prime_eq23 = a_prime_eq23(p);
  row.a_dprime_eq29 = a_dprime_eq29(p);
  CriticalDistanceOptions critical;
  critical.variant = options.variant;
  row.a_cr_static = a_cr_static(p, critical);
  row.a_cr_eigen = a_cr_eigen(p, critical);
  if (row.a_cr_eq18) row.n_eq18 = safety_factor(p.a0, *row.a_cr_eq18);
  if (const auto a = row.a_cr_eigen.value()) row.n_eigen = safety_factor(p.a0, *a);
  if (options.time_domain) {
    TimeCriticalDistanceOptions time;
    time.variant = options.variant;
    time.bisection.integrator = options.time_integrator;
    row.a_cr_time_damped = a_cr_time(p, time).value();
    row.a_cr_time_undamped = a_cr_time(p.undamped(), time).value();
  }
  row.stable_at_a0 = spectral_verdict(state_matrix(p, p.a0, options.variant)) == Verdict::kStable;
  return row;
}

}  // namespace liftdyn
