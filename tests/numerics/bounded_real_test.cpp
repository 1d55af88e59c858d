// Tests of BoundedReal (include/liftdyn/numerics/bounded_real.hpp): the bound of every operation, and of
// random expressions of them, contains the value of the same expression in __float128 (unit roundoff
// 2^-113, 60 bits finer than double), exact zeros stay exact, and a quotient by a number that may be 0
// has no bound.
#include "liftdyn/numerics/bounded_real.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace liftdyn::numerics {
namespace {

#if defined(__SIZEOF_FLOAT128__) && !defined(__clang__)
using Wide = __float128;
#else
using Wide = long double;
#endif

/// A number with its bound and the same expression evaluated in the wide type.
struct Pair {
  BoundedReal b;
  Wide w;
};

Pair apply(int op, const Pair& x, const Pair& y) {
  switch (op) {
    case 0:
      return {x.b + y.b, x.w + y.w};
    case 1:
      return {x.b - y.b, x.w - y.w};
    case 2:
      return {x.b * y.b, x.w * y.w};
    default:
      return {x.b / y.b, x.w / y.w};
  }
}

bool contains(const Pair& p) {
  const Wide d = p.w - static_cast<Wide>(p.b.v);
  return (d < 0 ? -d : d) <= static_cast<Wide>(p.b.e) * (1 + static_cast<Wide>(1e-15));
}

TEST(BoundedReal, RandomExpressionsStayWithinTheirBounds) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30), op(0, 3), pick(0, 7);
  int cancellations = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Pair pool[8];
    for (Pair& p : pool) {
      const double v = std::ldexp(mantissa(rng), exponent(rng));
      p = {BoundedReal(v), static_cast<Wide>(v)};
    }
    for (int step = 0; step < 24; ++step) {
      const int i = pick(rng), j = pick(rng), k = pick(rng);
      const Pair r = apply(op(rng), pool[i], pool[j]);
      if (!std::isfinite(r.b.e)) continue;  // a quotient by a number that may be 0
      ASSERT_TRUE(contains(r)) << "trial " << trial << " step " << step << ": " << r.b.v << " +- " << r.b.e;
      cancellations += r.b.e > 1e-10 * std::abs(r.b.v);
      pool[k] = r;
    }
  }
  EXPECT_GT(cancellations, 0) << "the expressions include cancellations, where the bound is relative to more "
                                 "than the result";
}

TEST(BoundedReal, EachOperationOnExactOperands) {
  const BoundedReal third = BoundedReal(1.0) / BoundedReal(3.0);
  EXPECT_GT(third.e, 0.0);
  EXPECT_LE(third.e, 1.2e-16 / 3.0 * 1.1);
  EXPECT_TRUE(third.certainly_positive());
  const BoundedReal exact_sum = BoundedReal(0.5) + BoundedReal(0.25);
  EXPECT_EQ(exact_sum.v, 0.75);
  EXPECT_LE(exact_sum.e, 1e-16);
  const BoundedReal c = BoundedReal(1.0) - third * BoundedReal(3.0);  // 0 to rounding, sign unknown
  EXPECT_FALSE(c.certainly_nonzero());
  EXPECT_FALSE(c.certainly_zero());
}

TEST(BoundedReal, ExactZerosStayExact) {
  const BoundedReal zero(0.0), x = BoundedReal(1.0) / BoundedReal(7.0);
  EXPECT_TRUE((zero * x).certainly_zero());
  EXPECT_TRUE((x * zero).certainly_zero());
  EXPECT_TRUE((zero + zero).certainly_zero());
  EXPECT_TRUE((BoundedReal(2.0) - BoundedReal(2.0)).certainly_zero());
  EXPECT_FALSE((x - x).certainly_zero()) << "two bounded numbers may differ exactly";
}

TEST(BoundedReal, UnderflowIsBounded) {
  const BoundedReal tiny(1e-200);
  const BoundedReal p = tiny * tiny;  // 1e-400 underflows to 0
  EXPECT_EQ(p.v, 0.0);
  EXPECT_GT(p.e, 0.0);
  EXPECT_FALSE(p.certainly_zero());
}

TEST(BoundedReal, AQuotientByANumberThatMayBeZeroHasNoBound) {
  const BoundedReal maybe_zero(1e-20, 1e-19);
  EXPECT_FALSE(std::isfinite((BoundedReal(1.0) / maybe_zero).e));
  EXPECT_FALSE(maybe_zero.certainly_positive());
  EXPECT_FALSE(maybe_zero.certainly_nonzero());
}

}  // namespace
}  // namespace liftdyn::numerics
