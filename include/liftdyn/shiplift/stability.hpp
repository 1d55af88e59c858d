#pragma once
/// \file stability.hpp
/// Stability of the state matrix A of paper 1, Eq. (14): eigenvalues, modal table, the monic
/// characteristic polynomial b0..b14 of Eq. (16), Descartes' sign changes (Eq. 17) and the
/// Hurwitz determinants Delta_1..Delta_13 of Eq. (21).

#include <array>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// Diagonal similarity D^-1 A D with powers of two (Parlett-Reinsch balancing, as LAPACK's
/// dgebal without permutation): exact in floating point, eigenvalues unchanged, and row and column
/// norms equalised so the eigen decomposition of a matrix mixing rad, m and 1/s is accurate.
StateMatrix balance(const StateMatrix& A);

/// The 14 eigenvalues of A [1/s], computed from the balanced matrix, sorted by decreasing real part
/// (ties by decreasing imaginary part). Throws std::invalid_argument when A has a non-finite entry.
ComplexStateVector eigenvalues(const StateMatrix& A);

/// Spectral abscissa max Re(lambda_i) [1/s].
double spectral_abscissa(const ComplexStateVector& lambda);
/// spectral_abscissa(eigenvalues(A)) without sorting the eigenvalues (the same value).
double spectral_abscissa(const StateMatrix& A);

/// One mode of A: a real eigenvalue or one of a complex-conjugate pair (the one with Im > 0).
struct Mode {
  int number = 0;                   ///< Place in the modal table: 1 for the lowest natural frequency.
  std::complex<double> eigenvalue;  ///< lambda [1/s].
  double natural_frequency = 0.0;   ///< |lambda| [rad/s].
  double damping_ratio = 0.0;       ///< -Re(lambda) / |lambda| [-]; negative for a growing mode.
  Dof dominant_dof = Dof::kPhi1;    ///< Degree of freedom with the largest scaled amplitude.
};

/// Modal table of A: one row per real eigenvalue and per complex pair, ordered (and numbered from 1)
/// by increasing natural frequency. The dominant degree of freedom is the one whose position amplitude in the
/// eigenvector, scaled by the square root of its diagonal mass (so rad and m compare as energy), is
/// largest.
std::vector<Mode> modal_table(const StateMatrix& A, const DofVector& mass_diagonal);

/// An eigenvalue counts as real when |Im lambda| is within this fraction of |lambda| (rounding of the
/// eigensolver, about 1e-15 |lambda| for the balanced matrix, with room for a close pair): the modal
/// table then reports it once, with Im = 0.
inline constexpr double kRealEigenvalueTolerance = 1e-12;

/// The columns of `stability`'s modes table: mode (its number), re, im [1/s], natural_frequency
/// [rad/s], damping_ratio [-], dominant_dof.
template <>
const FieldTable<Mode>& field_table<Mode>();

/// Coefficients b0 = 1, b1..b14 of det(r I - A) = sum_i b_i r^(14-i) (Eq. 16), from the expansion of
/// prod_i (r - lambda_i) over the eigenvalues (reliable where Faddeev-LeVerrier is not).
PolynomialCoefficients characteristic_polynomial(const ComplexStateVector& lambda);

/// Coefficients of prod_i (r + |lambda_i|): the natural size of each b_i (|b_i| never exceeds it),
/// against which a computed b_i is judged to be zero.
PolynomialCoefficients coefficient_scales(const ComplexStateVector& lambda);

/// Relative error assumed for each computed coefficient, |db_i| <= ratio * scale_i (the expansion over
/// 14 eigenvalues rounds to a few ulps of the scale; 1e-12 leaves a margin of about 1e3), and the size
/// below which a coefficient counts as zero.
inline constexpr double kCoefficientZeroRatio = 1e-12;

/// Descartes' count of sign changes in b0..b14, Eq. (17): an upper bound on the number of positive
/// real roots of Eq. (16); 0 is necessary for stability. Coefficients with |b_i| <= kCoefficientZeroRatio
/// * scales(i) are skipped as zeros (pass zero scales to skip exact zeros only).
int descartes_sign_changes(const PolynomialCoefficients& b,
                           const PolynomialCoefficients& scales = PolynomialCoefficients::Zero());

/// A real number too large for double kept as sign * 10^log10_abs.
struct ScaledValue {
  int sign = 0;            ///< -1, 0 or +1.
  double log10_abs = 0.0;  ///< log10 of the absolute value (meaningless when sign == 0).
  /// The value as double: +-inf when it overflows.
  double value() const;
};

