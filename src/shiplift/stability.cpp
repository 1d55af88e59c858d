#include "liftdyn/shiplift/stability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "internal/eigenvalue_order.hpp"
#include "liftdyn/numerics/hessenberg_qr-inl.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {
namespace {

/// Balances A in place (Parlett & Reinsch 1969, as EISPACK balanc) and returns the scaling d with
/// A_balanced = diag(d)^-1 A diag(d).
StateVector balance_in_place(StateMatrix& A) {
  constexpr double kRadix = 2.0;
  StateVector d = StateVector::Ones();
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (int i = 0; i < kNumStates; ++i) {
      double c = A.col(i).cwiseAbs().sum() - std::abs(A(i, i));
      double r = A.row(i).cwiseAbs().sum() - std::abs(A(i, i));
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      double g = r / kRadix;
      while (c < g) {
        f *= kRadix;
        c *= kRadix * kRadix;
      }
      g = r * kRadix;
      while (c > g) {
        f /= kRadix;
        c /= kRadix * kRadix;
      }
      if ((c + r) / f < 0.95 * s) {
        converged = false;
        A.row(i) /= f;
        A.col(i) *= f;
        d(i) *= f;
      }
    }
  }
  return d;
}

void sort_eigenvalues(ComplexStateVector& lambda) {
  std::sort(lambda.data(), lambda.data() + kNumStates, detail::descending);
}

}  // namespace

PolynomialCoefficients coefficient_scales(const ComplexStateVector& lambda) {
  PolynomialCoefficients e = PolynomialCoefficients::Zero();
  e(0) = 1.0;
  for (int i = 0; i < kNumStates; ++i) {
    const double m = std::abs(lambda(i));
    for (int k = i + 1; k >= 1; --k) e(k) += m * e(k - 1);
  }
  return e;
}

namespace {

int coefficient_sign(double b, double scale) {
  if (std::abs(b) <= kCoefficientZeroRatio * scale || b == 0.0) return 0;
  return b > 0.0 ? 1 : -1;
}

}  // namespace

StateMatrix balance(const StateMatrix& A) {
  StateMatrix B = A;
  balance_in_place(B);
  return B;
}

namespace {

/// The eigenvalues of eigenvalues(), in the QR's order.
ComplexStateVector unsorted_eigenvalues(const StateMatrix& A) {
  if (!A.allFinite()) throw std::invalid_argument("the state matrix has non-finite entries");
  StateMatrix B = A;
  balance_in_place(B);
  ComplexStateVector lambda;
  if (!numerics::hessenberg_qr_eigenvalues(B, lambda)) {
    lambda = Eigen::EigenSolver<StateMatrix>(B, /*computeEigenvectors=*/false).eigenvalues();
  }
  return lambda;
}

}  // namespace

ComplexStateVector eigenvalues(const StateMatrix& A) {
  ComplexStateVector lambda = unsorted_eigenvalues(A);
  sort_eigenvalues(lambda);
  return lambda;
}

double spectral_abscissa(const ComplexStateVector& lambda) { return lambda.real().maxCoeff(); }

double spectral_abscissa(const StateMatrix& A) { return spectral_abscissa(unsorted_eigenvalues(A)); }

std::vector<Mode> modal_table(const StateMatrix& A, const DofVector& mass_diagonal) {
  if (!A.allFinite()) throw std::invalid_argument("the state matrix has non-finite entries");
  StateMatrix B = A;
  const StateVector d = balance_in_place(B);
  Eigen::EigenSolver<StateMatrix> solver(B, /*computeEigenvectors=*/true);
  const ComplexStateVector lambda = solver.eigenvalues();
  const auto vectors = solver.eigenvectors();
  std::vector<Mode> modes;
  for (int k = 0; k < kNumStates; ++k) {
    const std::complex<double> l = lambda(k);
    const double magnitude = std::abs(l);
    const bool is_real = std::abs(l.imag()) <= kRealEigenvalueTolerance * magnitude;  // lambda = 0 too
    if (!is_real && l.imag() < 0.0) continue;  // report each conjugate pair once
    Mode mode;
    mode.eigenvalue = is_real ? std::complex<double>(l.real(), 0.0) : l;
    mode.natural_frequency = magnitude;
    mode.damping_ratio = magnitude > 0.0 ? -l.real() / magnitude : 0.0;
    double best = -1.0;
    for (int i = 0; i < kNumDof; ++i) {
      const int q = position_index(static_cast<Dof>(i));
      const double amplitude = std::abs(vectors(q, k)) * d(q) * std::sqrt(mass_diagonal(i));
      if (amplitude > best) {
        best = amplitude;
        mode.dominant_dof = static_cast<Dof>(i);
      }
    }
    modes.push_back(mode);
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& x, const Mode& y) { return x.natural_frequency < y.natural_frequency; });
  for (std::size_t i = 0; i < modes.size(); ++i) modes[i].number = static_cast<int>(i + 1);
  return modes;
}

