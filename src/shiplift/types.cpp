#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

const char* dof_name(Dof dof) {
  switch (dof) {
    case Dof::kPhi1:
      return "phi1";
    case Dof::kPhi2:
      return "phi2";
    case Dof::kAlpha:
      return "alpha";
    case Dof::kTheta:
      return "theta";
    case Dof::kY1:
      return "y1";
    case Dof::kY2:
      return "y2";
    case Dof::kY3:
      return "y3";
  }
  return "?";
}

}  // namespace liftdyn
