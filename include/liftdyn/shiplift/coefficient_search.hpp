#pragma once
/// \file coefficient_search.hpp
/// Paper 1, Sec. 3.1: the coefficients b_i(a) of the characteristic polynomial of A(a) (Eq. 16) as
/// functions of the distance of the lifting points a, their minima over an interval of a (the
/// "extremum optimization method" that gives min b_i, i = 10..14), and the root of b14(a) that
/// defines a_cr (Eq. 18).
///
/// Units: SI throughout, the normalisation of `stability` (monic polynomial, b_i in 1/s^i). Paper 1's
/// printed minima [63, 57, 22, -45, -258] use an unstated normalisation and cannot be compared.
///
/// Structure used and tested here: a enters S(a) only through the pitch row and column (a K R / 2
/// couplings, a^2 K / 2 on the diagonal; the sloshing row is the pitch row plus terms free of a), so
/// every b_i(a) and det S(a) is a polynomial of degree <= 2 in a; and S(-a) = P S(a) P with
/// P = diag(1, 1, -1, -1, 1, 1, 1), so it is even: b_i(a) = p_i + q_i a^2 exactly, for both model
/// variants. Hence b_i extends continuously to a = 0, where the model itself (a > 0) is not defined.
///
/// a = 0: the model is evaluated at a >= kSmallestDistance only; a search or curve asked for a < that
/// starts there. Since b_i(a) - b_i(0) = q_i a^2, this moves b_i by q_i * 1e-12 m^2, far below the
/// accuracy of the computed coefficients (kCoefficientZeroRatio = 1e-12 of their scale, with a of
/// order 10 m). b_i is flat to rounding there, so the search stops anywhere in the first micrometres; a
/// minimum whose value cannot be told from the value at an end of the interval (within
/// kCoefficientZeroRatio of the coefficient's scale) is reported at that end, so the argmin of a b_i
/// with q_i > 0 on [0, a_max] is 0.

#include <optional>
#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/box_search.hpp"
#include "liftdyn/numerics/root_finding.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// Smallest distance of the lifting points at which the model is evaluated [m] (see the file comment).
inline constexpr double kSmallestDistance = 1e-6;

/// The first and last coefficient index of the contract's search, paper 1 Sec. 3.1.
inline constexpr int kFirstSearchedCoefficient = 10;
inline constexpr int kLastSearchedCoefficient = kPolynomialDegree;

/// b0..b14 of det(r I - A(a)) [1/s^i] (characteristic_polynomial(eigenvalues(state_matrix(p, a)))).
/// a [m] must be finite and > 0 (assemble_second_order() throws otherwise).
PolynomialCoefficients coefficients_at(const LiftParameters& p, double a,
                                       ModelVariant variant = ModelVariant::kEq12);

/// Options of minimize_coefficients() and b14_root().
struct CoefficientSearchOptions {
  double a_min = 0.0;    ///< Lower end of the interval [m], >= 0 (evaluated from kSmallestDistance).
  double a_max = 200.0;  ///< Upper end [m], > max(a_min, kSmallestDistance). Paper 1: a <= 200 m.
  /// DIRECT-L then COBYLA on [a_min, a_max], 60 evaluations each: b_i is p_i + q_i a^2 (file comment),
  /// so a few trisection levels find the right end or the vertex and the polish does the rest; the
  /// x tolerance 1e-12 of the interval is about 2e-10 m on [0, 200] m.
  numerics::BoxSearchOptions search{60, 60, 1e-12};
  ModelVariant variant = ModelVariant::kEq12;
  int threads = 0;  ///< One coefficient per thread at most; 0 = all cores. The result does not depend on it.
};

/// The minimum of one coefficient b_i(a) over [a_min, a_max].
struct CoefficientMinimum {
  int i = 0;         ///< Coefficient index, 10..14.
  double min = 0.0;  ///< min b_i [1/s^i].
  double argmin =
      0.0;  ///< a at the minimum [m]; an end of the interval when b_i there is the minimum to accuracy.
  /// Natural size of b_i at the middle of the interval (coefficient_scales()) [1/s^i]: the search
  /// minimises b_i / scale so that NLopt sees numbers of order one.
  double scale = 0.0;
  numerics::SearchSummary summary;
};

/// The columns of `coeff-min`'s minima table: i, min [1/s^i], argmin [m], scale [1/s^i], status (of the
/// search), evaluations (global and local together).
template <>
const FieldTable<CoefficientMinimum>& field_table<CoefficientMinimum>();