template <>
const FieldTable<Mode>& field_table<Mode>() {
  using R = const Mode&;
  static const FieldTable<Mode> table = {
      {"mode", "", [](R m) -> FieldValue { return std::int64_t{m.number}; }},
      {"re", "1/s", [](R m) { return field_number(m.eigenvalue.real()); }},
      {"im", "1/s", [](R m) { return field_number(m.eigenvalue.imag()); }},
      {"natural_frequency", "rad/s", [](R m) { return field_number(m.natural_frequency); }},
      {"damping_ratio", "-", [](R m) { return field_number(m.damping_ratio); }},
      {"dominant_dof", "", [](R m) { return field_enum(m.dominant_dof); }},
  };
  return table;
}

PolynomialCoefficients characteristic_polynomial(const ComplexStateVector& lambda) {
  Eigen::Matrix<std::complex<double>, kPolynomialDegree + 1, 1> c;
  c.setZero();
  c(0) = 1.0;
  for (int i = 0; i < kNumStates; ++i) {
    for (int k = i + 1; k >= 1; --k) c(k) -= lambda(i) * c(k - 1);
  }
  return c.real();
}

int descartes_sign_changes(const PolynomialCoefficients& b, const PolynomialCoefficients& scales) {
  int changes = 0;
  int previous = 0;
  for (int i = 0; i <= kPolynomialDegree; ++i) {
    const int s = coefficient_sign(b(i), scales(i));
    if (s == 0) continue;
    if (previous != 0 && s != previous) ++changes;
    previous = s;
  }
  return changes;
}

double ScaledValue::value() const {
  if (sign == 0) return 0.0;
  if (log10_abs > std::numeric_limits<double>::max_exponent10) {
    return sign * std::numeric_limits<double>::infinity();
  }
  return sign * std::pow(10.0, log10_abs);
}

HurwitzDeterminants hurwitz_determinants(const PolynomialCoefficients& b,
                                         const PolynomialCoefficients& scales) {
  constexpr int n = kPolynomialDegree;
  double s = std::pow(std::abs(b(n)), 1.0 / n);
  if (!(s > 0.0) || !std::isfinite(s)) s = 1.0;
  PolynomialCoefficients c, c_error;
  for (int i = 0; i <= n; ++i) {
    c(i) = b(i) / std::pow(s, i);
    c_error(i) = kCoefficientZeroRatio * scales(i) / std::pow(s, i);
  }
  auto entry = [&](const PolynomialCoefficients& v, int i, int j) {
    const int index = 2 * (j + 1) - (i + 1);  // Eq. (21): H_ij = b_(2j - i), 1-based
    return (index < 0 || index > n) ? 0.0 : v(index);
  };

  HurwitzDeterminants h;
  h.all_positive = true;
  bool certified_positive = true, certified_negative = false;
  for (int k = 1; k <= n - 1; ++k) {
    Eigen::MatrixXd H(k, k), dH(k, k);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        H(i, j) = entry(c, i, j);
        dH(i, j) = entry(c_error, i, j);
      }
    }
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(H);
    const Eigen::MatrixXd& U = lu.matrixLU();
    int sign = lu.permutationP().determinant();
    double log_abs = 0.0;
    for (int i = 0; i < k; ++i) {
      const double u = U(i, i);
      if (u == 0.0) {
        sign = 0;
        break;
      }
      if (u < 0.0) sign = -sign;
      log_abs += std::log10(std::abs(u));
    }
    ScaledValue& delta = h.delta[k - 1];
    delta.sign = sign;
    delta.log10_abs = sign == 0 ? 0.0 : log_abs + 0.5 * k * (k + 1) * std::log10(s);
    // Jacobi: dDelta / Delta = trace(H^-1 dH); bound it by the absolute values.
    h.relative_uncertainty[k - 1] = sign == 0 ? std::numeric_limits<double>::infinity()
                                              : (lu.inverse().transpose().cwiseAbs().cwiseProduct(dH)).sum();
    if (sign <= 0) h.all_positive = false;
    const bool certified = sign != 0 && h.relative_uncertainty[k - 1] < 1.0;
    certified_positive = certified_positive && certified && sign > 0;
    certified_negative = certified_negative || (certified && sign < 0);
  }
  h.positive = certified_negative   ? TriState::kFalse
               : certified_positive ? TriState::kTrue
                                    : TriState::kUnresolved;
  return h;
}

std::vector<HurwitzDeterminant> hurwitz_rows(const HurwitzDeterminants& h) {
  std::vector<HurwitzDeterminant> rows;
  for (int k = 0; k < kPolynomialDegree - 1; ++k)
    rows.push_back(
        {k + 1, h.delta[static_cast<std::size_t>(k)], h.relative_uncertainty[static_cast<std::size_t>(k)]});
  return rows;
}

