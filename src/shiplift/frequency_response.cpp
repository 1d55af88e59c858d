#include "liftdyn/shiplift/frequency_response.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {
namespace {

using Complex = std::complex<double>;

/// Bisection steps of hinf_norm(): the iteration converges quadratically (Boyd, Balakrishnan 1990), a
/// few steps in practice; this many only when the imaginary eigenvalues cannot be told apart.
constexpr int kMaxHinfIterations = 40;
/// An eigenvalue of the Hamiltonian counts as imaginary when |Re| <= this times |lambda| (its real part
/// is rounding of a structure-blind eigensolver, relative 1e-12 here, far below this).
constexpr double kImaginaryAxisTolerance = 1e-7;

/// c' (i omega I - A)^-1 b of one pair at many omega through the Hessenberg form A = Q H Q' (Laub, IEEE
/// TAC 26, 1981): (Q' c)' (i omega I - H)^-1 (Q' b), one O(n^2) elimination with partial pivoting per
/// frequency instead of an O(n^3) LU of i omega I - A. Not finite where i omega is an eigenvalue of A.
class HarmonicGain {
 public:
  HarmonicGain(const StateMatrix& A, const StateVector& b, const StateVector& c) {
    const Eigen::HessenbergDecomposition<StateMatrix> hessenberg(A);
    H_ = hessenberg.matrixH();
    const StateMatrix Q = hessenberg.matrixQ();
    b_ = Q.transpose() * b;
    c_ = Q.transpose() * c;
  }

  Complex operator()(double omega) const {
    constexpr int n = kNumStates;
    Eigen::Matrix<Complex, n, n> M = -H_.cast<Complex>();
    M.diagonal().array() += Complex(0.0, omega);
    Eigen::Matrix<Complex, n, 1> y = b_.cast<Complex>();
    for (int k = 0; k + 1 < n; ++k) {  // only the subdiagonal entry is below the diagonal
      if (magnitude(M(k + 1, k)) > magnitude(M(k, k))) {
        for (int j = k; j < n; ++j) std::swap(M(k, j), M(k + 1, j));
        std::swap(y(k), y(k + 1));
      }
      if (M(k + 1, k) == 0.0) continue;
      const Complex l = M(k + 1, k) / M(k, k);
      for (int j = k + 1; j < n; ++j) M(k + 1, j) -= l * M(k, j);
      y(k + 1) -= l * y(k);
    }
    Complex gain = 0.0;
    for (int k = n - 1; k >= 0; --k) {
      Complex sum = y(k);
      for (int j = k + 1; j < n; ++j) sum -= M(k, j) * y(j);
      y(k) = sum / M(k, k);
      gain += c_(k) * y(k);
    }
    return gain;
  }

 private:
  /// |Re| + |Im|: the pivot size of LAPACK's complex eliminations (no square root).
  static double magnitude(const Complex& z) { return std::abs(z.real()) + std::abs(z.imag()); }

