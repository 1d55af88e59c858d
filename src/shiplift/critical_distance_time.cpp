// The time-domain method of critical_distance.hpp (paper 1, Sec. 4).
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"

namespace liftdyn {

void TimeCriticalDistanceOptions::validate() const {
  bisection.validate();
  if (!x0.allFinite()) throw std::invalid_argument("time-domain critical distance: x0 must be finite");
}

CriticalDistance a_cr_time(const LiftParameters& p, const TimeCriticalDistanceOptions& options) {
  p.validate();
  options.validate();
  // The bracket search starts at a0 when it lies in [a_min, a_max] and at the nearer end otherwise
  // (a lift built with a0 = 1001 m is still searched, from a_max down).
  const double a_start = std::clamp(p.a0, options.bisection.a_min, options.bisection.a_max);
  const DivergenceBisection b = bisect_divergence(
      [&](double a) { return state_matrix(p, a, options.variant); }, options.x0, a_start, options.bisection);
  CriticalDistance c;
  c.a_cr = b.a_cr;
  c.evaluations = b.runs;
  c.message = fmt::format("time domain ({} s, growth factor {:g}): {}", options.bisection.rule.t_end,
                          options.bisection.rule.growth_factor, b.message);
  switch (b.status) {
    case BisectionStatus::kFound:
      c.status = CriticalStatus::kFound;
      break;
    case BisectionStatus::kNoDivergence:
      c.status = CriticalStatus::kNoCrossing;
      break;
    case BisectionStatus::kDivergingAtMaximum:
      c.status = CriticalStatus::kUnstableAtMaximum;
      break;
    case BisectionStatus::kFailed:
    case BisectionStatus::kMaxRuns:
      c.status = CriticalStatus::kFailed;
      break;
  }
  return c;
}

}  // namespace liftdyn