/// min b_i(a) over [a_min, a_max] for i = 10..14, in that order (paper 1, Sec. 3.1), by DIRECT-L and
/// a COBYLA polish (box_search.hpp). Throws std::invalid_argument for invalid parameters or an
/// empty, inverted or negative interval.
std::vector<CoefficientMinimum> minimize_coefficients(const LiftParameters& p,
                                                      const CoefficientSearchOptions& options = {});

/// Coefficients b_i(a) at `steps` >= 2 equally spaced a in [a_from, a_to] (paper 1, Fig. 3), a below
/// kSmallestDistance evaluated there. Row k holds b0..b14 at the k-th a. Parallel, deterministic.
struct CoefficientCurve {
  std::vector<double> a;                  ///< [m], as requested (a_from may be 0).
  std::vector<PolynomialCoefficients> b;  ///< b_i at max(a, kSmallestDistance).
};
CoefficientCurve coefficient_curve(const LiftParameters& p, double a_from, double a_to, int steps,
                                   ModelVariant variant = ModelVariant::kEq12, int threads = 0);

/// The grid of coefficient_curve() unless the caller chooses one (`coeff-curve`, Python's coeff_curve()):
/// paper 1, Fig. 3's a = 0 .. 30 m, every 0.1 m.
inline constexpr double kCurveFrom = 0.0;
inline constexpr double kCurveTo = 30.0;
inline constexpr int kCurveSteps = 301;

/// Row k of a coefficient curve (a view into CoefficientCurve::a and b).
struct CoefficientCurvePoint {
  double a;                         ///< [m]
  const PolynomialCoefficients& b;  ///< b0..b14 [1/s^i].
};

/// The columns of `coeff-curve`: a [m], then b10..b14 (kFirstSearchedCoefficient ..
/// kLastSearchedCoefficient) in 1/s^i.
template <>
const FieldTable<CoefficientCurvePoint>& field_table<CoefficientCurvePoint>();

/// A polynomial c0 + c2 a^2 in the distance of the lifting points a [m]: the form of det S(a) and of
/// every b_i(a) (file comment). Units those of the represented quantity.
struct EvenQuadratic {
  double c0 = 0.0;  ///< Value at a = 0.
  double c2 = 0.0;  ///< Coefficient of a^2.
  double operator()(double a) const { return c0 + c2 * a * a; }
  /// The positive root sqrt(-c0 / c2) when c0 < 0 < c2 (unstable for small a, stable for large a).
  std::optional<double> positive_root() const;
};

/// det S(a) as an EvenQuadratic from two LU determinants at a = a'' and 2 a'' (a'' = sqrt(2 Cs / K),
/// Eq. 29, the scale of the root, so neither sample is dominated by c0 or by c2 alone).
EvenQuadratic stiffness_determinant_quadratic(const LiftParameters& p,
                                              ModelVariant variant = ModelVariant::kEq12);

/// The static critical distance (root of det S(a) = 0, as a_cr_static()) in closed form from
/// stiffness_determinant_quadratic(): two 7x7 determinants instead of a bracketing search; empty when
/// det S has no positive root with det S > 0 above it. For grids of many (H, d) designs.
std::optional<double> a_cr_static_closed_form(const LiftParameters& p,
                                              ModelVariant variant = ModelVariant::kEq12);

/// The largest root of b14(a) on (max(a_min, kSmallestDistance), a_max], b14 from coefficients_at()
/// (paper 1: a_cr is where b14 = 0), refined by Brent (root_finding.hpp) to relative 1e-13.
numerics::RootSearchResult b14_root(const LiftParameters& p, const CoefficientSearchOptions& options = {});

/// Paper 1's claim that a_cr is where b14 = 0, checked: the root of b14(a) beside the root of
/// det S(a) = 0 (a_cr_static(), the same model variant). Since b14 = det(-A) = det S / det M (file
/// comment), the two agree to the root finders' tolerance.
struct B14RootCheck {
  numerics::RootSearchResult root;            ///< b14_root().
  std::optional<double> b14_zero;             ///< root.root when it converged [m].
  std::optional<double> a_cr_static;          ///< a_cr_static() when found [m].
  std::optional<double> relative_difference;  ///< |b14_zero - a_cr_static| / a_cr_static [-] when both exist.
};
B14RootCheck b14_root_check(const LiftParameters& p, const CoefficientSearchOptions& options = {});
/// The entries of the check: b14_root [m], b14_root_status, a_cr_static [m], root_relative_difference
/// [-]; nothing where the value does not exist.
template <>
const FieldTable<B14RootCheck>& field_table<B14RootCheck>();

}  // namespace liftdyn