/// A yes/no answer the computation may leave open: kTrue and kFalse are certified (by the eigenvalues'
/// enclosures, or by determinants whose sign their uncertainty cannot flip); kUnresolved is neither:
/// the computation in double (with the refinement of bounded_spectrum()) cannot decide, which for the
/// stability of a lift means a marginal design, a mode that no damper reaches.
enum class TriState { kFalse, kTrue, kUnresolved };
/// The field value of a TriState (field_table.hpp): true, false, or nothing where unresolved.
inline Flag flag(TriState value) {
  if (value == TriState::kUnresolved) return std::nullopt;
  return value == TriState::kTrue;
}

/// Hurwitz determinants Delta_k, k = 1..13, of the polynomial b (Eq. 21), computed without overflow:
/// the polynomial is scaled r -> s r with s = |b14|^(1/14) (roots of order one), each k x k Hurwitz
/// matrix is LU-factorised with partial pivoting in log form, and Delta_k(b) = Delta_k(scaled) *
/// s^(k(k+1)/2).
struct HurwitzDeterminants {
  std::array<ScaledValue, kPolynomialDegree - 1> delta;  ///< delta[k-1] = Delta_k.
  /// First-order bound on |dDelta_k / Delta_k| when every b_i carries an error of
  /// kCoefficientZeroRatio * scales(i): sum_ij |(H^-1)_ji| |dH_ij| (Jacobi's formula). At 1 or more
  /// the computed sign of Delta_k cannot be trusted and the determinant counts as zero.
  std::array<double, kPolynomialDegree - 1> relative_uncertainty{};
  bool all_positive = false;  ///< Every computed Delta_k > 0 (uncertain signs included).
  /// The contract's `hurwitz_positive`: kTrue when every Delta_k > 0 with relative_uncertainty < 1,
  /// kFalse when some Delta_k < 0 with relative_uncertainty < 1 (certainly not all positive), else
  /// kUnresolved (some sign is zero or not certified).
  TriState positive = TriState::kUnresolved;
};
HurwitzDeterminants hurwitz_determinants(
    const PolynomialCoefficients& b, const PolynomialCoefficients& scales = PolynomialCoefficients::Zero());

/// One Hurwitz determinant with the bound on its relative error: a row of `stability`'s table.
struct HurwitzDeterminant {
  int k = 0;                          ///< 1..13.
  ScaledValue delta;                  ///< Delta_k [SI: the b_i in 1/s^i].
  double relative_uncertainty = 0.0;  ///< HurwitzDeterminants::relative_uncertainty of Delta_k [-].
};
/// Delta_1..Delta_13 of h as rows, k ascending.
std::vector<HurwitzDeterminant> hurwitz_rows(const HurwitzDeterminants& h);

/// The columns of `stability`'s hurwitz_determinants table: k, sign, log10_abs [-] (nothing for a zero
/// determinant), value [SI] (nothing when it overflows double), relative_uncertainty [-].
template <>
const FieldTable<HurwitzDeterminant>& field_table<HurwitzDeterminant>();

/// Relative band around Re = 0, in units of |lambda|, inside which root_locus() counts a locus branch
/// as on the imaginary axis while it tracks crossings.
inline constexpr double kMarginalRelativeTolerance = 1e-10;

/// The eigenvalues of A, in the order of eigenvalues(), with a first-order bound on the error of each
/// [1/s], both from one real Schur decomposition of the balanced matrix B (without Q):
/// |dlambda_i| <= ||E||_2 / s_i with the backward error ||E||_2 <= 14 u ||B||_F of the QR algorithm
/// (u = 2^-53) and s_i = |y_i^H x_i| / (||x_i|| ||y_i||) the eigenvalue's condition from its right and
/// left eigenvectors (Wilkinson; Golub & Van Loan, 4th ed., Sec. 7.2.2), computed on the Schur form
/// (numerics/schur_conditions.hpp), times 1 + sum_j b_j / |lambda_i - lambda_j| (b: those first-order
/// bounds), the second-order term of the perturbation expansion (Wilkinson, The Algebraic Eigenvalue
/// Problem, Sec. 2.10), which matters when two ill-conditioned eigenvalues are close. A defective or
/// nearly defective eigenvalue, one whose neighbours' bounds reach half its distance to them (sum >= 1/2,
/// where the expansion says nothing), and every eigenvalue when the QR iteration does not converge get
/// an infinite bound.
struct BoundedSpectrum {
  ComplexStateVector eigenvalues;
  StateVector error_bounds;
};
BoundedSpectrum bounded_spectrum(const StateMatrix& A);

enum class Verdict { kStable, kMarginal, kUnstable };

