#pragma once
// Internal: the order of liftdyn::eigenvalues() and bounded_spectrum(), shared by their sources.

#include <complex>

namespace liftdyn::detail {

/// Decreasing real part, then decreasing imaginary part.
inline bool descending(const std::complex<double>& x, const std::complex<double>& y) {
  if (x.real() != y.real()) return x.real() > y.real();
  return x.imag() > y.imag();
}

}  // namespace liftdyn::detail
