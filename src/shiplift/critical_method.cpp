// The dispatch by method of critical_distance.hpp.
#include <stdexcept>

#include "liftdyn/shiplift/critical_distance.hpp"

namespace liftdyn {

CriticalDistance critical_distance(const LiftParameters& p, CriticalMethod method,
                                   const CriticalDistanceOptions& matrix,
                                   const TimeCriticalDistanceOptions& time) {
  switch (method) {
    case CriticalMethod::kEq18:
      return a_cr_eq18_result(p);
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
