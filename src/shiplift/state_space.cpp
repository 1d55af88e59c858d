#include "liftdyn/shiplift/state_space.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace liftdyn {
namespace {

constexpr int dof(Dof d) { return static_cast<int>(d); }

/// The row over q whose product with q is the output (every output but the sloshing moment is a
/// function of the positions alone). Stretches as in Eq. (11.1); appendix-a lets the counterweight
/// ropes stretch by -/+ a alpha / 2 too (model.hpp).
DofVector position_row(const LiftParameters& p, double a, ResponseOutput output, ModelVariant variant) {
  const double cw_pitch = variant == ModelVariant::kAppendixA ? 1.0 : 0.0;
  DofVector row = DofVector::Zero();
  switch (output) {
    case ResponseOutput::kChamberPitch:
      row(dof(Dof::kAlpha)) = 1.0;
      break;
    case ResponseOutput::kSloshing1:
      row(dof(Dof::kTheta)) = 1.0;
      break;
    case ResponseOutput::kRopeForce1:
      row(dof(Dof::kPhi1)) = p.K * p.R;
      row(dof(Dof::kY1)) = -p.K;
      row(dof(Dof::kAlpha)) = -0.5 * a * p.K;
      break;
    case ResponseOutput::kRopeForce2:
      row(dof(Dof::kPhi2)) = p.K * p.R;
      row(dof(Dof::kY1)) = -p.K;
      row(dof(Dof::kAlpha)) = 0.5 * a * p.K;
      break;
    case ResponseOutput::kCounterweightRopeForce1:
      row(dof(Dof::kPhi1)) = p.t2 * p.K * p.R;
      row(dof(Dof::kY2)) = p.t2 * p.K;
      row(dof(Dof::kAlpha)) = -0.5 * a * p.t2 * p.K * cw_pitch;
      break;
    case ResponseOutput::kCounterweightRopeForce2:
      row(dof(Dof::kPhi2)) = p.t2 * p.K * p.R;
      row(dof(Dof::kY3)) = p.t2 * p.K;
      row(dof(Dof::kAlpha)) = 0.5 * a * p.t2 * p.K * cw_pitch;
      break;
    case ResponseOutput::kShaftTorque:
      row(dof(Dof::kPhi1)) = p.C;
      row(dof(Dof::kPhi2)) = -p.C;
      break;
    case ResponseOutput::kHoistRotation1:
      row(dof(Dof::kPhi1)) = 1.0;
      break;
    case ResponseOutput::kHoistRotation2:
      row(dof(Dof::kPhi2)) = 1.0;
      break;
    case ResponseOutput::kChamberHeave:
      row(dof(Dof::kY1)) = 1.0;
      break;
    case ResponseOutput::kSloshingMoment:  // the hydrostatic part Cs (alpha - theta) of Eq. (10)
      row(dof(Dof::kAlpha)) = p.Cs;
      row(dof(Dof::kTheta)) = -p.Cs;
      break;
  }
  return row;
}

template <class E>
void require_distinct(const std::vector<E>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::invalid_argument(std::string(EnumNames<E>::kWhat) + " '" + enum_name(names[i]) +
                                  "' is given twice");
    }
  }
}

}  // namespace

const char* unit_of(LoadInput input) { return input == LoadInput::kGroundAcceleration ? "m/s^2" : "N m"; }

const char* unit_of(ResponseOutput output) {
  switch (output) {
    case ResponseOutput::kRopeForce1:
    case ResponseOutput::kRopeForce2:
    case ResponseOutput::kCounterweightRopeForce1:
    case ResponseOutput::kCounterweightRopeForce2:
      return "N";
    case ResponseOutput::kShaftTorque:
    case ResponseOutput::kSloshingMoment:
      return "N m";
    case ResponseOutput::kChamberHeave:
      return "m";
    default:
      return "rad";
  }
}

std::string state_name(int i) {
  const std::string name = enum_name(static_cast<Dof>(i / 2));
  return i % 2 == 0 ? name + "_rate" : name;
}

