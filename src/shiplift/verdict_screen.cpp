#include "liftdyn/shiplift/verdict_screen.hpp"

#include <cmath>
#include <limits>

#include "liftdyn/numerics/fixed_schur.hpp"
#include "liftdyn/numerics/schur_conditions.hpp"

namespace liftdyn {

std::optional<Verdict> screened_verdict(const StateMatrix& A) {
  if (!A.allFinite()) return std::nullopt;
  StateMatrix T = balance(A);
  constexpr double u = 0.5 * std::numeric_limits<double>::epsilon();
  const double backward_error = kNumStates * u * T.norm();  // as bounded_spectrum(): 14 u ||B||_F
  if (!numerics::real_schur_form<kNumStates>(T)) return std::nullopt;
  const numerics::SchurConditions<kNumStates> schur =
      numerics::schur_conditions<kNumStates>(T, /*pairs_once=*/true);
  StateVector first_order;
  for (int i = 0; i < kNumStates; ++i) {
    first_order(i) = backward_error * schur.conditions(i);
    if (!std::isfinite(first_order(i))) return std::nullopt;
  }
  bool stable = true;
  for (int i = 0; i < kNumStates; ++i) {
    double coupling = 0.0;
    for (int j = 0; j < kNumStates; ++j) {
      if (j == i) continue;
      coupling += first_order(j) / std::sqrt(std::norm(schur.eigenvalues(i) - schur.eigenvalues(j)));
    }
    if (!(coupling < kScreenCoupling)) return std::nullopt;
    const double margin = kScreenMargin * first_order(i) * (1.0 + coupling);
    const double re = schur.eigenvalues(i).real();
    if (re > margin) return Verdict::kUnstable;
    stable = stable && re < -margin;
  }
  if (stable) return Verdict::kStable;
  return std::nullopt;
}

}  // namespace liftdyn
