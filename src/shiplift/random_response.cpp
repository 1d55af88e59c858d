#include "liftdyn/shiplift/random_response.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "internal/argument_checks.hpp"
#include "liftdyn/constants.hpp"
#include "liftdyn/numerics/white_noise_lti.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

double davenport_peak_factor(double crossings) {
  if (!(crossings > 1.0))
    throw std::invalid_argument(fmt::format("crossings must be > 1, got {}", crossings));
  const double s = std::sqrt(2.0 * std::log(crossings));
  return s + kEulerGamma / s;
}

RandomResponse random_response(const StateSpaceModel& model, Eigen::Index input,
                               const GroundSpectrum& spectrum, std::optional<double> duration) {
  if (input < 0 || input >= model.B.cols())
    throw std::invalid_argument(
        fmt::format("input index {} is not one of the model's {}", input, model.B.cols()));
  if (duration) detail::require_positive("duration", *duration);
  const SpectrumFilter filter = spectrum_filter(spectrum);
  const Eigen::Index outputs = model.C.rows();
  RandomResponse r;
  r.outputs.resize(static_cast<std::size_t>(outputs));
  const Verdict verdict = spectral_verdict(model.A);
  if (verdict != Verdict::kStable) {
    r.status = RandomResponseStatus::kUnstable;
    r.message = fmt::format("the model is {} (not certainly stable): it has no stationary response",
                            enum_name(verdict));
    for (OutputStatistics& o : r.outputs)
      o = {RandomResponseStatus::kUnstable, {}, {}, {}, {}, {}, r.message};
    return r;
  }
  // z = [X; zf]: X' = A X + b (H zf + J w), zf' = Ff zf + Gf w; y = C X + d (H zf + J w).
  const Eigen::Index n = kNumStates, m = filter.F.rows();
  const StateVector b = model.B.col(input);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n + m, n + m);
  F.topLeftCorner(n, n) = model.A;
  F.topRightCorner(n, m) = b * filter.H;
  F.bottomRightCorner(m, m) = filter.F;
  Eigen::VectorXd G(n + m);
  G << b * filter.J, filter.G;
  const Eigen::MatrixXd P = numerics::solve_lyapunov(F, filter.intensity * G * G.transpose());
  for (Eigen::Index k = 0; k < outputs; ++k) {
    OutputStatistics& o = r.outputs[static_cast<std::size_t>(k)];
    const double d = model.D(k, input);
    Eigen::RowVectorXd H(n + m);
    H << model.C.row(k), d * filter.H;
    if (d * filter.J != 0.0 && spectrum.S0 > 0.0) {
      o.status = RandomResponseStatus::kInfiniteVariance;
      o.message = "white noise reaches this output through D: its variance is infinite";
      continue;
    }
    o.rms = std::sqrt(std::max(0.0, (H * P * H.transpose())(0)));
    const double rate_feedthrough = H.dot(G);
    if (rate_feedthrough != 0.0 && spectrum.S0 > 0.0) {
      o.status = RandomResponseStatus::kNoRate;
      o.message = "white noise reaches the rate of this output: no crossing rate, no peak";
      continue;
    }
    const Eigen::RowVectorXd HF = H * F;
    o.rms_rate = std::sqrt(std::max(0.0, (HF * P * HF.transpose())(0)));
    if (!(*o.rms > 0.0)) {
      o.status = RandomResponseStatus::kNoRate;
      o.message = "the output does not respond (rms 0): no crossings, no peak";
      continue;
    }
    o.upcrossing_rate = *o.rms_rate / (2.0 * kPi * *o.rms);
    if (!duration) {
      o.message = "rms and crossing rate (give a duration for the expected peak)";
      continue;
    }
    const double crossings = 2.0 * *o.upcrossing_rate * *duration;
    if (!(crossings > 1.0)) {
      o.status = RandomResponseStatus::kTooShort;
      o.message = fmt::format("2 nu0 T = {:.4g} <= 1 crossing: Davenport's factor does not apply", crossings);
      continue;
    }
    o.peak_factor = davenport_peak_factor(crossings);
    o.expected_peak = *o.peak_factor * *o.rms;
    o.message = fmt::format("Davenport's factor over {:.4g} crossings of either sign", crossings);
  }
  r.message = fmt::format("stationary covariance of {} states (lift and {} filter) by Bartels-Stewart", n + m,
                          enum_name(spectrum.kind));
  return r;
}

}  // namespace liftdyn