const char* state_unit(int i) {
  const bool linear = static_cast<Dof>(i / 2) >= Dof::kY1;
  if (i % 2 == 0) return linear ? "m/s" : "rad/s";
  return linear ? "m" : "rad";
}

std::vector<LoadInput> every_load_input() {
  std::vector<LoadInput> all;
  for (const auto& entry : EnumNames<LoadInput>::kEntries) all.push_back(entry.first);
  return all;
}

std::vector<ResponseOutput> every_response_output() {
  std::vector<ResponseOutput> all;
  for (const auto& entry : EnumNames<ResponseOutput>::kEntries) all.push_back(entry.first);
  return all;
}

DofVector load_vector(const LiftParameters& p, LoadInput input) {
  p.validate();
  DofVector Q = DofVector::Zero();
  switch (input) {
    case LoadInput::kGroundAcceleration: {
      // Eq. (5) with the body force of the accelerated frame: theta'' + w (theta + u_g / g) - alpha'' = 0.
      // The chamber row (Eq. 10 with theta'' eliminated) gains Js w / g, the sloshing row (the chamber
      // row rewritten with Eq. 5, as Eq. 12.4) that minus Jc w / g.
      const double w_over_g = 10.0 * p.h / (p.L * p.L);
      Q(dof(Dof::kAlpha)) = p.Js * w_over_g;
      Q(dof(Dof::kTheta)) = -(p.J3 + p.Js) * w_over_g;
      break;
    }
    case LoadInput::kChamberMoment:  // the chamber row, and the sloshing row that repeats it (Eq. 12.4)
      Q(dof(Dof::kAlpha)) = 1.0;
      Q(dof(Dof::kTheta)) = 1.0;
      break;
    case LoadInput::kHoistTorque1:
      Q(dof(Dof::kPhi1)) = 1.0;
      break;
    case LoadInput::kHoistTorque2:
      Q(dof(Dof::kPhi2)) = 1.0;
      break;
  }
  return Q;
}

StateSpaceModel state_space(const LiftParameters& p, double a, const std::vector<LoadInput>& inputs,
                            const std::vector<ResponseOutput>& outputs, ModelVariant variant) {
  require_distinct(inputs);
  require_distinct(outputs);
  const SecondOrderSystem system = assemble_second_order(p, a, variant);
  StateSpaceModel model;
  model.inputs = inputs;
  model.outputs = outputs;
  model.A = state_matrix(system);
  const auto n_in = static_cast<Eigen::Index>(inputs.size());
  const auto n_out = static_cast<Eigen::Index>(outputs.size());
  model.B.setZero(kNumStates, n_in);
  for (Eigen::Index j = 0; j < n_in; ++j) {
    const DofVector Q = load_vector(p, inputs[static_cast<std::size_t>(j)]);
    for (int i = 0; i < kNumDof; ++i) model.B(2 * i, j) = Q(i) / system.M(i, i);
  }
  model.C.setZero(n_out, kNumStates);
  model.D.setZero(n_out, n_in);
  const int alpha_rate = velocity_index(Dof::kAlpha), theta_rate = velocity_index(Dof::kTheta);
  for (Eigen::Index k = 0; k < n_out; ++k) {
    const ResponseOutput output = outputs[static_cast<std::size_t>(k)];
    const DofVector row = position_row(p, a, output, variant);
    for (int i = 0; i < kNumDof; ++i) model.C(k, 2 * i + 1) = row(i);
    if (output == ResponseOutput::kSloshingMoment) {
      // The hydrodynamic part -Js (theta'' + alpha'') of Eq. (10), the accelerations from X' = A X + B u.
      model.C.row(k) -= p.Js * (model.A.row(theta_rate) + model.A.row(alpha_rate));
      model.D.row(k) = -p.Js * (model.B.row(theta_rate) + model.B.row(alpha_rate));
    }
  }
  return model;
}

}  // namespace liftdyn
