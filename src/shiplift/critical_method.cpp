// Eq. (18) as a critical distance, and the dispatch by method of critical_distance.hpp.
#include <fmt/format.h>

#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"

namespace liftdyn {

CriticalDistance a_cr_eq18_distance(const LiftParameters& p) {
  p.validate();
  CriticalDistance c;
  const std::optional<double> a = a_cr_eq18(p);
  c.status = a ? CriticalStatus::kFound : CriticalStatus::kFailed;
  c.a_cr = a.value_or(0.0);
  c.message = a ? fmt::format("Eq. (18) as printed: a_cr = {:.6f} m", *a) : "Eq. (18) has no real value";
  return c;
}

CriticalDistance critical_distance(const LiftParameters& p, CriticalMethod method,
                                   const CriticalDistanceOptions& matrix,
                                   const TimeCriticalDistanceOptions& time) {
  switch (method) {
    case CriticalMethod::kEq18:
      return a_cr_eq18_distance(p);
    case CriticalMethod::kStatic:
      return a_cr_static(p, matrix);
    case CriticalMethod::kEigen:
      return a_cr_eigen(p, matrix);
    case CriticalMethod::kTime:
      return a_cr_time(p, time);
  }
  throw std::invalid_argument("critical-distance method out of range");
}

CriticalDistance critical_distance(const LiftParameters& p, CriticalMethod method) {
  const CriticalDistanceOptions matrix;
  TimeCriticalDistanceOptions time;
  return critical_distance(p, method, matrix, time);
}

}  // namespace liftdyn