  StateMatrix H_;
  StateVector b_, c_;
};

/// The pair as a scaled SISO system: b / |b|, c / |c|, d / (|b| |c|), so the Hamiltonian's blocks are of
/// one size whatever the units (a hoist torque's column of B is ~1e-8, a rope force's row of C ~1e7).
struct ScaledPair {
  StateMatrix A;
  StateVector b, c;
  double d = 0.0;
  double scale = 1.0;  ///< |b| |c|: H = scale * H_scaled.
};

ScaledPair scaled_pair(const StateSpaceModel& m, Eigen::Index output, Eigen::Index input) {
  ScaledPair s;
  s.A = m.A;
  s.b = m.B.col(input);
  s.c = m.C.row(output).transpose();
  const double nb = s.b.norm(), nc = s.c.norm();
  s.scale = (nb > 0.0 ? nb : 1.0) * (nc > 0.0 ? nc : 1.0);
  if (nb > 0.0) s.b /= nb;
  if (nc > 0.0) s.c /= nc;
  s.d = m.D(output, input) / s.scale;
  return s;
}

/// H(i omega) of the model's pair, NaN where it is not finite (a pole on the axis).
Complex pair_gain(const HarmonicGain& gain, double d, double omega) {
  const Complex h = gain(omega) + d;
  if (!std::isfinite(h.real()) || !std::isfinite(h.imag()))
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  return h;
}

/// Frequencies omega > 0 where gamma is a singular value of H(i omega): the imaginary eigenvalues of the
/// Hamiltonian of Bruinsma and Steinbuch (1990), Eq. (6), for the scalar d with r = d^2 - gamma^2 < 0:
/// [[A - b d c' / r, -gamma b b' / r], [gamma c c' / r, -A' + c d b' / r]].
std::vector<double> crossing_frequencies(const ScaledPair& s, double gamma) {
  constexpr int n = kNumStates;
  const double r = s.d * s.d - gamma * gamma;
  Eigen::Matrix<double, 2 * n, 2 * n> H;
  H.topLeftCorner<n, n>() = s.A - (s.d / r) * s.b * s.c.transpose();
  H.topRightCorner<n, n>() = -(gamma / r) * s.b * s.b.transpose();
  H.bottomLeftCorner<n, n>() = (gamma / r) * s.c * s.c.transpose();
  H.bottomRightCorner<n, n>() = -s.A.transpose() + (s.d / r) * s.c * s.b.transpose();
  const Eigen::EigenSolver<Eigen::Matrix<double, 2 * n, 2 * n>> solver(H, false);
  std::vector<double> omegas;
  if (solver.info() != Eigen::Success) return omegas;
  for (const Complex& lambda : solver.eigenvalues()) {
    if (lambda.imag() > 0.0 && std::abs(lambda.real()) <= kImaginaryAxisTolerance * std::abs(lambda))
      omegas.push_back(lambda.imag());
  }
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

/// Golden-section search of the gain on [Im - 5 |Re|, Im + 5 |Re|] around a pole, where the resonance
/// peak of a lightly damped mode lies: its width is ~|Re lambda|, too narrow for the Hamiltonian's
/// near-double imaginary eigenvalues to be told from the axis in double precision, so the bisection
/// starts at the peak and only has to find (or rule out) higher bands elsewhere.
template <class Consider, class Gain>
void refine_near_pole(const Complex& lambda, Consider& consider, const Gain& gain) {
  constexpr double kWidths = 5.0;
  constexpr int kGoldenSteps = 80;  // 0.618^80 ~ 2e-17 of the bracket
  constexpr double kGolden = 0.6180339887498949;
  double lo = std::max(0.0, lambda.imag() - kWidths * std::abs(lambda.real()));
  double hi = lambda.imag() + kWidths * std::abs(lambda.real());
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double g1 = gain(x1), g2 = gain(x2);
  for (int k = 0; k < kGoldenSteps; ++k) {
    if (g1 < g2) {
      lo = x1, x1 = x2, g1 = g2, x2 = lo + kGolden * (hi - lo), g2 = gain(x2);
    } else {
      hi = x2, x2 = x1, g2 = g1, x1 = hi - kGolden * (hi - lo), g1 = gain(x1);
    }
  }
  consider(0.5 * (lo + hi));
}

void require_pair(const StateSpaceModel& m, Eigen::Index output, Eigen::Index input) {
  if (output < 0 || output >= m.C.rows())
    throw std::invalid_argument(
        fmt::format("output index {} is not one of the model's {}", output, m.C.rows()));
  if (input < 0 || input >= m.B.cols())
    throw std::invalid_argument(
        fmt::format("input index {} is not one of the model's {}", input, m.B.cols()));
}

}  // namespace

std::complex<double> transfer_gain(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input,
                                   double omega) {
  require_pair(model, output, input);
  const HarmonicGain gain(model.A, model.B.col(input), model.C.row(output).transpose());
  return pair_gain(gain, model.D(output, input), omega);
}

HinfNorm hinf_norm(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input) {
  require_pair(model, output, input);
  HinfNorm result;
  const StabilityReport stability = analyze_stability(model.A);
  if (stability.verdict != Verdict::kStable) {
    result.status = HinfStatus::kUnstable;
    result.norm = std::numeric_limits<double>::quiet_NaN();
    result.message = fmt::format(
        "the model is not certainly stable (verdict {}, spectral abscissa {:.6g} 1/s): |H(i omega)| has no "
        "finite supremum to report",
        enum_name(stability.verdict), stability.spectral_abscissa);
    return result;
  }
  const ScaledPair s = scaled_pair(model, output, input);
  const HarmonicGain harmonic(s.A, s.b, s.c);
  const auto scaled_gain = [&](double omega) { return std::abs(harmonic(omega) + s.d); };
  // Lower bound from omega = 0, infinity (|d|) and the natural frequency of every pole (Bruinsma and
  // Steinbuch's start), then the bisection on the crossings.
  double best = std::abs(s.d), best_omega = std::numeric_limits<double>::infinity();
  auto consider = [&](double omega) {
    const double g = scaled_gain(omega);
    if (g > best) best = g, best_omega = omega;
  };
  consider(0.0);
  for (const Complex& lambda : stability.eigenvalues) {
    consider(std::abs(lambda));
    if (lambda.imag() > 0.0) refine_near_pole(lambda, consider, scaled_gain);
  }
  if (best == 0.0) {
    result.message = "the input does not reach the output at any frequency tried: norm 0";
    return result;
  }
  // Each step: the crossings at gamma = (1 + 2 tol) best bound the bands where |H| > gamma; their
  // midpoints raise `best` beyond gamma. When no point above gamma is found (no crossings, or only
  // near-axis eigenvalues of a very sharp peak that bracket no higher gain), sup |H| < gamma.
  for (result.iterations = 1; result.iterations <= kMaxHinfIterations; ++result.iterations) {
    const double gamma = (1.0 + 2.0 * kHinfRelativeTolerance) * best;
    const std::vector<double> crossings = crossing_frequencies(s, gamma);
    for (std::size_t k = 0; k + 1 < crossings.size(); ++k) consider(0.5 * (crossings[k] + crossings[k + 1]));
    for (double omega : crossings) consider(omega);
    if (best < gamma) {
      result.norm = best * s.scale;
      result.omega = best_omega;
      result.message = fmt::format("sup |H| within a relative {:g} ({} Hamiltonian eigenproblems)",
                                   2.0 * kHinfRelativeTolerance, result.iterations);
      return result;
    }
  }
  result.status = HinfStatus::kNotConverged;
  result.norm = best * s.scale;
  result.omega = best_omega;
  result.message = fmt::format(
      "the gain still rose beyond the bound after {} Hamiltonian eigenproblems: the norm is at least this",
      kMaxHinfIterations);
  return result;
}

FrequencyResponse frequency_response(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input,
                                     double from, double to, int steps) {
  require_pair(model, output, input);
  if (!std::isfinite(from) || from < 0.0)
    throw std::invalid_argument(fmt::format("from must be finite and >= 0 rad/s, got {}", from));
  if (!std::isfinite(to) || !(to > from))
    throw std::invalid_argument(fmt::format("to must be finite and > from = {} rad/s, got {}", from, to));
  if (steps < 2) throw std::invalid_argument(fmt::format("steps must be >= 2, got {}", steps));
  FrequencyResponse r;
  r.peak_magnitude = -1.0;
  const HarmonicGain gain(model.A, model.B.col(input), model.C.row(output).transpose());
  for (int k = 0; k < steps; ++k) {
    const double omega = k + 1 == steps ? to : from + (to - from) * k / (steps - 1);
    const Complex h = pair_gain(gain, model.D(output, input), omega);
    r.omega.push_back(omega);
    r.magnitude.push_back(std::abs(h));
    r.phase.push_back(std::arg(h));
    if (std::abs(h) > r.peak_magnitude) r.peak_magnitude = std::abs(h), r.peak_omega = omega;
  }
  if (r.peak_magnitude < 0.0) r.peak_magnitude = std::numeric_limits<double>::quiet_NaN();
  r.hinf = hinf_norm(model, output, input);
  return r;
}

}  // namespace liftdyn
