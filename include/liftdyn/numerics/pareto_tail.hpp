#pragma once
/// \file pareto_tail.hpp
/// The tail diagnostic of Pareto smoothed importance sampling (Vehtari, Simpson, Gelman, Yao & Gabry
/// 2024, "Pareto smoothed importance sampling", JMLR 25(72)), used here for any sample mean: a
/// generalized Pareto distribution, F(x) = 1 - (1 + k x / sigma)^(-1/k), is fitted to the exceedances
/// of the M = ceil(min(0.2 n, 3 sqrt n)) largest values over the next one, by the profile-posterior
/// estimate of Zhang & Stephens (2009, Technometrics 51, 316) with the weak prior of PSIS (k shrunk
/// towards 0.5 as by 10 pseudo-observations). The shape k says how heavy the tail is: moments of
/// order >= 1/k do not exist, and a mean of n values with tail k > 1 - 1/log10(n) has not yet
/// settled into its central-limit behaviour (Vehtari et al. 2024, Sec. 3.2.4: the sample size needed
/// grows as 10^(1 / (1 - k))), so an interval built on that behaviour does not hold.

#include <cstddef>
#include <vector>

namespace liftdyn::numerics {

/// Fewest tail values a fit takes.
inline constexpr std::size_t kMinimumParetoTail = 5;
/// Fewest values with pareto_tail_length(n) >= kMinimumParetoTail: ceil(0.2 n) >= 5 from n = 21.
inline constexpr std::size_t kMinimumParetoValues = 21;

/// M = ceil(min(0.2 n, 3 sqrt n)): the tail length of n values.
std::size_t pareto_tail_length(std::size_t n);

/// The shape k of the right tail of `values` (any order) with pareto_tail_length(n) >=
/// kMinimumParetoTail (n >= kMinimumParetoValues; throws std::invalid_argument otherwise). -infinity when
/// fewer than kMinimumParetoTail of the M tail values exceed the cut (a tail of ties: a point mass, not
/// heavy).
double pareto_tail_shape(std::vector<double> values);

/// max(k of the right tail, k of the left tail) of `values`: the heavier tail of the two.
double pareto_tail_shape_both(const std::vector<double>& values);

/// The largest shape at which a mean of n >= 2 values is reliable: 1 - 1 / log10(n) (Vehtari et
/// al. 2024, Eq. 15).
double pareto_shape_threshold(double n);

}  // namespace liftdyn::numerics
