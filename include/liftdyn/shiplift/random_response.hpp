#pragma once
/// \file random_response.hpp
/// The stationary response of the forced model (state_space.hpp) to a random load on one input
/// (ground_spectrum.hpp): the model and the load's filter as one system z' = F z + G w, y = H z + J w,
/// z = [X; filter states], whose stationary covariance P solves the Lyapunov equation
/// F P + P F' + G W G' = 0 (W = 2 pi S0; numerics/white_noise_lti.hpp), so rms y = sqrt(H P H') exactly,
/// with no frequency grid. The rate y' = H F z + H G w has rms sqrt(H F P F' H') when H G = 0, which
/// gives the mean rate of zero up-crossings nu0 = sigma_y' / (2 pi sigma_y) (Rice) and, over a duration
/// T, the expected largest |y| by Davenport's peak factor (Davenport 1964, with the 2 nu0 T crossings of
/// either sign of Der Kiureghian 1980): E[max |y|] = sigma_y (sqrt(2 ln N) + gamma_E / sqrt(2 ln N)),
/// N = 2 nu0 T, gamma_E = 0.5772 (docs/model.md, "Random response").

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/ground_spectrum.hpp"
#include "liftdyn/shiplift/state_space.hpp"

namespace liftdyn {

/// Why an output's statistics are or are not numbers.
enum class RandomResponseStatus {
  kOk,                ///< rms and (with a duration) the peak.
  kUnstable,          ///< The model is not certainly stable: no stationary response (exit 3).
  kInfiniteVariance,  ///< White noise reaches the output through D: its variance is infinite.
  kNoRate,    ///< rms only: white noise reaches y' (H G != 0) or rms = 0, so nu0 and the peak are undefined.
  kTooShort,  ///< rms and rate, no peak: N = 2 nu0 T <= 1, Davenport's factor does not apply.
};

/// The statistics of one output.
struct OutputStatistics {
  RandomResponseStatus status = RandomResponseStatus::kOk;
  std::optional<double> rms;              ///< sigma_y [the output's unit].
  std::optional<double> rms_rate;         ///< sigma_y' [the output's unit / s].
  std::optional<double> upcrossing_rate;  ///< nu0 = sigma_y' / (2 pi sigma_y) [1/s].
  std::optional<double> peak_factor;      ///< Davenport's factor [-] (with a duration).
  std::optional<double> expected_peak;    ///< E[max |y|] over the duration [the output's unit].
  std::string message;
};

/// The response of every output of the model.
struct RandomResponse {
  RandomResponseStatus status = RandomResponseStatus::kOk;  ///< kUnstable or kOk.
  std::vector<OutputStatistics> outputs;                    ///< One per output of the model.
  std::string message;
};

/// Euler's constant gamma_E of Davenport's factor.
inline constexpr double kEulerGamma = 0.57721566490153286;

/// Davenport's peak factor sqrt(2 ln N) + gamma_E / sqrt(2 ln N) for N > 1 expected crossings [-].
double davenport_peak_factor(double crossings);

/// The stationary statistics of `model` under `spectrum` on its input column `input`; `duration` [s]
/// (> 0) adds the expected peaks. Throws std::invalid_argument for an invalid spectrum or duration and
/// an input index outside the model's; an unstable model is a status, never a number.
RandomResponse random_response(const StateSpaceModel& model, Eigen::Index input,
                               const GroundSpectrum& spectrum, std::optional<double> duration = std::nullopt);

}  // namespace liftdyn

namespace liftdyn {

/// Names of RandomResponseStatus (enum_names.hpp).
template <>
struct EnumNames<RandomResponseStatus> {
  static constexpr const char* kWhat = "random-response status";
  static constexpr std::array kEntries{
      std::pair{RandomResponseStatus::kOk, "ok"}, std::pair{RandomResponseStatus::kUnstable, "unstable"},
      std::pair{RandomResponseStatus::kInfiniteVariance, "infinite-variance"},
      std::pair{RandomResponseStatus::kNoRate, "no-rate"},
      std::pair{RandomResponseStatus::kTooShort, "too-short"}};
};

}  // namespace liftdyn
