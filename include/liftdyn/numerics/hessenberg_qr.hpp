#pragma once
/// \file hessenberg_qr.hpp
/// Eigenvalues of a fixed-size real matrix without eigenvectors: reduction to upper Hessenberg form
/// by stabilised elementary similarity transformations, then the Francis double-shift QR iteration
/// restricted to the active window (Wilkinson & Reinsch 1971, Handbook II/13-14; Press et al.,
/// Numerical Recipes, elmhes/hqr). About twice as fast as a general Schur decomposition for the
/// 14x14 state matrix, which is what the stability sweeps spend their time on.

#include <Eigen/Core>
#include <complex>

namespace liftdyn::numerics {

/// Eigenvalues of A (expected balanced: see balance()) in no particular order. Returns false when
/// the QR iteration has not converged after 30 iterations for one eigenvalue (the caller then falls
/// back to a full Schur decomposition); `lambda` is unspecified in that case.
/// N: the fixed size (>= 3). The bodies are in hessenberg_qr-inl.hpp.
template <int N>
bool hessenberg_qr_eigenvalues(Eigen::Matrix<double, N, N> A,
                               Eigen::Matrix<std::complex<double>, N, 1>& lambda);

}  // namespace liftdyn::numerics
