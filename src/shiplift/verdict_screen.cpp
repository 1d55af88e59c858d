#include "liftdyn/shiplift/verdict_screen.hpp"

#include <cmath>

#include "liftdyn/numerics/fixed_schur.hpp"
#include "liftdyn/numerics/schur_conditions.hpp"
#include "spectral_bounds.hpp"

namespace liftdyn {

std::optional<Verdict> screened_verdict(const StateMatrix& A) {
  if (!A.allFinite()) return std::nullopt;
  StateMatrix T = balance(A);
  const double backward_error = detail::schur_backward_error(T);  // of B, before T becomes its Schur form
  if (!numerics::real_schur_form<kNumStates>(T)) return std::nullopt;
  const numerics::SchurConditions<kNumStates> schur =
      numerics::schur_conditions<kNumStates>(T, /*pairs_once=*/true);
  if (!schur.conditions.allFinite()) return std::nullopt;  // a defective eigenvalue: left to the full path
  const StateVector bounds =
      detail::second_order_bounds(schur.eigenvalues, schur.conditions, backward_error, kScreenCoupling);
  bool stable = true;
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(bounds(i))) return std::nullopt;
    const double re = schur.eigenvalues(i).real();
    if (re > kScreenMargin * bounds(i)) return Verdict::kUnstable;
    stable = stable && re < -kScreenMargin * bounds(i);
  }
  if (stable) return Verdict::kStable;
  return std::nullopt;
}

}  // namespace liftdyn
