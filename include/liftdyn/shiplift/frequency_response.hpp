#pragma once
/// \file frequency_response.hpp
/// The frequency response H(i omega) = C (i omega I - A)^-1 B + D of one input-output pair of the forced
/// model (state_space.hpp) over a grid, its peak on the grid, and the H-infinity norm sup |H(i omega)|
/// by the Hamiltonian bisection of Boyd, Balakrishnan (1990) and Bruinsma, Steinbuch (1990), the
/// algorithm of MATLAB's norm(sys, inf) and SLICOT's AB13DD (docs/model.md, "Loads").

#include <complex>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/state_space.hpp"

namespace liftdyn {

/// H(i omega) of output row `output` and input column `input` of `model`, omega [rad/s]: the unit of the
/// output over the unit of the input. Not finite when i omega is an eigenvalue of A.
std::complex<double> transfer_gain(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input,
                                   double omega);

/// Why an H-infinity norm is or is not a number.
enum class HinfStatus {
  kOk,            ///< The norm, to the relative tolerance of hinf_norm().
  kUnstable,      ///< A has an eigenvalue with Re >= 0 (or not certainly < 0): the norm is not finite.
  kNotConverged,  ///< The bisection did not settle within its iterations: `norm` is a lower bound.
};

/// The H-infinity norm of one input-output pair.
struct HinfNorm {
  HinfStatus status = HinfStatus::kOk;
  double norm = 0.0;   ///< sup over omega of |H(i omega)| (a lower bound unless kOk); NaN when unstable.
  double omega = 0.0;  ///< Where it is reached [rad/s].
  int iterations = 0;  ///< Hamiltonian eigenvalue problems solved.
  std::string message;
};

/// Relative tolerance of hinf_norm(): the true norm lies in [norm, (1 + 2 tol) norm].
inline constexpr double kHinfRelativeTolerance = 1e-9;

/// The H-infinity norm of output `output` over input `input`. Never throws for a valid model.
HinfNorm hinf_norm(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input);

/// The response on the grid omega_k = from + k (to - from) / (steps - 1), k = 0..steps-1.
struct FrequencyResponse {
  std::vector<double> omega;      ///< [rad/s].
  std::vector<double> magnitude;  ///< |H| [output unit / input unit]; NaN where i omega is a pole.
  std::vector<double> phase;      ///< arg H in (-pi, pi] [rad].
  double peak_omega = 0.0;        ///< The grid point of the largest magnitude [rad/s].
  double peak_magnitude = 0.0;
  HinfNorm hinf;  ///< The norm over every frequency, not only the grid's.
};

/// The response of one pair over a grid. Throws std::invalid_argument naming the bad argument: from >= 0
/// and finite, to > from and finite, steps >= 2, output and input within the model's.
FrequencyResponse frequency_response(const StateSpaceModel& model, Eigen::Index output, Eigen::Index input,
                                     double from, double to, int steps);

}  // namespace liftdyn

namespace liftdyn {

/// Names of HinfStatus (enum_names.hpp).
template <>
struct EnumNames<HinfStatus> {
  static constexpr const char* kWhat = "H-infinity status";
  static constexpr std::array kEntries{std::pair{HinfStatus::kOk, "ok"},
                                       std::pair{HinfStatus::kUnstable, "unstable"},
                                       std::pair{HinfStatus::kNotConverged, "not-converged"}};
};

}  // namespace liftdyn