template <>
const FieldTable<HurwitzDeterminant>& field_table<HurwitzDeterminant>() {
  using R = const HurwitzDeterminant&;
  static const FieldTable<HurwitzDeterminant> table = {
      {"k", "", [](R h) -> FieldValue { return std::int64_t{h.k}; }},
      {"sign", "", [](R h) -> FieldValue { return std::int64_t{h.delta.sign}; }},
      {"log10_abs", "-",
       [](R h) { return h.delta.sign == 0 ? FieldValue() : field_number(h.delta.log10_abs); }},
      {"value", "SI", [](R h) { return field_number(h.delta.value()); }},
      {"relative_uncertainty", "-", [](R h) { return field_number(h.relative_uncertainty); }},
  };
  return table;
}

Verdict hurwitz_verdict(const PolynomialCoefficients& b, const PolynomialCoefficients& scales,
                        const HurwitzDeterminants& h) {
  bool zero_seen = false;
  for (int i = 1; i <= kPolynomialDegree; ++i) {
    const int s = coefficient_sign(b(i), scales(i));
    if (s < 0) return Verdict::kUnstable;
    if (s == 0) zero_seen = true;
  }
  for (int k = 0; k < kPolynomialDegree - 1; ++k) {
    const bool is_zero = h.delta[k].sign == 0 || !(h.relative_uncertainty[k] < 1.0);
    if (is_zero) {
      zero_seen = true;
    } else if (h.delta[k].sign < 0) {
      return Verdict::kUnstable;
    }
  }
  return zero_seen ? Verdict::kMarginal : Verdict::kStable;
}

StabilityReport analyze_stability(const StateMatrix& A) {
  StabilityReport report;
  const BoundedSpectrum spectrum = bounded_spectrum(A);
  report.eigenvalues = spectrum.eigenvalues;
  report.spectral_abscissa = spectral_abscissa(report.eigenvalues);
  report.coefficients = characteristic_polynomial(report.eigenvalues);
  const PolynomialCoefficients scales = coefficient_scales(report.eigenvalues);
  const double det_minus_a = (-A).partialPivLu().determinant();
  report.b14_determinant_mismatch =
      det_minus_a == 0.0
          ? std::abs(report.coefficients(kPolynomialDegree))
          : std::abs(report.coefficients(kPolynomialDegree) - det_minus_a) / std::abs(det_minus_a);
  report.sign_changes = descartes_sign_changes(report.coefficients, scales);
  report.hurwitz = hurwitz_determinants(report.coefficients, scales);
  report.eigenvalue_error_bounds = spectrum.error_bounds;
  report.verdict = spectral_verdict(report.eigenvalues, report.eigenvalue_error_bounds);
  report.hurwitz_verdict = hurwitz_verdict(report.coefficients, scales, report.hurwitz);
  report.hurwitz_resolved = true;
  for (int i = 1; i <= kPolynomialDegree; ++i)
    report.hurwitz_resolved =
        report.hurwitz_resolved && coefficient_sign(report.coefficients(i), scales(i)) != 0;
  for (int k = 0; k < kPolynomialDegree - 1; ++k)
    report.hurwitz_resolved = report.hurwitz_resolved && report.hurwitz.delta[k].sign != 0 &&
                              report.hurwitz.relative_uncertainty[k] < 1.0;
  report.verdicts_agree =
      report.verdict == report.hurwitz_verdict ||
      (!report.hurwitz_resolved && report.hurwitz.all_positive == (report.verdict == Verdict::kStable));
  return report;
}

template <>
const FieldTable<StabilityReport>& field_table<StabilityReport>() {
  using R = const StabilityReport&;
  static const FieldTable<StabilityReport> table = {
      {"spectral_abscissa", "1/s", [](R r) { return field_number(r.spectral_abscissa); }},
      {"b14_determinant_mismatch", "-", [](R r) { return field_number(r.b14_determinant_mismatch); }},
      {"sign_changes", "", [](R r) -> FieldValue { return std::int64_t{r.sign_changes}; }},
      {"hurwitz_positive", "", [](R r) -> FieldValue { return flag(r.hurwitz.positive); }},
      {"verdict", "", [](R r) { return field_enum(r.verdict); }},
      {"hurwitz_verdict", "", [](R r) { return field_enum(r.hurwitz_verdict); }},
      {"hurwitz_resolved", "", [](R r) -> FieldValue { return Flag(r.hurwitz_resolved); }},
      {"verdicts_agree", "", [](R r) -> FieldValue { return Flag(r.verdicts_agree); }},
  };
  return table;
}

std::string unresolved_verdict_cause(const LiftParameters& p) {
  if (!p.damped())
    return "unresolved: undamped modes (gamma1 = gamma2 = gamma3 = 0), eigenvalues on the imaginary axis: "
           "give gamma1..gamma3 or --damping-ratio";
  if (p.gamma1 == 0.0 || p.gamma2 == 0.0 || p.gamma3 == 0.0)
    return "unresolved: a mode within its verified error bound of Re = 0 (some gamma is 0: a mode no damper "
           "reaches): give gamma1..gamma3 or --damping-ratio";
  return "unresolved: an eigenvalue's verified enclosure contains a point of Re = 0 (marginal)";
}

}  // namespace liftdyn
