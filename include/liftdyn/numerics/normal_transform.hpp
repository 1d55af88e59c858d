#pragma once
/// \file normal_transform.hpp
/// The iso-probabilistic (Rosenblatt) transform of one input distribution, truncation included, to a
/// standard normal variable u: Ft(x) = Phi(u), Ft(x) = (F(x) - F(lower)) / (F(upper) - F(lower)) the
/// truncated CDF (distributions.hpp). Independent inputs map one by one, so the joint transform of a
/// spec is this map per input (Ditlevsen & Madsen, Structural Reliability Methods, 1996, Sec. 7.2).
///
/// Both tails are kept to full relative accuracy: for u <= 0 through F and Phi(u), for u > 0 through
/// the survival function S = 1 - F and Phi(-u) (an upper-tail quantile is never formed as F^-1 of a
/// number rounded to 1), so a design point at u = 8 (Pf ~ 6e-16) maps to its physical value.

#include "liftdyn/numerics/distributions.hpp"

namespace liftdyn::numerics {

/// Standard normal density phi(u) = exp(-u^2 / 2) / sqrt(2 pi).
double normal_density(double u);

/// x(u) = Ft^-1(Phi(u)), inside [lower, upper] for every finite u.
double from_standard_normal(const Distribution& d, double u);
/// u(x) = Phi^-1(Ft(x)) for x inside the truncation (x outside is clamped to it); finite (|u| <= 38.5).
double to_standard_normal(const Distribution& d, double x);
/// dx/du = phi(u) / ft(x(u)) with ft = f / (F(upper) - F(lower)) the truncated density [unit of x];
/// 0 where ft(x) = 0 (an end of a triangular support reached by rounding).
double from_standard_normal_derivative(const Distribution& d, double u);

}  // namespace liftdyn::numerics
