#pragma once
/// \file reliability_hd_design.hpp
/// Reliability-based design of the lifting height H and the rope diameter d (`reliability-design
/// --vary H,d`): the (H, d) of least cost over optimize-hd's box of designs (hd_design.hpp: K by
/// Eq. (32), R = hoist_diameter_ratio d / 2) subject to Pf = P(a0 <= n_required a_cr) <= pf_target for
/// the spec's scatter:
///
///     min cost(H, d)  over the box,  subject to  G_p(H, d) = min_{|u| = beta_t} g(u; H, d) >= 0,
///
/// the performance-measure form of beta(H, d) >= beta_t = -Phi^-1(pf_target) (numerics/inverse_form.hpp).
///
/// The spec's K and R describe the lift's as-built values and their scatter; at a design (H, d) they
/// keep their relative scatter: their distributions are scaled by K(H, d) / K and R(H, d) / R of the
/// lift (hd_design_problem()). Every other input keeps its distribution.
///
/// The cost (HdCost): optimize-hd's objective, the critical distance a(H, d) of the nominal design
/// (default), or the steel volume of the ropes N pi d^2 / 4 H. Both grow with H and the reliability
/// falls with H, so H = H_min; a(H, d) and the reliability both improve towards d_max in the paper's
/// box, so with a(H, d) the constraint is inactive or no design meets it, while the rope volume
/// trades d against the target (the constraint active).
///
/// The search: the unconstrained minimum of the cost over the box (optimize-hd's DIRECT-L + polish); if
/// it meets G_p >= 0 it is the design (the constraint inactive). Otherwise the most reliable design
/// (max G_p by the same search) decides feasibility; from the best feasible of it and a grid of designs,
/// SLSQP (NLopt) minimises the cost on the unit box with the constraint G_p >= 0, whose gradient is
/// dg/d(H, d) at the fixed MPP (the envelope theorem). The final design is analysed by FORM and checked
/// by importance sampling at its design point (run_reliability()).

#include <cstdint>
#include <optional>
#include <string>

#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/reliability.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

enum class HdCost {
  kCriticalDistance,  ///< a(H, d) [m], optimize-hd's objective.
  kRopeVolume,        ///< N pi d^2 / 4 H [m^3], the steel of the chamber ropes.
};
/// "a-cr", "rope" (--cost).
template <>
struct EnumNames<HdCost> {
  static constexpr const char* kWhat = "cost";
  static constexpr std::array kEntries{std::pair{HdCost::kCriticalDistance, "a-cr"},
                                       std::pair{HdCost::kRopeVolume, "rope"}};
};

/// The problem at a design (H, d): nominal = hd_lift(problem.nominal, H, d, hd), the spec's K and R
/// distributions scaled by the ratio of the design's K and R to the lift's.
UncertaintyProblem hd_design_problem(const UncertaintyProblem& problem, double H, double d,
                                     const HdDesignOptions& hd);

/// a(H, d) [m]: the limit state's criterion (static, eq18 or eigen, as LiftLimitState::critical_distance())
/// at the nominal inputs of the design; NaN where it has no value.
double hd_design_cost(const UncertaintyProblem& problem, double H, double d, const HdDesignOptions& hd);

/// The cost of a design: a(H, d) [m] or the rope volume [m^3].
double hd_cost(HdCost cost, const UncertaintyProblem& problem, double H, double d, const HdDesignOptions& hd);

/// G_p(H, d) [m] at beta_t (NaN where the inverse FORM search gives none); counts its evaluations.
double hd_performance_measure(const UncertaintyProblem& problem, double H, double d, double beta_t,
                              const HdDesignOptions& hd, std::uint64_t* evaluations = nullptr);

struct ReliabilityHdDesign {
  HdCost cost_kind = HdCost::kCriticalDistance;
  std::optional<double> H, d;         ///< The design [m]; empty when none meets the target.
  std::optional<double> cost;         ///< Its cost [m or m^3].
  std::optional<double> a_cr;         ///< Its a(H, d) [m].
  std::optional<double> K, R;         ///< Its Eq. (32) stiffness [N/m] and hoist radius [m].
  std::optional<double> performance;  ///< G_p at the design [m] (>= 0 up to the tolerance).
  bool constraint_active = false;     ///< The unconstrained minimum of the cost misses the target.
  double H_unconstrained = 0.0, d_unconstrained = 0.0;  ///< The least cost over the box [m].
  double cost_unconstrained = 0.0;                      ///< [m or m^3]
  double performance_unconstrained = 0.0;               ///< G_p there [m] (< 0: the constraint is active).
  double H_most_reliable = 0.0, d_most_reliable = 0.0;  ///< Max G_p (searched only when active) [m].
  std::optional<double> performance_most_reliable;      ///< [m]
  ReliabilityResult check;  ///< FORM (one design point) and importance sampling at the design.
  std::uint64_t model_evaluations = 0;
  ReliabilityStatus status = ReliabilityStatus::kOk;  ///< ok, infeasible, not-converged, below-resolution.
  std::string message;
};

/// Throws std::invalid_argument for pf_target not in (0, 0.5), a bad box (check_hd_box()) or bad check
/// options. No design of the box meets the target: status kInfeasible, the message names the most
/// reliable design and its FORM Pf.
ReliabilityHdDesign reliability_design_hd(const UncertaintyProblem& problem, double pf_target,
                                          const HdDesignOptions& hd, const ReliabilityOptions& check,
                                          HdCost cost = HdCost::kCriticalDistance);

}  // namespace liftdyn
