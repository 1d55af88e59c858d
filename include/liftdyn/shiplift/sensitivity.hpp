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
/// - d lambda / dp = w^H (dA/dp) v / (w^H v) (left and right eigenvectors, here the rows of V^-1 and the
///   columns of V) for the eigenvalue that sets the spectral abscissa at a given a, and for the critical
///   eigenvalue (the one through 0) at a = a_cr, which gives a third route to d a_cr / dp =
///   -(d lambda / dp) / (d lambda / da) where the model is damped (undamped, lambda = 0 is double).
///
/// Elasticities (p / a_cr) d a_cr / dp [-]: the per-cent change of a_cr per per-cent change of p.

#include <optional>
#include <string>
#include <vector>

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
/// with Im >= 0). Throws std::invalid_argument for an invalid lift or a not > 0.
EigenvalueGradient abscissa_eigenvalue_gradient(const LiftParameters& p, double a,
                                                ModelVariant variant = ModelVariant::kEq12);
/// The eigenvalue of A(a) nearest 0 (the critical one at a = a_cr).
EigenvalueGradient critical_eigenvalue_gradient(const LiftParameters& p, double a,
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
  std::string status;                      ///< "ok" or what is missing and why.
};

/// Everything of `liftdyn sensitivity`: a defaults to the lift's a0 when empty.
SensitivityReport sensitivity_report(const LiftParameters& p, std::optional<double> a,
                                     ModelVariant variant = ModelVariant::kEq12);

}  // namespace liftdyn
