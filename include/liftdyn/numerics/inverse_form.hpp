#pragma once
/// \file inverse_form.hpp
/// Inverse FORM, the performance-measure approach (PMA; Tu, Choi & Park 1999): the performance measure
/// of a limit state g(u) in standard normal space at a target reliability index beta_t >= 0 is
///
///     G_p = min g(u) over the sphere |u| = beta_t,
///
/// reached at the most probable point (MPP) u_p. A design meets beta >= beta_t (Pf <= Phi(-beta_t)
/// by FORM) exactly when G_p >= 0: no point of g <= 0 lies inside the ball of radius beta_t. The
/// MPP is found by the advanced-mean-value iteration (Wu, Millwater & Cruse 1990)
/// u <- -beta_t grad g(u) / |grad g(u)|, with a step control: a step that does not lower g is
/// replaced by the arc point beta_t (u + t d) / |u + t d|, t = 1/2, 1/4, ... (AMV alone can cycle on
/// a concave g). Converged when the AMV step moves no coordinate by more than tolerance (1 + beta_t):
/// u is then parallel to -grad g, the optimality condition of the sphere.
///
/// By the envelope theorem, a design variable theta moves G_p by dG_p/dtheta = dg/dtheta at fixed
/// u_p, which is how a design optimisation differentiates the constraint.

#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/form.hpp"

namespace liftdyn::numerics {

struct InverseFormOptions {
  int max_iterations = 50;   ///< AMV steps.
  double tolerance = 1e-10;  ///< Largest coordinate change of a converged AMV step, relative to 1 + beta_t.
  /// Throws std::invalid_argument for max_iterations < 1 or tolerance not in (0, 0.1).
  void validate() const;
};

/// "converged", "stalled", "not-converged", "degenerate".
enum class InverseFormStatus {
  kConverged,     ///< The AMV step met the tolerance.
  kStalled,       ///< No arc step lowers g (its rounding ends the descent): u is the best point seen.
  kNotConverged,  ///< max_iterations without meeting the tolerance: u is the last iterate.
  kDegenerate,    ///< g or grad g not finite, or grad g = 0: no direction.
};

struct PerformanceMeasure {
  InverseFormStatus status = InverseFormStatus::kDegenerate;
  std::vector<double> u;         ///< The MPP on |u| = beta_t.
  double g = 0.0;                ///< G_p = g(u) [unit of g].
  std::vector<double> gradient;  ///< grad g at u.
  int iterations = 0;
  /// Converged or stalled: G_p is usable.
  bool usable() const {
    return status == InverseFormStatus::kConverged || status == InverseFormStatus::kStalled;
  }
};

/// G_p of g at beta_t >= 0 (beta_t = 0: g(0)). Throws std::invalid_argument for beta_t < 0 or not
/// finite, or bad options.
PerformanceMeasure performance_measure(const StandardLimitState& g, double beta_t,
                                       const InverseFormOptions& options = {});

}  // namespace liftdyn::numerics

namespace liftdyn {

template <>
struct EnumNames<numerics::InverseFormStatus> {
  static constexpr const char* kWhat = "inverse FORM status";
  static constexpr std::array kEntries{std::pair{numerics::InverseFormStatus::kConverged, "converged"},
                                       std::pair{numerics::InverseFormStatus::kStalled, "stalled"},
                                       std::pair{numerics::InverseFormStatus::kNotConverged, "not-converged"},
                                       std::pair{numerics::InverseFormStatus::kDegenerate, "degenerate"}};
};

}  // namespace liftdyn
