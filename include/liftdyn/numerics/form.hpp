#pragma once
/// \file form.hpp
/// The first-order reliability method (FORM) on a limit state g(u) in standard normal space (failure
/// where g <= 0): the design point u* = argmin |u| subject to g(u) = 0, the reliability index
/// beta = sign(g(0)) |u*| and Pf ~ Phi(-beta) (Hasofer & Lind 1974).
///
/// The search is the improved HL-RF iteration (Rackwitz & Fiessler 1978; step control of Zhang & Der
/// Kiureghian 1997): the HL-RF direction d = [(grad g . u - g) / |grad g|^2] grad g - u, a step
/// lambda = 1, 1/2, 1/4, ... accepted by the Armijo rule on the merit m(u) = |u|^2 / 2 + c |g(u)| with
/// c = 2 |u| / |grad g| + 2 (d is a descent direction of m when c > |u| / |grad g|), and the full step
/// once |d| <= 1e-6 (1 + |u|), where the merit's decrease is below its rounding. Converged when
/// |g| <= tolerance |g(0)| and the part of u orthogonal to grad g is <= tolerance (1 + |u|).
///
/// Several design points (multi-FORM): after the first one, the search restarts from its mirror image
/// -u* and from the 2n points +-beta_1 e_i; a converged point at least kDistinctDesignPoints (relative
/// to its beta) from every point found is kept when beta <= beta_1 + max_beta_gap. The union is then
/// estimated by the sum of the points' Pf (a first-order upper bound, exact for disjoint half-spaces).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// A limit state in standard normal space; both functions must be safe to call from several threads.
struct StandardLimitState {
  int dimension = 0;
  /// g(u).
  std::function<double(const std::vector<double>& u)> value;
  /// g(u), with dg/du written into `gradient` (of size dimension).
  std::function<double(const std::vector<double>& u, std::vector<double>& gradient)> value_and_gradient;
};

/// |u| beyond which Phi(-|u|) underflows (Phi(-38.5) = 1.5e-324): the end of standard normal space.
inline constexpr double kMaxStandardNormalRadius = 38.5;
/// Two design points are the same when closer than this times the larger beta (or than this, near 0).
inline constexpr double kDistinctDesignPoints = 0.05;

struct FormOptions {
  int max_iterations = 100;   ///< HL-RF iterations per search.
  double tolerance = 1e-9;    ///< Relative convergence tolerance (see the file comment).
  int max_design_points = 1;  ///< 1: plain FORM; > 1: multi-FORM restarts.
  double max_beta_gap = 3.0;  ///< Points with beta > beta_1 + gap are dropped (Pf below 1e-3 of the first).
  /// Throws std::invalid_argument for max_iterations < 1, tolerance not in (0, 0.1), max_design_points
  /// < 1 or max_beta_gap not > 0.
  void validate() const;
};

/// Outcome of one search (names: "converged", "not-converged", "not-reached", "degenerate").
enum class FormStatus {
  kConverged,     ///< A design point within the tolerances.
  kNotConverged,  ///< max_iterations without meeting the tolerances: the last iterate is reported.
  kNotReached,    ///< |u| passed kMaxStandardNormalRadius: g = 0 lies beyond what double resolves.
  kDegenerate,    ///< grad g = 0 or not finite, or g not finite: HL-RF has no direction.
};

struct DesignPoint {
  std::vector<double> u;         ///< The design point in standard normal space.
  double g = 0.0;                ///< g(u) at the reported point.
  std::vector<double> gradient;  ///< dg/du at u.
  double beta = 0.0;             ///< sign(g(0)) |u|.
  std::vector<double> alpha;     ///< -grad g / |grad g|: alpha_i^2 are the importance factors (sum 1).
  int iterations = 0;
};

struct FormResult {
  FormStatus status =
      FormStatus::kDegenerate;      ///< Of the first search (the others are dropped unless converged).
  std::vector<DesignPoint> points;  ///< The first search's point, then the other converged ones.
  double g_origin = 0.0;            ///< g(0).
  std::uint64_t evaluations = 0;    ///< Calls of value() plus calls of value_and_gradient().
  /// Sum of Phi(-beta_j) over the points (1 - Phi(beta) for a failing origin); 0 without a point.
  double pf() const;
  /// -Phi^-1(pf()) (equals beta_1 with one point).
  double beta() const;
};

/// One improved HL-RF search from `start`.
FormResult form_search(const StandardLimitState& g, const std::vector<double>& start,
                       const FormOptions& options);
/// FORM from the origin, with the multi-FORM restarts when options.max_design_points > 1.
FormResult form(const StandardLimitState& g, const FormOptions& options = {});

}  // namespace liftdyn::numerics

namespace liftdyn {

template <>
struct EnumNames<numerics::FormStatus> {
  static constexpr const char* kWhat = "FORM status";
  static constexpr std::array kEntries{std::pair{numerics::FormStatus::kConverged, "converged"},
                                       std::pair{numerics::FormStatus::kNotConverged, "not-converged"},
                                       std::pair{numerics::FormStatus::kNotReached, "not-reached"},
                                       std::pair{numerics::FormStatus::kDegenerate, "degenerate"}};
};

}  // namespace liftdyn