/// Verdict from the eigenvalues and their error bounds: unstable when some Re(lambda_i) > bound_i
/// (certainly in the right half-plane), else marginal when some |Re(lambda_i)| <= bound_i (the
/// computation cannot tell its sign: an undamped mode), else stable (every Re(lambda_i) < -bound_i).
Verdict spectral_verdict(const ComplexStateVector& lambda, const StateVector& bounds);
/// The verdict of bounded_spectrum(A): its eigenvalues with their bounds. Decided first by the faster
/// screen of verdict_screen.hpp (the same verdict where it decides), which leaves the eigenvalues within
/// a margin of their bounds, and the clusters, to bounded_spectrum().
Verdict spectral_verdict(const StateMatrix& A);

/// "Asymptotically stable" as a certified answer: kTrue for stable, kFalse for unstable (an eigenvalue
/// certainly in the right half-plane), kUnresolved for marginal (the contract's `stable_at_a0`).
TriState is_stable(Verdict v);

/// Verdict from the Routh-Hurwitz criterion: stable when b1..b14 > 0 and every Delta_k > 0; marginal
/// when none is negative but some is zero (b_i relative to `scales`, Delta_k when its sign is
/// indeterminate: relative_uncertainty >= 1); unstable otherwise.
Verdict hurwitz_verdict(const PolynomialCoefficients& b, const PolynomialCoefficients& scales,
                        const HurwitzDeterminants& h);

/// Everything the `stability` command reports for one state matrix.
struct StabilityReport {
  ComplexStateVector eigenvalues;
  double spectral_abscissa = 0.0;       ///< [1/s]
  PolynomialCoefficients coefficients;  ///< b0..b14
  /// |b14 - det(-A)| / |det(-A)|: the expansion over the eigenvalues checked against an LU
  /// determinant (b14 = det(-A) = prod(-lambda_i)).
  double b14_determinant_mismatch = 0.0;
  int sign_changes = 0;
  HurwitzDeterminants hurwitz;
  StateVector eigenvalue_error_bounds;   ///< [1/s], bounded_spectrum() (with `eigenvalues`).
  Verdict verdict = Verdict::kUnstable;  ///< The spectral verdict (eigenvalues are the reference).
  Verdict hurwitz_verdict = Verdict::kUnstable;
  /// The Routh-Hurwitz test decided: no b_i or Delta_k has a sign its uncertainty cannot certify. When
  /// it did not (Delta_13 of a weakly damped design is smaller than its first-order bound although
  /// every computed determinant is positive) it says marginal, and cannot confirm or contradict the
  /// eigenvalues.
  bool hurwitz_resolved = false;
  /// The Routh-Hurwitz verdict equals the spectral verdict, or the Hurwitz test is unresolved and no
  /// computed determinant contradicts the spectral verdict (all positive for stable, some <= 0 else).
  bool verdicts_agree = false;
};
StabilityReport analyze_stability(const StateMatrix& A);

/// The scalar entries of `stability` (the lists eigenvalues, eigenvalue_error_bounds and coefficients,
/// and the Hurwitz determinants, are not fields): spectral_abscissa [1/s], b14_determinant_mismatch
/// [-], sign_changes, hurwitz_positive (nothing where unresolved), verdict, hurwitz_verdict,
/// hurwitz_resolved, verdicts_agree.
template <>
const FieldTable<StabilityReport>& field_table<StabilityReport>();

struct LiftParameters;  // lift_parameters.hpp

/// Why the spectral verdict of p is marginal (is_stable() unresolved), for people: a mode that no damper
/// reaches when some gamma is 0 (all of them: the undamped model, whose eigenvalues are on the imaginary
/// axis), else an eigenvalue whose verified enclosure touches Re = 0.
std::string unresolved_verdict_cause(const LiftParameters& p);

}  // namespace liftdyn

namespace liftdyn {

/// Names of TriState (enum_names.hpp): the values of `stable_at_a0` and `hurwitz_positive`.
template <>
struct EnumNames<TriState> {
  static constexpr const char* kWhat = "tri-state answer";
  static constexpr std::array kEntries{std::pair{TriState::kTrue, "true"},
                                       std::pair{TriState::kFalse, "false"},
                                       std::pair{TriState::kUnresolved, "unresolved"}};
};

/// Names of Verdict (enum_names.hpp).
template <>
struct EnumNames<Verdict> {
  static constexpr const char* kWhat = "verdict";
  static constexpr std::array kEntries{std::pair{Verdict::kStable, "stable"},
                                       std::pair{Verdict::kMarginal, "marginal"},
                                       std::pair{Verdict::kUnstable, "unstable"}};
};

}  // namespace liftdyn
