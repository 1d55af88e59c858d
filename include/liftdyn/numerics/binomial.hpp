#pragma once
/// \file binomial.hpp
/// Exact binomial probabilities and the distribution-free 95 % intervals built on them: Clopper-Pearson
/// for a proportion and order-statistic ranks for a quantile. Both hold for any distribution of the
/// sampled quantity (a quantile's ranks need only that it has no atom at the quantile), so they need
/// no tail assumption.

#include <cstdint>
#include <optional>

namespace liftdyn::numerics {

/// Regularized incomplete beta function I_x(a, b) for a, b > 0 and x in [0, 1], by the continued
/// fraction of DLMF 8.17.22 (modified Lentz), on the side x < (a + 1) / (a + b + 2) where it converges
/// fast (I_x(a, b) = 1 - I_{1-x}(b, a) on the other). The prefactor x^a (1-x)^b / (a B(a, b)) is formed
/// from lgamma: relative accuracy about 2e-16 (a + b) (4e-14 at a + b = 200, 2e-7 at 1e9). Throws
/// std::invalid_argument for arguments outside these ranges.
double regularized_incomplete_beta(double a, double b, double x);

/// P(B <= k) for B ~ Binomial(n, p), p in [0, 1]: I_{1-p}(n - k, k + 1) (DLMF 8.17.5); 1 for k >= n.
double binomial_cdf(std::uint64_t k, std::uint64_t n, double p);

/// Two-sided interval with each end a one-sided bound at level 1 - alpha / 2; an end is empty where
/// no bound at that level exists.
struct BinomialInterval {
  std::optional<double> lower, upper;
};

/// Clopper-Pearson (1934) interval for the proportion of k successes in n >= 1 trials, each end at
/// confidence 1 - alpha / 2: lower = the p with P(B >= k) = alpha / 2 (0 for k = 0), upper = the p with
/// P(B <= k) = alpha / 2 (1 for k = n). Coverage >= 1 - alpha for every p. Throws for k > n or n = 0.
BinomialInterval clopper_pearson(std::uint64_t k, std::uint64_t n, double alpha = 0.05);

/// Ranks (1-based, into the sorted sample of n) of the order statistics that bound the p-quantile
/// xi_p: X_(r) <= xi_p exactly when at least r values are <= xi_p, so P(X_(l) > xi_p) = P(B <= l - 1)
/// and P(X_(u) < xi_p) = P(B >= u) with B ~ Binomial(n, p). lower = the largest l with
/// P(B <= l - 1) <= alpha / 2, upper = the smallest u with P(B >= u) <= alpha / 2; each is empty
/// where no rank in 1..n has it (too few samples for that end). Throws for p outside (0, 1), n = 0.
struct QuantileRanks {
  std::optional<std::uint64_t> lower, upper;
};
QuantileRanks quantile_ranks(double p, std::uint64_t n, double alpha = 0.05);

}  // namespace liftdyn::numerics
