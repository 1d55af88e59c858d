#pragma once
/// \file forced_response.hpp
/// The response y(t) of the forced model X' = A X + B u, y = C X + D u (state_space.hpp) to one sampled
/// load u(t_k), from rest at the first sample, with u linear between samples (first-order hold). Each
/// step is exact: the matrix exponential of the augmented block [[A, b, 0], [0, 0, 1], [0, 0, 0]] h
/// propagates (x, u, u') over the step with u' = (u_{k+1} - u_k) / h constant, so the only error is
/// rounding (docs/model.md, "Forced response").

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/shiplift/state_space.hpp"

namespace liftdyn {

/// A sampled load: u(t_k) = value[k] [the input's unit] at t_k = t[k] [s].
struct LoadRecord {
  std::vector<double> t;
  std::vector<double> value;
};

/// Fewest samples of a record (one step).
inline constexpr std::size_t kMinRecordSamples = 2;
/// A step longer than this many times the median step is a gap (missing samples) and refused: a
/// first-order hold across it would invent a straight line where the record says nothing. Steps may
/// otherwise vary freely.
inline constexpr double kMaxRecordStepRatio = 10.0;

/// What is wrong with a record: the index of the offending sample (0-based) and the reason.
struct RecordProblem {
  std::size_t index = 0;
  std::string message;
};

/// The first problem of `record`, or none: t and value of equal length, at least kMinRecordSamples
/// samples, every t and value finite, t strictly increasing, no step above kMaxRecordStepRatio times
/// the median step. The message names the field and the values, e.g. "t must increase, got 0.5 after
/// 0.5".
std::optional<RecordProblem> record_problem(const LoadRecord& record);

/// The peak of one output over the record: the largest |y| and the first sample where it occurs.
struct OutputPeak {
  double peak = 0.0;   ///< max_k |y(t_k)| [the output's unit].
  double value = 0.0;  ///< y at that sample (the peak with its sign).
  double time = 0.0;   ///< t_k of that sample [s].
};

/// The response at the record's samples.
struct ForcedResponse {
  std::vector<double> t;  ///< The record's sample times [s].
  /// y(t_k): one row per sample, one column per output of the model (their units).
  Eigen::MatrixXd y;
  std::vector<OutputPeak> peaks;  ///< One per output, over the samples reached.
  /// kSuccess, or kOverflow when the state left the range of double (a diverging model over a long
  /// record): then t and y hold the samples up to the last finite state, t_final is its time.
  numerics::IntegrationSummary summary;
};

/// The response of `model` to the record on its input column `input`, from X(t_0) = 0. Steps of equal
/// length (to a relative 1e-9, the rounding of printed times) share one exponential. Throws
/// std::invalid_argument with "record sample k: ..." for a record_problem() and for an input index
/// outside the model's.
ForcedResponse forced_response(const StateSpaceModel& model, Eigen::Index input, const LoadRecord& record);

}  // namespace liftdyn
