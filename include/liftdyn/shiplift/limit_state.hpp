#pragma once
/// \file limit_state.hpp
/// The ship lift's limit state for a reliability analysis: g = a0 - n_required a_cr(criterion) [m],
/// failure (the lift unstable, n_required = 1, or short of its required margin) where g <= 0, with the
/// inputs of an uncertainty spec (uncertainty.hpp; a0 may be one of them) mapped to independent
/// standard normal variables u_i by the iso-probabilistic transform (numerics/normal_transform.hpp).
///
/// a_cr by criterion:
/// - static: the closed form a_cr^2 = 2 Cs / K + 2 Cs R^2 / ((2 + t1) C) (static_criterion.hpp),
///   continued beyond the search range of a_cr_static() so g is smooth everywhere; its gradient is
///   exact by forward AD (numerics::Dual over the 18 inputs) times dx_i/du_i;
/// - eq18: Eq. (18) as printed, the same way;
/// - eigen: a_cr_eigen() (no crossing counts as a_cr = 0, unstable on the whole range as a_cr =
///   1000 m, its a_max); its gradient by central differences in u with step kEigenGradientStep.
///
/// An input where the criterion gives no value (t1 = 0 for the static form, Eq. 18 with no real
/// root, a model error) has g = NaN; the sampling methods count it as failed (conservative) and
/// model_failures() counts it.

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "liftdyn/numerics/form.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

/// Step of the eigen criterion's central differences in standard normal space: a_cr_eigen's root
/// tolerance (1e-10 relative) over this step keeps the gradient to ~1e-5 relative.
inline constexpr double kEigenGradientStep = 1e-5;

class LiftLimitState {
 public:
  /// Uses problem.nominal, inputs, criterion, variant and n_required (not samples or seed).
  explicit LiftLimitState(UncertaintyProblem problem);

  /// The number of uncertain inputs.
  int dimension() const { return static_cast<int>(problem_.inputs.size()); }
  const UncertaintyProblem& problem() const { return problem_; }
  /// The inputs at u: the nominal lift with input i = from_standard_normal(distribution_i, u_i).
  ModelInputs<double> physical(const std::vector<double>& u) const;
  /// u of the inputs x (each uncertain input's to_standard_normal()).
  std::vector<double> standard(const ModelInputs<double>& x) const;
  /// g(x) = x.a0 - n_required critical_distance(x) [m]; NaN where the criterion has no value.
  double value(const ModelInputs<double>& x) const;
  /// The criterion's a_cr(x) [m] as the limit state sees it (eigen: 1e-3 m without a crossing, 1000 m
  /// unstable on the whole range); NaN where it has no value. Not counted as an evaluation.
  double critical_distance(const ModelInputs<double>& x) const;

  /// The limit state in u for the FORM and sampling routines (numerics/form.hpp). It counts its
  /// calls and failures in this object, which must outlive it.
  numerics::StandardLimitState standard_limit_state() const;
  /// Calls of g (a gradient counts as one for the AD criteria, 2 n + 1 for eigen).
  std::uint64_t evaluations() const { return counters_->evaluations.load(); }
  /// Calls where g had no value.
  std::uint64_t model_failures() const { return counters_->failures.load(); }

 private:
  double gradient(const std::vector<double>& u, std::vector<double>& dg_du) const;
  struct Counters {
    std::atomic<std::uint64_t> evaluations{0}, failures{0};
  };
  UncertaintyProblem problem_;
  std::shared_ptr<Counters> counters_ = std::make_shared<Counters>();
};

}  // namespace liftdyn
