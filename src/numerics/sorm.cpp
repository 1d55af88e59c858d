#include "liftdyn/numerics/sorm.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/normal_transform.hpp"

namespace liftdyn::numerics {
namespace {

/// The three formulas for the failure domain beyond beta >= 0 with curvatures kappa.
SormEstimate formulas(double beta, const std::vector<double>& kappa) {
  SormEstimate e;
  const double phi = normal_density(beta), tail = normal_cdf(-beta);
  double breitung = 1.0, hohenbichler = 1.0, tvedt1 = 1.0;
  std::complex<double> tvedt_i = 1.0;
  bool breitung_ok = true, hohenbichler_ok = true, tvedt_ok = true;
  for (double k : kappa) {
    const double fb = 1.0 + beta * k, fh = 1.0 + k * phi / tail, f1 = 1.0 + (beta + 1.0) * k;
    breitung_ok = breitung_ok && fb > 0.0;
    hohenbichler_ok = hohenbichler_ok && fh > 0.0;
    tvedt_ok = tvedt_ok && fb > 0.0 && f1 > 0.0;
    if (fb > 0.0) breitung /= std::sqrt(fb);
    if (fh > 0.0) hohenbichler /= std::sqrt(fh);
    if (f1 > 0.0) tvedt1 /= std::sqrt(f1);
    tvedt_i /= std::sqrt(std::complex<double>(1.0 + beta * k, k));
  }
  if (breitung_ok) e.breitung = tail * breitung;
  if (hohenbichler_ok) e.hohenbichler = tail * hohenbichler;
  if (tvedt_ok) {
    const double a1 = tail * breitung;
    const double a2 = (beta * tail - phi) * (breitung - tvedt1);
    const double a3 = (beta + 1.0) * (beta * tail - phi) * (breitung - tvedt_i.real());
    e.tvedt = a1 + a2 + a3;
  }
  return e;
}

}  // namespace

std::vector<std::vector<double>> gradient_difference_hessian(const StandardLimitState& g,
                                                             const std::vector<double>& u, double h,
                                                             std::uint64_t& evaluations) {
  const std::size_t n = u.size();
  std::vector<std::vector<double>> H(n, std::vector<double>(n, 0.0));
  std::vector<double> plus(n), minus(n), x = u;
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = u[j] + h;
    g.value_and_gradient(x, plus);
    x[j] = u[j] - h;
    g.value_and_gradient(x, minus);
    x[j] = u[j];
    evaluations += 2;
    for (std::size_t i = 0; i < n; ++i) H[i][j] = (plus[i] - minus[i]) / (2.0 * h);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) H[i][j] = H[j][i] = 0.5 * (H[i][j] + H[j][i]);
  }
  return H;
}

SormEstimate sorm(const DesignPoint& p, const std::vector<std::vector<double>>& hessian) {
  const auto n = static_cast<Eigen::Index>(p.u.size());
  Eigen::VectorXd normal(n);
  for (Eigen::Index i = 0; i < n; ++i) normal(i) = p.gradient[static_cast<std::size_t>(i)];
  const double gn = normal.norm();
  normal /= gn;
  Eigen::MatrixXd H(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      H(i, j) = hessian[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n) - normal * normal.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(P * H * P / gn);
  // Drop the eigenvalue whose eigenvector is the normal (0 by construction).
  Eigen::Index drop = 0;
  for (Eigen::Index i = 1; i < n; ++i) {
    if (std::abs(solver.eigenvectors().col(i).dot(normal)) >
        std::abs(solver.eigenvectors().col(drop).dot(normal)))
      drop = i;
  }
  std::vector<double> kappa;
  for (Eigen::Index i = 0; i < n; ++i)
    if (i != drop) kappa.push_back(solver.eigenvalues()(i));
  if (p.beta >= 0.0) {
    SormEstimate e = formulas(p.beta, kappa);
    e.curvatures = kappa;
    return e;
  }
  // The origin fails: the safe domain lies beyond -beta with the curvatures reversed.
  std::vector<double> reversed;
  for (auto it = kappa.rbegin(); it != kappa.rend(); ++it) reversed.push_back(-*it);
  SormEstimate safe = formulas(-p.beta, reversed);
  SormEstimate e;
  e.curvatures = kappa;
  if (safe.breitung) e.breitung = 1.0 - *safe.breitung;
  if (safe.hohenbichler) e.hohenbichler = 1.0 - *safe.hohenbichler;
  if (safe.tvedt) e.tvedt = 1.0 - *safe.tvedt;
  return e;
}

}  // namespace liftdyn::numerics
