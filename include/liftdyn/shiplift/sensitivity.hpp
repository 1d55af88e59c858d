#pragma once
/// \file sensitivity.hpp
/// Exact local sensitivities of the critical distance to every model input p (the 18 numeric columns of
/// the lifts file), by forward-mode AD (numerics::Dual) through the templated model assembly
/// (model.hpp) and the printed formulas (design_formulas.hpp):
///
/// - the model's a_cr: implicit differentiation of det S(a; p) = c0(p) + c2(p) a^2 = 0
///   (static_criterion.hpp) with c0 = det S(0) and c2 = (det S(a_cr) - c0) / a_cr^2 from dual
///   determinants of the assembled S, so a_cr = sqrt(-c0 / c2) carries d a_cr / dp;
/// - Eqs. (18), (23), (29) as printed;
/// - d lambda / dp = y^T (dA/dp) x / (y^T x) (left and right eigenvectors) for the eigenvalue that sets
///   the spectral abscissa at a given a (x, y the columns of V and rows of V^-1 of the eigensolver), and
///   for the critical eigenvalue lambda = 0 at a = a_cr (x, y exact from the null vectors of S(a_cr)),
///   which gives a second route to d a_cr / dp = -(d lambda / dp) / (d lambda / da) where the model is
///   damped (undamped, lambda = 0 is double).
///
/// Elasticities (p / a_cr) d a_cr / dp [-]: the per-cent change of a_cr per per-cent change of p.

#include <optional>
#include <string>
#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"

namespace liftdyn {

/// d a / dp [m per unit of p] and elasticity [-] of one critical distance for the 18 inputs.
struct DistanceGradient {
  std::optional<double> value;                       ///< a [m]; empty where it has no real value.
  std::array<double, kNumModelInputs> derivative{};  ///< d a / dp_k (meaningful only with a value).
  /// (p_k / a) d a / dp_k, or empty without a value.
  std::optional<double> elasticity(const ModelInputs<double>& x, int k) const;
};

/// The model's a_cr = root of det S(a) = 0 with its gradient from dual determinants of the assembled S.
DistanceGradient static_distance_gradient(const LiftParameters& p,
                                          ModelVariant variant = ModelVariant::kEq12);
/// Eqs. (18), (23), (29) as printed with their gradients.
DistanceGradient eq18_gradient(const LiftParameters& p);
DistanceGradient eq23_gradient(const LiftParameters& p);
DistanceGradient eq29_gradient(const LiftParameters& p);

/// One eigenvalue and its derivatives.
struct EigenvalueGradient {
  std::complex<double> lambda;                                     ///< [1/s]
  std::array<std::complex<double>, kNumModelInputs> derivative{};  ///< d lambda / dp_k
  std::complex<double> d_da;                                       ///< d lambda / da [1/(s m)]
};
/// The eigenvalue of A(a) with the largest real part (the spectral abscissa; of a complex pair the one
/// with Im >= 0). Throws std::invalid_argument for an invalid lift, a not > 0, or matrices that overflow
/// at a (the message of assemble_second_order()).
EigenvalueGradient abscissa_eigenvalue_gradient(const LiftParameters& p, double a,
                                                ModelVariant variant = ModelVariant::kEq12);
/// The critical eigenvalue lambda = 0 of A(a_cr), a_cr the model's (static_criterion.hpp), and its
/// derivatives. Its eigenvectors are known exactly from the null vectors of S(a_cr), S u = 0 and
/// w^T S = 0 (the singular vectors of the smallest singular value): the right one is X = (v, q) =
/// (0, u), the left one Y = (M^T w, D^T w) in the state order of Eq. (15), with Y^T X = w^T D u. So
/// d lambda / dp = Y^T (dA / dp) X / (w^T D u) holds however weakly the dampers reach the critical mode
/// (a partly damped lift has a second eigenvalue within rounding of 0 there, which an eigensolver of A
/// cannot separate from the critical one). Empty without a_cr or when w^T D u = 0 (undamped: lambda = 0
/// is double). Throws like abscissa_eigenvalue_gradient() when the matrices overflow at a_cr.
std::optional<EigenvalueGradient> critical_eigenvalue_gradient(const LiftParameters& p,
                                                               ModelVariant variant = ModelVariant::kEq12);

/// One row of `liftdyn sensitivity`.
struct ParameterSensitivity {
  std::string parameter;                              ///< Column name ("K", ...).
  double value = 0.0;                                 ///< p [its unit]
  std::optional<double> d_static, elasticity_static;  ///< d a_cr / dp [m/unit], elasticity [-]
  std::optional<double> elasticity_static_eigen;      ///< Via -(d lambda/dp)/(d lambda/da) at a_cr (damped)
  std::optional<double> elasticity_eq18, elasticity_eq23, elasticity_eq29;
  std::optional<double> d_sigma;  ///< d (spectral abscissa at a) / dp [1/(s unit)]
};

struct SensitivityReport {
  std::string lift;
  double a = 0.0;  ///< Where the spectral abscissa is differentiated [m].
  std::optional<double> a_cr_static, a_cr_eq18, a_prime_eq23, a_dprime_eq29;  ///< [m]
  double spectral_abscissa = 0.0;                                             ///< At a [1/s]
  std::vector<ParameterSensitivity> rows;  ///< The 18 inputs in file order.
  /// "ok"; without a_cr the message of a_cr_static() (e.g. t1 = 0 or t2 = 0); "undamped: ..." without
  /// the eigenvalue route.
  std::string status;
};

/// Elasticities d ln a_cr / d ln p are O(0.01..1); below this they are rounding (8e-16 for L, on which the
/// static criterion does not depend) [-]: the resolution of the elasticity fields.
inline constexpr double kElasticityResolution = 1e-12;

/// The columns of a sensitivity row: parameter, its unit (the parameter's SI unit, parameter_unit()),
/// value [unit], d_a_cr_static [m/unit], the five elasticities [-] (resolution kElasticityResolution),
/// d_sigma [1/s/unit]. The units "unit", "m/unit" and "1/s/unit" are per the row's own unit.
template <>
const FieldTable<ParameterSensitivity>& field_table<ParameterSensitivity>();
/// The scalar entries of the report (every field but the rows): lift, a [m], the critical distances
/// [m], spectral_abscissa [1/s], status.
template <>
const FieldTable<SensitivityReport>& field_table<SensitivityReport>();

/// Everything of `liftdyn sensitivity`: a defaults to the lift's a0 when empty. Throws
/// std::invalid_argument for an invalid lift or a, and with the message of assemble_second_order() when
/// the model matrices overflow at a or at a_cr (as `stability` and `critical --method eigen` do).
SensitivityReport sensitivity_report(const LiftParameters& p, std::optional<double> a,
                                     ModelVariant variant = ModelVariant::kEq12);

}  // namespace liftdyn
