#include "liftdyn/shiplift/forced_response.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace liftdyn {
namespace {

/// Steps whose lengths differ by at most this relative amount share one exponential.
constexpr double kSameStepTolerance = 1e-9;

/// The exact first-order-hold step of length h: x(t + h) = phi x + gamma0 u_k + gamma1 (u_{k+1} - u_k),
/// with phi = exp(A h), gamma0 = int_0^h exp(A s) ds b, gamma1 = int_0^h exp(A (h - s)) (s / h) ds b:
/// the blocks (0, 0), (0, n) and (0, n + 1) of exp(M), M = [[A h, b h, 0], [0, 0, 1], [0, 0, 0]] (the
/// augmented state [x, u, u' h] over the step; Van Loan, IEEE TAC 23, 1978).
struct HoldStep {
  double h = 0.0;
  Eigen::MatrixXd phi;
  Eigen::VectorXd gamma0, gamma1;
};

HoldStep hold_step(const StateMatrix& A, const StateVector& b, double h) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2, n + 2);
  M.topLeftCorner(n, n) = A * h;
  M.block(0, n, n, 1) = b * h;
  M(n, n + 1) = 1.0;
  const Eigen::MatrixXd E = M.exp();
  return {h, E.topLeftCorner(n, n), E.block(0, n, n, 1), E.block(0, n + 1, n, 1)};
}

double median_step(const std::vector<double>& t) {
  std::vector<double> steps(t.size() - 1);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) steps[k] = t[k + 1] - t[k];
  const auto middle = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
  std::nth_element(steps.begin(), middle, steps.end());
  return *middle;
}

}  // namespace

std::optional<RecordProblem> record_problem(const LoadRecord& record) {
  const std::vector<double>& t = record.t;
  if (t.size() != record.value.size())
    return RecordProblem{0, fmt::format("t and value must have one entry per sample, got {} and {}", t.size(),
                                        record.value.size())};
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k])) return RecordProblem{k, fmt::format("t must be finite, got {}", t[k])};
    if (!std::isfinite(record.value[k]))
      return RecordProblem{k, fmt::format("value must be finite, got {}", record.value[k])};
    if (k > 0 && !(t[k] > t[k - 1]))
      return RecordProblem{k, fmt::format("t must increase, got {} after {}", t[k], t[k - 1])};
  }
  if (t.size() < kMinRecordSamples)
    return RecordProblem{
        t.size(), fmt::format("need at least {} samples (one step), got {}", kMinRecordSamples, t.size())};
  const double median = median_step(t);
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double step = t[k] - t[k - 1];
    if (step > kMaxRecordStepRatio * median)
      return RecordProblem{
          k, fmt::format("gap: the step {} s from t = {} s is more than {} times the median step {} s "
                         "(missing samples? resample the record)",
                         step, t[k - 1], kMaxRecordStepRatio, median)};
  }
  return std::nullopt;
}

ForcedResponse forced_response(const StateSpaceModel& model, Eigen::Index input, const LoadRecord& record) {
  if (input < 0 || input >= model.B.cols())
    throw std::invalid_argument(
        fmt::format("input index {} is not one of the model's {}", input, model.B.cols()));
  if (const auto problem = record_problem(record))
    throw std::invalid_argument(fmt::format("record sample {}: {}", problem->index, problem->message));
  const std::vector<double>& t = record.t;
  const std::vector<double>& u = record.value;
  const Eigen::Index outputs = model.C.rows();
  const StateVector b = model.B.col(input);
  const Eigen::VectorXd d = model.D.col(input);

  ForcedResponse r;
  r.y.resize(static_cast<Eigen::Index>(t.size()), outputs);
  r.peaks.assign(static_cast<std::size_t>(outputs), OutputPeak{0.0, 0.0, t.front()});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNumStates), next(kNumStates);
  Eigen::VectorXd y(outputs);
  HoldStep step;
  std::size_t reached = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k > 0) {
      const double h = t[k] - t[k - 1];
      if (!(std::abs(h - step.h) <= kSameStepTolerance * h)) step = hold_step(model.A, b, h);
      next.noalias() = step.phi * x;
      next += step.gamma0 * u[k - 1] + step.gamma1 * (u[k] - u[k - 1]);
      if (!next.allFinite()) {
        r.summary.status = numerics::IntegrationStatus::kOverflow;
        r.summary.message = fmt::format("the state overflows the range of double after t = {} s", t[k - 1]);
        break;
      }
      x.swap(next);
      ++r.summary.steps;
    }
    y.noalias() = model.C * x;
    y += d * u[k];
    if (!y.allFinite()) {
      r.summary.status = numerics::IntegrationStatus::kOverflow;
      r.summary.message = fmt::format("the outputs overflow the range of double at t = {} s", t[k]);
      break;
    }
    r.y.row(static_cast<Eigen::Index>(k)) = y.transpose();
    for (Eigen::Index j = 0; j < outputs; ++j) {
      OutputPeak& peak = r.peaks[static_cast<std::size_t>(j)];
      if (std::abs(y(j)) > peak.peak) peak = {std::abs(y(j)), y(j), t[k]};
    }
    reached = k + 1;
  }
  r.t.assign(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(reached));
  r.y.conservativeResize(static_cast<Eigen::Index>(reached), outputs);
  r.summary.t_final = r.t.back();
  if (r.summary.status == numerics::IntegrationStatus::kSuccess)
    r.summary.message = fmt::format("reached t = {} s in {} exact first-order-hold steps", r.summary.t_final,
                                    r.summary.steps);
  return r;
}

}  // namespace liftdyn
