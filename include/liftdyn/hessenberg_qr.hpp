#pragma once
/// \file hessenberg_qr.hpp
/// Eigenvalues of a fixed-size real matrix without eigenvectors: reduction to upper Hessenberg form
/// by stabilised elementary similarity transformations, then the Francis double-shift QR iteration
/// restricted to the active window (Wilkinson & Reinsch 1971, Handbook II/13-14; Press et al.,
/// Numerical Recipes, elmhes/hqr). About twice as fast as a general Schur decomposition for the
/// 14x14 state matrix, which is what the stability sweeps spend their time on.

#include "liftdyn/types.hpp"

namespace liftdyn {

/// Eigenvalues of A (expected balanced: see balance()) in no particular order. Returns false when
/// the QR iteration has not converged after 30 iterations for one eigenvalue (the caller then falls
/// back to a full Schur decomposition); `lambda` is unspecified in that case.
bool hessenberg_qr_eigenvalues(StateMatrix A, ComplexStateVector& lambda);

}  // namespace liftdyn
