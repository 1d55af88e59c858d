#pragma once
/// \file energy_verdict.hpp
/// The stability verdict of the model M q'' + D q' + S q = 0 (Eqs. 12) from the definiteness of a
/// symmetric stiffness matrix, without eigenvalues (docs/model.md, "The energy verdict", has the proof).
///
/// S and D are not symmetric (the sloshing row, Eqs. 5 and 12.4), but the model is one in disguise. With
/// the relative sloshing angle eta = theta - alpha (q = P r) and the sloshing row replaced by mu (row theta
/// - row alpha), mu = S_alpha,theta / (S_theta,theta - S_alpha,theta) (T on the left), T (lambda^2 M +
/// lambda D + S) P = lambda^2 M' + lambda D' + S' with
///   M' = diag(J, J, Jc, mu Jc, m1, m2, m2)                     (positive when Cs > Js 10 g h / L^2),
///   D' = diag(gamma1, gamma1, gamma2, 0, gamma3, gamma3, gamma3) (>= 0),
///   S' symmetric: S on the other six coordinates, S'_alpha,alpha = S_alpha,alpha + S_alpha,theta, and
///   S'_alpha,eta = S'_eta,alpha = S'_eta,eta = S_alpha,theta = Cs - Js 10 g h / L^2,
/// and det T det P = mu != 0, so A has the eigenvalues of this symmetric pencil. For it (Kelvin-Tait-
/// Chetaev; an eigenpair gives lambda^2 x^H M' x + lambda x^H D' x + x^H S' x = 0):
///  - S' with a negative eigenvalue: a real eigenvalue lambda > 0 (unstable);
///  - S' positive definite and the damping pervasive (no x != 0 with D' x = 0 and S' x = w^2 M' x):
///    every Re(lambda) < 0 (stable).
/// energy_verdict() evaluates S (shiplift/model.hpp) in BoundedReal arithmetic (numerics/bounded_real.hpp),
/// so every entry carries a bound on its rounding, checks the structure above on the assembled matrices,
/// certifies the signs of mu and of M', the definiteness of S' (numerics/certified_definiteness.hpp) and
/// the pervasiveness (damping_is_pervasive()), and answers only what is proved, for the model in exact
/// arithmetic at the given inputs; model_verdict() falls back to spectral_verdict(A) elsewhere.

#include <optional>

#include "liftdyn/numerics/bounded_real.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

/// The symmetric pencil lambda^2 M' + lambda D' + S' of the model (file comment), coordinates r =
/// [phi1, phi2, alpha, eta, y1, y2, y3] (eta = theta - alpha in the place of theta).
struct SymmetricSecondOrder {
  DofVector mass;     ///< Diagonal of M' [kg, kg m^2]; every entry certainly > 0.
  DofVector damping;  ///< Diagonal of D' [N s/m, N m s/rad]; every entry certainly 0 or certainly > 0.
  DofMatrix S;        ///< S' [N/m, N m/rad], symmetric.
  DofMatrix S_error;  ///< Bounds on |S'_exact - S'| entrywise (0 exactly where S'_exact is 0 by structure).
};

/// The symmetric form of the model matrices `s` (evaluated with their rounding bounds), or std::nullopt
/// when `s` has not the structure of the file comment (M diagonal with M_theta = M_alpha; D diagonal but
/// for D_theta,alpha = D_alpha,alpha; rows theta and alpha of S equal but for the theta entry; column theta
/// zero but for alpha and theta; S symmetric on the other coordinates) or when the signs of M' and D' are
/// not certain.
std::optional<SymmetricSecondOrder> symmetric_form(const SecondOrderArrays<numerics::BoundedReal>& s);

/// True when it is proved that no x != 0 has D' x = 0 and S' x = w^2 M' x: the coordinates with a
/// positive damping have x_i = 0, and a row i with x_i = 0 has (S' x)_i = 0, so a row whose entries over
/// the coordinates not yet known to be 0 are certainly 0 but for one certainly nonzero entry makes that
/// coordinate 0 too; repeated until nothing changes, the damping is pervasive when every coordinate is
/// known to be 0. (A sufficient test: false also where a mode is undamped.)
bool damping_is_pervasive(const SymmetricSecondOrder& s);

/// kStable or kUnstable where the symmetric form proves it (file comment) for the model with inputs x
/// at the distance a [m], std::nullopt elsewhere (never kMarginal): the structure or a sign not certain,
/// S' within its rounding of singular, or the damping not proved pervasive. x must be valid
/// (LiftParameters::validate()); a non-finite entry gives std::nullopt.
std::optional<Verdict> energy_verdict(const ModelInputs<double>& x, double a, ModelVariant variant);

/// The certified verdict of the lift p at a [m]: energy_verdict() where it decides, else
/// spectral_verdict(state_matrix(p, a, variant)). Throws std::invalid_argument as state_matrix() does.
Verdict model_verdict(const LiftParameters& p, double a, ModelVariant variant = ModelVariant::kEq12);

}  // namespace liftdyn
