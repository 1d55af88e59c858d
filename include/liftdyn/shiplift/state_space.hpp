#pragma once
/// \file state_space.hpp
/// The forced form of paper 1's model: X' = A X + B u, y = C X + D u, with named, unit-carrying states
/// (Eq. 15), load inputs u (ground acceleration, a moment on the chamber, the two hoist torques) and
/// response outputs y (chamber pitch, sloshing, rope forces, shaft torque, hoist rotations, the
/// overturning moment of the water). A is state_matrix() bit for bit. Every B column and C row is
/// derived in docs/model.md ("Loads: the forced state-space form") under paper 1's own assumptions.
///
/// The loads enter the second-order form as generalised forces: M q'' + D q' + S q = Q u, so the
/// velocity rows of B are M^-1 Q and its position rows are 0.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {

/// A load on the ship lift (an input of the state-space form).
enum class LoadInput {
  /// Longitudinal ground acceleration u_g [m/s^2] along +x, the chamber axis on which the free surface
  /// stands at x theta: it tilts the water's equilibrium surface to theta = -u_g / g (Eq. 5 forced).
  kGroundAcceleration,
  /// A pitching moment on the chamber [N m] in the sense of alpha (e.g. wind).
  kChamberMoment,
  /// Drive torque on the hoist at lifting point P1 [N m] in the sense of phi1 (drive imbalance).
  kHoistTorque1,
  /// Drive torque on the hoist at lifting point P2 [N m] in the sense of phi2.
  kHoistTorque2,
};

/// A response of the ship lift (an output of the state-space form).
enum class ResponseOutput {
  kChamberPitch,  ///< alpha [rad].
  kSloshing1,     ///< Free-surface angle theta of the (one, Housner) sloshing mode [rad].
  kRopeForce1,    ///< Tension increment of the chamber ropes at P1, K (R phi1 - y1 - a alpha/2) [N].
  kRopeForce2,    ///< Tension increment of the chamber ropes at P2, K (R phi2 - y1 + a alpha/2) [N].
  kCounterweightRopeForce1,  ///< Tension increment of the counterweight ropes at P1, t2 K (R phi1 + y2) [N].
  kCounterweightRopeForce2,  ///< Tension increment of the counterweight ropes at P2, t2 K (R phi2 + y3) [N].
  kShaftTorque,              ///< Torque of the synchronous shaft C (phi1 - phi2) [N m].
  kHoistRotation1,           ///< phi1 [rad].
  kHoistRotation2,           ///< phi2 [rad].
  kChamberHeave,             ///< y1 [m].
  /// Overturning moment of the water on the chamber, Eq. (10): -Js (theta'' + alpha'') + Cs (alpha -
  /// theta) [N m] (the one output with a feedthrough D).
  kSloshingMoment,
};

/// The unit of an input ("m/s^2", "N m").
const char* unit_of(LoadInput input);
/// The unit of an output ("rad", "N", "N m", "m").
const char* unit_of(ResponseOutput output);
/// Name of state i of Eq. (15): "phi1_rate", "phi1", ..., "y3" (a velocity is "<dof>_rate").
std::string state_name(int i);
/// Unit of state i of Eq. (15): "rad/s", "rad", "m/s" or "m".
const char* state_unit(int i);

/// Every input and every output, in table order (the defaults of `liftdyn state-space`).
std::vector<LoadInput> every_load_input();
std::vector<ResponseOutput> every_response_output();

/// (A, B, C, D) of one lift at distance a [m] with the chosen inputs and outputs, in the order given.
struct StateSpaceModel {
  StateMatrix A;
  Eigen::Matrix<double, kNumStates, Eigen::Dynamic> B;
  Eigen::Matrix<double, Eigen::Dynamic, kNumStates> C;
  Eigen::MatrixXd D;
  std::vector<LoadInput> inputs;
  std::vector<ResponseOutput> outputs;
};

/// The generalised force Q (over q = [phi1, phi2, alpha, theta, y1, y2, y3]) of a unit load: the right
/// side of M q'' + D q' + S q = Q u. Ground acceleration: Q_alpha = Js w / g, Q_theta = -(J3 + Js) w / g
/// with w = 10 g h / L^2 (docs/model.md). Throws std::invalid_argument for invalid parameters.
DofVector load_vector(const LiftParameters& p, LoadInput input);

/// The state-space form of `p` at `a` [m]. Throws std::invalid_argument as assemble_second_order()
/// does, or naming the input or output given twice.
StateSpaceModel state_space(const LiftParameters& p, double a, const std::vector<LoadInput>& inputs,
                            const std::vector<ResponseOutput>& outputs,
                            ModelVariant variant = ModelVariant::kEq12);

}  // namespace liftdyn

namespace liftdyn {

/// Names of LoadInput (enum_names.hpp); the input names of `liftdyn state-space`.
template <>
struct EnumNames<LoadInput> {
  static constexpr const char* kWhat = "input";
  static constexpr std::array kEntries{std::pair{LoadInput::kGroundAcceleration, "ground-acceleration"},
                                       std::pair{LoadInput::kChamberMoment, "chamber-moment"},
                                       std::pair{LoadInput::kHoistTorque1, "hoist-torque-1"},
                                       std::pair{LoadInput::kHoistTorque2, "hoist-torque-2"}};
};

/// Names of ResponseOutput (enum_names.hpp); the output names of `liftdyn state-space`.
template <>
struct EnumNames<ResponseOutput> {
  static constexpr const char* kWhat = "output";
  static constexpr std::array kEntries{
      std::pair{ResponseOutput::kChamberPitch, "chamber-pitch"},
      std::pair{ResponseOutput::kSloshing1, "sloshing-1"},
      std::pair{ResponseOutput::kRopeForce1, "rope-force-1"},
      std::pair{ResponseOutput::kRopeForce2, "rope-force-2"},
      std::pair{ResponseOutput::kCounterweightRopeForce1, "counterweight-rope-force-1"},
      std::pair{ResponseOutput::kCounterweightRopeForce2, "counterweight-rope-force-2"},
      std::pair{ResponseOutput::kShaftTorque, "shaft-torque"},
      std::pair{ResponseOutput::kHoistRotation1, "hoist-rotation-1"},
      std::pair{ResponseOutput::kHoistRotation2, "hoist-rotation-2"},
      std::pair{ResponseOutput::kChamberHeave, "chamber-heave"},
      std::pair{ResponseOutput::kSloshingMoment, "sloshing-moment"}};
};

}  // namespace liftdyn
