#pragma once
/// \file critical_distance.hpp
/// The critical distance of the lifting points a_cr from the model matrices: the root of
/// det S(a) = 0 (static divergence, paper 1's b14 = 0) and the smallest a above which every
/// eigenvalue of A(a) has Re < 0. Both find their own bracket on (0, a_max] (root_finding.hpp).
/// The time-domain method of paper 1, Sec. 4 bisects between diverging and non-diverging runs
/// (divergence.hpp).

#include <optional>
#include <string>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/numerics/root_finding.hpp"
#include "liftdyn/shiplift/divergence.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace liftdyn {

enum class CriticalStatus {
  kFound,              ///< a_cr located; the model is stable (or marginal, undamped) on (a_cr, a_max].
  kNoCrossing,         ///< Stable on the whole probed range [a_min, a_max]: no critical distance.
  kUnstableAtMaximum,  ///< Not stable even at a = a_max: no critical distance in (0, a_max].
  kFailed,             ///< The root finder did not converge or met a non-finite value.
};

struct CriticalDistance {
  CriticalStatus status = CriticalStatus::kFailed;
  double a_cr = 0.0;    ///< [m]; meaningful only when status == kFound.
  int evaluations = 0;  ///< Determinants or eigen decompositions computed.
  std::string message;  ///< One line for people: what was found, or why not.
  /// a_cr_eigen only: the model is at best marginally stable (some mode keeps |Re lambda| within its
  /// error bound at a_max: all gammas zero, or gamma1 = gamma3 = 0 with gamma2 > 0, which leaves the
  /// symmetric modes undamped). It is then never asymptotically stable, and a_cr is the boundary between
  /// unstable and marginal (bounded, not decaying) responses: verdict `marginal` above it.
  bool marginal = false;

  /// a_cr [m] when status == kFound, empty otherwise.
  std::optional<double> value() const {
    return status == CriticalStatus::kFound ? std::optional<double>(a_cr) : std::nullopt;
  }
};

/// Options shared by the matrix methods. Defaults probe (1e-3, 1000] m.
struct CriticalDistanceOptions {
  numerics::RootSearchOptions search;
  ModelVariant variant = ModelVariant::kEq12;

  /// The search options' validate() (the variant is an enum).
  void validate() const { search.validate(); }
};

/// The largest root of det S(a) on (0, a_max], S the stiffness matrix of Eqs. (12): below it the
/// static stiffness has a negative direction (divergence); det S > 0 is required at a_max.
CriticalDistance a_cr_static(const LiftParameters& p, const CriticalDistanceOptions& options = {});

/// The critical distance of spectral_verdict(): the smallest a above which the verdict is that of a =
/// a_max. Stable there: the largest root of max_i (Re lambda_i + bound_i) (every eigenvalue certainly in
/// the left half-plane above it, so a0 > a_cr_eigen exactly when spectral_verdict(A(a0)) is stable, up to
/// the 1e-13 root tolerance). Marginal there: `marginal` is set and the root is that of max_i (Re
/// lambda_i - bound_i) (no eigenvalue certainly in the right half-plane). Unstable there:
/// kUnstableAtMaximum. bound_i: eigenvalue_error_bounds().
CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options = {});

/// Eq. (18) as printed (design_formulas.hpp) as a CriticalDistance: found with its value, or failed
/// where the formula has no real value; evaluations = 0. The `eq18` method of `liftdyn critical`.
CriticalDistance a_cr_eq18_result(const LiftParameters& p);

/// Options of a_cr_time.
struct TimeCriticalDistanceOptions {
  DivergenceBisectionOptions bisection;  ///< Rule (500 s, growth factor), integrator, 1 mm tolerance.
  ModelVariant variant = ModelVariant::kEq12;
  StateVector x0 = paper_initial_state();  ///< Initial disturbance, paper 1, Sec. 4.

  /// The bisection's validate() and a finite x0; throws std::invalid_argument.
  void validate() const;
};

/// The time-domain critical distance of paper 1, Sec. 4: the smallest a whose run from x0 does not
/// diverge, bisected to the tolerance from a bracket found from a0 (divergence.hpp states the rule).
/// Uses the damping of `p` as given (pass p.undamped() for the undamped model). evaluations = runs.
CriticalDistance a_cr_time(const LiftParameters& p, const TimeCriticalDistanceOptions& options = {});

}  // namespace liftdyn

namespace liftdyn {

/// Names of CriticalStatus (enum_names.hpp).
template <>
struct EnumNames<CriticalStatus> {
  static constexpr const char* kWhat = "critical-distance status";
  static constexpr std::array kEntries{std::pair{CriticalStatus::kFound, "found"},
                                       std::pair{CriticalStatus::kNoCrossing, "no-crossing"},
                                       std::pair{CriticalStatus::kUnstableAtMaximum, "unstable-at-maximum"},
                                       std::pair{CriticalStatus::kFailed, "failed"}};
};

}  // namespace liftdyn
