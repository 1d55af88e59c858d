#pragma once
/// \file sorm.hpp
/// Second-order corrections of FORM at a design point u* (form.hpp) from the principal curvatures
/// kappa_i of the limit-state surface g = 0 there: the eigenvalues of P H P / |grad g| on the tangent
/// space (P = I - n n^T, n = grad g / |grad g|, H the Hessian of g at u*), kappa > 0 where the
/// surface bends away from the origin (the failure domain is smaller than FORM's half-space).
///
/// - Breitung (1984): Pf = Phi(-beta) prod (1 + beta kappa_i)^(-1/2), asymptotic for beta -> infinity.
/// - Hohenbichler & Rackwitz (1988): Pf = Phi(-beta) prod (1 + kappa_i phi(beta) / Phi(-beta))^(-1/2).
/// - Tvedt (1990): the three-term formula A1 + A2 + A3, exact for a parabolic surface to third order.
///
/// A formula whose factors are not all > 0 (a surface curved towards the origin more than the sphere
/// of radius beta) is empty. With beta < 0 (the origin fails) the corrections apply to the safe
/// domain: Pf = 1 - Pf'(-beta, -kappa).

#include <cstdint>
#include <optional>
#include <vector>

#include "liftdyn/numerics/form.hpp"

namespace liftdyn::numerics {

/// The symmetric Hessian of g at u by central differences of the gradient with step h in each u_i:
/// H_ij = [dg/du_i(u + h e_j) - dg/du_i(u - h e_j)] / (2 h), symmetrised; 2 n gradient calls are
/// added to `evaluations`. Error O(h^2 g''') + O(eps |grad g| / h).
std::vector<std::vector<double>> gradient_difference_hessian(const StandardLimitState& g,
                                                             const std::vector<double>& u, double h,
                                                             std::uint64_t& evaluations);

/// Step of gradient_difference_hessian() in standard normal space (u is dimensionless, O(1)).
inline constexpr double kHessianStep = 1e-4;

struct SormEstimate {
  std::vector<double> curvatures;                       ///< kappa_i, ascending (n - 1 of them).
  std::optional<double> breitung, hohenbichler, tvedt;  ///< Pf by each formula.
};

/// The curvatures and the three formulas at design point p with Hessian `hessian`.
SormEstimate sorm(const DesignPoint& p, const std::vector<std::vector<double>>& hessian);

}  // namespace liftdyn::numerics
