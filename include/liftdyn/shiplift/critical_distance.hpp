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
#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/root_finding.hpp"
#include "liftdyn/shiplift/critical_status.hpp"
#include "liftdyn/shiplift/divergence.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"

namespace liftdyn {

struct StaticCriticalDistance;  // static_criterion.hpp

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

/// The entries of a critical distance (`critical`): a_cr [m] (nothing unless found), status, marginal,
/// evaluations, message.
template <>
const FieldTable<CriticalDistance>& field_table<CriticalDistance>();

/// Options shared by the matrix methods. Defaults probe (1e-3, 1000] m.
struct CriticalDistanceOptions {
  numerics::RootSearchOptions search;
  ModelVariant variant = ModelVariant::kEq12;
  /// a_cr_eigen(): spectra computed on (a_static, a_max] to certify that the static root is the
  /// eigenvalue criterion's root (geometric spacing; a_max is the last).
  int eigen_probes = 5;

  /// The search options' validate(); eigen_probes must be >= 1.
  void validate() const;
};

/// The largest root of det S(a) on (0, a_max], S the stiffness matrix of Eqs. (12): below it the
/// static stiffness has a negative direction (divergence); det S > 0 is required at a_max. From the
/// closed form of static_criterion.hpp (no determinant is computed: evaluations = 0); kFailed when
/// t1 = 0 or t2 = 0, where det S(a) = 0 for every a.
CriticalDistance a_cr_static(const LiftParameters& p, const CriticalDistanceOptions& options = {});

/// The same criterion by the bracketing search on det S(a) of the assembled matrix (root_finding.hpp):
/// the independent check of a_cr_static() in the tests.
CriticalDistance a_cr_static_search(const LiftParameters& p, const CriticalDistanceOptions& options = {});

/// The critical distance of spectral_verdict(): the smallest a above which the verdict is that of
/// a = a_max. Stable there: the largest root of max_i (Re lambda_i + bound_i) (every eigenvalue
/// certainly in the left half-plane above it, so a0 > a_cr_eigen exactly when spectral_verdict(A(a0))
/// is stable, up to the root tolerance). Marginal there: `marginal` is set and the root is that of
/// max_i (Re lambda_i - bound_i) (no eigenvalue certainly in the right half-plane). Unstable there:
/// kUnstableAtMaximum. bound_i: the error bounds of bounded_spectrum().
///
/// det A(a) = det S(a) / det M, so a real eigenvalue crosses 0 exactly at the static root a_s, and
/// below a_s det S < 0 leaves a positive real eigenvalue (unstable). The search therefore starts at
/// a_s: when the spectral abscissa is < 0 at `eigen_probes` geometrically spaced a in (a_s, a_max] and
/// the verdict at a_max (the last) is stable, a_cr = a_s (evaluations = probes). Just above
/// a_s, within the crossing eigenvalue's error bound (1e-11 to 1e-10 relative on the bundled lifts), the
/// verdict is marginal: the computation cannot resolve the sign there, and stable_at_a0 = (a0 > a_cr)
/// holds for every a0 outside that band. A probe that is not stable (a flutter crossing above a_s, a
/// marginal model), or no static root, falls back to a_cr_eigen_search(). A
/// flutter window narrower than the probe spacing (ratio (a_max / a_s)^(1 / probes), about 2.2 for
/// GouPitan2) can be missed, as any sampling can miss it.
CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options = {});
/// a_cr_eigen() from the static root already computed: `static_root` must be
/// static_critical_distance(model_inputs(p), options.search.a_min, options.search.a_max)
/// (static_criterion.hpp), as a batch row has it from its columns (design_batch.hpp). The same result
/// without computing the root again; p and options are validated as there.
CriticalDistance a_cr_eigen(const LiftParameters& p, const CriticalDistanceOptions& options,
                            const StaticCriticalDistance& static_root);

/// Eq. (18) as printed (design_formulas.hpp) as a CriticalDistance: found with its value, or failed
/// where the formula has no real value; evaluations = 0. The `eq18` method of `liftdyn critical`.
CriticalDistance a_cr_eq18_result(const LiftParameters& p);
/// The eigenvalue criterion by the bracketing search on the spectral abscissa from a_max down
/// (root_finding.hpp), about 30 decompositions: the fall-back and the check of a_cr_eigen().
CriticalDistance a_cr_eigen_search(const LiftParameters& p, const CriticalDistanceOptions& options = {});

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

/// The four ways to a critical distance.
enum class CriticalMethod {
  kEq18,    ///< a_cr_eq18_result(): Eq. (18) as printed.
  kStatic,  ///< a_cr_static(): det S(a) = 0.
  kEigen,   ///< a_cr_eigen(): max Re(lambda) = 0.
  kTime,    ///< a_cr_time(): the divergence bisection of paper 1, Sec. 4.
};

/// The critical distance by `method`: `matrix` configures kStatic and kEigen, `time` configures kTime.
CriticalDistance critical_distance(const LiftParameters& p, CriticalMethod method,
                                   const CriticalDistanceOptions& matrix,
                                   const TimeCriticalDistanceOptions& time);
/// The same with the default options of each method.
CriticalDistance critical_distance(const LiftParameters& p, CriticalMethod method);

}  // namespace liftdyn

namespace liftdyn {

/// Names of CriticalMethod (enum_names.hpp): the values of `critical --method`.
template <>
struct EnumNames<CriticalMethod> {
  static constexpr const char* kWhat = "critical-distance method";
  static constexpr std::array kEntries{
      std::pair{CriticalMethod::kEq18, "eq18"}, std::pair{CriticalMethod::kStatic, "static"},
      std::pair{CriticalMethod::kEigen, "eigen"}, std::pair{CriticalMethod::kTime, "time"}};
};

}  // namespace liftdyn
