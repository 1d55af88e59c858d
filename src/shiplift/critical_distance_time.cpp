// The time-domain method of critical_distance.hpp (paper 1, Sec. 4).
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/stability.hpp"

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
  if (c.status == CriticalStatus::kFound) {
    // A mode that grows too slowly, or starts too small, to pass the factor within t_end is invisible
    // to the rule: say so when the spectrum is (certainly) unstable at the a_cr found.
    const BoundedSpectrum spectrum = bounded_spectrum(state_matrix(p, c.a_cr, options.variant));
    if (spectral_verdict(spectrum.eigenvalues, spectrum.error_bounds) == Verdict::kUnstable) {
      const DivergenceRule& rule = options.bisection.rule;
      const double sigma = spectral_abscissa(spectrum.eigenvalues);
      c.message += fmt::format(
          "; the spectrum is unstable at this a (max Re lambda = {:.3g} 1/s, e-folding time {:.3g} s), a "
          "divergence the rule (growth factor {:g} within {:g} s from x0) does not see: the eigenvalue "
          "criterion is the reference",
          sigma, 1.0 / sigma, rule.growth_factor, rule.t_end);
    }
  }
  return c;
}

}  // namespace liftdyn
