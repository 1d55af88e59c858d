#include "liftdyn/shiplift/root_locus.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {
namespace {

// Crossing refinement: Brent on Re(lambda(a)) of one branch. Each probe is a full eigen decomposition,
// whose eigenvalues carry a backward error of about 1e-15 |A|; a relative bracket of 1e-12 m/m is
// well above that noise and far below any physical tolerance on a. Brent needs about 10 iterations
// here; 200 is a cap that only a pathological branch reaches (kMaxIterations is then reported).
constexpr double kCrossingTolerance = 1e-12;
constexpr int kCrossingIterations = 200;

constexpr int n = kNumStates;
using CostMatrix = Eigen::Matrix<double, n, n>;

/// Minimum-cost perfect assignment (Hungarian method, Kuhn 1955, in the O(n^3) potentials form):
/// returns column[row]. Fixed sizes, no allocation.
std::array<int, n> assign(const CostMatrix& cost) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, n + 1> u{}, v{};
  std::array<int, n + 1> p{}, way{};
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::array<double, n + 1> minv;
    std::array<bool, n + 1> used{};
    minv.fill(inf);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::array<int, n> column{};
  for (int j = 1; j <= n; ++j) column[p[j] - 1] = j - 1;
  return column;
}

/// +1 / -1 outside the band kMarginalRelativeTolerance |lambda| around Re = 0, 0 inside it.
int real_sign(const std::complex<double>& lambda) {
  const double tol = kMarginalRelativeTolerance * std::max(1.0, std::abs(lambda));
  if (lambda.real() > tol) return 1;
  if (lambda.real() < -tol) return -1;
  return 0;
}

std::complex<double> nearest(const ComplexStateVector& lambda, const std::complex<double>& target) {
  int best = 0;
  for (int j = 1; j < n; ++j) {
    if (std::abs(lambda(j) - target) < std::abs(lambda(best) - target)) best = j;
  }
  return lambda(best);
}

}  // namespace

RootLocus root_locus(const LiftParameters& p, const RootLocusOptions& o) {
  p.validate();
  if (!std::isfinite(o.from) || !std::isfinite(o.to) || !(o.from > 0.0) || !(o.from < o.to)) {
    throw std::invalid_argument(
        fmt::format("the range of a from = {} to = {} m is empty or inverted (both finite, 0 < from < to)",
                    o.from, o.to));
  }
  numerics::require_grid_points("steps", o.steps);
  const auto steps = static_cast<std::size_t>(o.steps);
  RootLocus locus;
  locus.a.resize(steps);
  std::vector<ComplexStateVector> sorted(steps);
  numerics::parallel_for(steps, numerics::resolve_threads(o.threads, steps, "root_locus"),
                         [&](std::size_t k) {
                           locus.a[k] = numerics::grid_point(o.from, o.to, k, steps);
                           sorted[k] = eigenvalues(state_matrix(p, locus.a[k], o.variant));
                         });

  locus.branches.resize(steps);
  locus.branches[0] = sorted[0];
  for (std::size_t k = 1; k < steps; ++k) {
    const ComplexStateVector predicted =
        k >= 2 ? ComplexStateVector(2.0 * locus.branches[k - 1] - locus.branches[k - 2])
               : locus.branches[k - 1];
    CostMatrix cost;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) cost(i, j) = std::abs(predicted(i) - sorted[k](j));
    }
    const std::array<int, n> column = assign(cost);
    for (int i = 0; i < n; ++i) locus.branches[k](i) = sorted[k](column[static_cast<std::size_t>(i)]);
  }

  for (std::size_t k = 0; k + 1 < steps; ++k) {
    for (int j = 0; j < n; ++j) {
      const std::complex<double> l0 = locus.branches[k](j), l1 = locus.branches[k + 1](j);
      const int s0 = real_sign(l0), s1 = real_sign(l1);
      if (s0 == 0 || s1 == 0 || s0 == s1) continue;
      const double a0 = locus.a[k], a1 = locus.a[k + 1];
      auto on_branch = [&](double a) {
        const std::complex<double> guess = l0 + (l1 - l0) * ((a - a0) / (a1 - a0));
        return nearest(eigenvalues(state_matrix(p, a, o.variant)), guess);
      };
      RootLocusCrossing c;
      c.branch = j;
      c.step = static_cast<int>(k);
      c.direction = s1 - s0 > 0 ? 1 : -1;
      c.refinement = numerics::brent([&](double a) { return on_branch(a).real(); }, a0, a1, l0.real(),
                                     l1.real(), kCrossingTolerance, kCrossingIterations);
      c.a = c.refinement.root;
      c.eigenvalue = on_branch(c.a);
      const SecondOrderSystem system = assemble_second_order(p, c.a, o.variant);
      const std::vector<Mode> modes = modal_table(state_matrix(system), system.M.diagonal());
      const auto distance = [&](const Mode& m) {
        return std::abs(m.eigenvalue - std::conj(c.eigenvalue)) * std::abs(m.eigenvalue - c.eigenvalue);
      };
      c.dominant_dof = std::min_element(modes.begin(), modes.end(), [&](const Mode& x, const Mode& y) {
                         return distance(x) < distance(y);
                       })->dominant_dof;
      locus.crossings.push_back(c);
    }
  }
  return locus;
}

std::vector<RootLocusPoint> root_locus_points(const RootLocus& locus) {
  std::array<bool, kNumStates> crosses{};
  for (const RootLocusCrossing& c : locus.crossings) crosses[static_cast<std::size_t>(c.branch)] = true;
  std::vector<RootLocusPoint> points;
  points.reserve(locus.a.size() * kNumStates);
  for (std::size_t k = 0; k < locus.a.size(); ++k) {
    for (int j = 0; j < kNumStates; ++j)
      points.push_back({locus.a[k], j, locus.branches[k](j), crosses[static_cast<std::size_t>(j)]});
  }
  return points;
}

template <>
const FieldTable<RootLocusPoint>& field_table<RootLocusPoint>() {
  using R = const RootLocusPoint&;
  static const FieldTable<RootLocusPoint> table = {
      {"a", "m", [](R p) { return field_number(p.a); }},
      {"branch", "", [](R p) -> FieldValue { return std::int64_t{p.branch}; }},
      {"re", "1/s", [](R p) { return field_number(p.eigenvalue.real()); }},
      {"im", "1/s", [](R p) { return field_number(p.eigenvalue.imag()); }},
      {"crosses", "", [](R p) -> FieldValue { return Flag(p.crosses); }},
  };
  return table;
}

template <>
const FieldTable<RootLocusCrossing>& field_table<RootLocusCrossing>() {
  using R = const RootLocusCrossing&;
  static const FieldTable<RootLocusCrossing> table = {
      {"branch", "", [](R c) -> FieldValue { return std::int64_t{c.branch}; }},
      {"a", "m", [](R c) { return field_number(c.a); }},
      {"direction", "",
       [](R c) -> FieldValue { return std::string(c.direction > 0 ? "destabilising" : "stabilising"); }},
      {"re", "1/s", [](R c) { return field_number(c.eigenvalue.real()); }},
      {"im", "1/s", [](R c) { return field_number(c.eigenvalue.imag()); }},
      {"dominant_dof", "", [](R c) { return field_enum(c.dominant_dof); }},
      {"brent_evaluations", "", [](R c) -> FieldValue { return std::int64_t{c.refinement.evaluations}; }},
  };
  return table;
}

}  // namespace liftdyn
