#pragma once
/// \file lift_parameters.hpp
/// Physical parameters of one fully balanced hoist vertical ship lift (paper 1, Sec. 2), SI units.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "liftdyn/field_table.hpp"

namespace liftdyn {

/// The range of a numeric field of LiftParameters: finite and > 0, or finite and >= 0 (t1, t2, gamma1..3).
enum class ParameterRange { kPositive, kNonNegative };

/// The requirement of `range` that `value` breaks, as ParameterProblem::requirement ("finite", "> 0",
/// ">= 0"), or nullptr when `value` is in range: the one range check of LiftParameters::first_problem()
/// and of the designs-as-columns of design_batch.hpp.
inline const char* range_violation(ParameterRange range, double value) {
  if (!std::isfinite(value)) return "finite";
  if (range == ParameterRange::kPositive) return value > 0.0 ? nullptr : "> 0";
  return value >= 0.0 ? nullptr : ">= 0";
}

/// The first field of a LiftParameters that is out of its range.
struct ParameterProblem {
  std::string field;        ///< Field name as in the lifts file ("K", "gamma2", ...).
  std::string requirement;  ///< "finite", "> 0" or ">= 0".
  double value = 0.0;       ///< The offending value.
  /// "K must be > 0, got -3e+07".
  std::string describe() const;
};

/// Inputs of paper 1's 7-DOF model. Constant data only: the model matrices are computed from it.
/// The distance of the lifting points `a` is the design variable and is passed separately to the
/// analyses; `a0` is the as-built value.
struct LiftParameters {
  std::string name;     ///< Identifier, no spaces (e.g. "GouPitan2").
  double a0 = 0.0;      ///< As-built distance of the lifting points a0 [m], > 0. Table 1.
  double L = 0.0;       ///< Chamber length L [m], > 0. Eqs. (2), (8), (9).
  double h = 0.0;       ///< Water depth h [m], > 0. Eq. (5).
  double m1 = 0.0;      ///< Mass of chamber and water m1 [kg], > 0. Eq. (11.1).
  double m2 = 0.0;      ///< Mass of one gravity-counterweight group m2 [kg], > 0. Eq. (11.1).
  double J1 = 0.0;      ///< Inertia of a hoist and its torque counterweights J1 [kg m^2], > 0.
  double J2 = 0.0;      ///< Inertia of the pulleys J2 [kg m^2], > 0.
  double J3 = 0.0;      ///< Pitch inertia of chamber and water J3 [kg m^2], > 0.
  double Js = 0.0;      ///< Hydrodynamic inertia of the sloshing water Js [kg m^2], > 0. Eq. (8).
  double Cs = 0.0;      ///< Hydrostatic overturning coefficient Cs [N m/rad], > 0. Eq. (9).
  double K = 0.0;       ///< Chamber wire-rope stiffness K [N/m], > 0. Eq. (11.1).
  double C = 0.0;       ///< Synchronous-shaft torsional stiffness C [N m/rad], > 0. Eq. (11.1).
  double R = 0.0;       ///< Hoist and pulley radius R [m], > 0. Eq. (11.1).
  double t1 = 0.0;      ///< Motor-drive-shaft to synchronous-shaft stiffness ratio t1 [-], >= 0.
  double t2 = 0.0;      ///< Counterweight-rope to chamber-rope stiffness ratio t2 [-], >= 0.
  double gamma1 = 0.0;  ///< Torsional damping of hoists and pulleys gamma1 [N m s/rad], >= 0. Eq. (12.1).
  double gamma2 = 0.0;  ///< Pitch damping of the chamber gamma2 [N m s/rad], >= 0. Eq. (12.3).
  double gamma3 = 0.0;  ///< Vertical damping of chamber and counterweights gamma3 [N s/m], >= 0. Eq. (12.5).

  std::optional<double> H;  ///< Lifting height H [m], > 0 where given. Eq. (32).
  std::optional<double> B;  ///< Chamber width B [m], > 0 where given. Eqs. (8), (9).
  std::optional<double> d;  ///< Rope diameter d [m], > 0 where given. Eq. (32).
  std::optional<double> N;  ///< Number of chamber ropes N [-], > 0 where given. Eq. (32).
  std::optional<double> E;  ///< Rope elastic modulus E [Pa], > 0 where given. Eq. (32).

  /// Throws std::invalid_argument("lift <name>: K must be > 0, got -3e+07") for the first
  /// field that is not finite or out of its range.
  void validate() const;
  /// The first field validate() would reject, or nothing when every field is in range.
  std::optional<ParameterProblem> first_problem() const;

  /// True when some gamma is non-zero (the JSON outputs' "damped"); false for gamma1 = gamma2 = gamma3 = 0.
  bool damped() const { return gamma1 != 0.0 || gamma2 != 0.0 || gamma3 != 0.0; }
  /// A copy with gamma1 = gamma2 = gamma3 = 0 (the undamped model of paper 1, Sec. 4).
  LiftParameters undamped() const;

  /// Torsional stiffness seen by one hoist k_phi = K R^2 (1 + t2) + (1 + t1) C [N m/rad]: the
  /// diagonal of Eqs. (12.1)-(12.2), the bracket of Eqs. (19.1)-(19.2).
  double hoist_stiffness() const;

  /// Sloshing stiffness ratio omega_s^2 = 10 g h / L^2 [1/s^2] of Eq. (5).
  double sloshing_omega_squared() const;
};

/// Value of a named numeric field ("K", "t2", "H", ...); throws std::invalid_argument for an unknown
/// name or an absent optional field. Used by sweeps and the data reader.
double parameter_value(const LiftParameters& p, const std::string& field);
/// Sets a named numeric field; throws std::invalid_argument for an unknown name. Does not validate.
void set_parameter_value(LiftParameters& p, const std::string& field, double value);
/// A named numeric field resolved once, for loops that set it on many designs: set() is
/// set_parameter_value() without the name lookup. The constructor throws std::invalid_argument for an
/// unknown name.
class ParameterField {
 public:
  explicit ParameterField(const std::string& field);
  void set(LiftParameters& p, double value) const {
    if (required_ != nullptr)
      p.*required_ = value;
    else
      p.*optional_ = value;
  }
  /// The range LiftParameters::validate() requires of the field (kPositive for H, B, d, N, E).
  ParameterRange range() const { return range_; }
  /// The position of the field in parameter_names() (the lifts file's order, which is the order in
  /// which first_problem() checks the fields).
  int position() const { return position_; }

 private:
  double LiftParameters::*required_ = nullptr;
  std::optional<double> LiftParameters::*optional_ = nullptr;
  ParameterRange range_ = ParameterRange::kPositive;
  int position_ = 0;
};
/// True when `field` names a numeric field of LiftParameters.
bool is_parameter_name(const std::string& field);
/// SI unit of a named numeric field ("m", "N/m", "kg m^2", "-" for ratios and counts); throws
/// std::invalid_argument for an unknown name.
const char* parameter_unit(const std::string& field);
/// Names of the numeric fields: the required ones in the lifts file's order, then H, B, d, N, E.
std::vector<std::string> parameter_names();

/// The numeric fields as columns (`lifts check`): parameter_names() in order with parameter_unit(),
/// nothing for an absent optional field.
template <>
const FieldTable<LiftParameters>& field_table<LiftParameters>();

}  // namespace liftdyn
