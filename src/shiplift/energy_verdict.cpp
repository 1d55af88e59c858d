#include "liftdyn/shiplift/energy_verdict.hpp"

#include <array>

#include "internal/argument_checks.hpp"
#include "liftdyn/numerics/certified_definiteness.hpp"

namespace liftdyn {

namespace {

using numerics::BoundedReal;

constexpr std::size_t kN = static_cast<std::size_t>(kNumDof);
constexpr auto kAl = static_cast<std::size_t>(Dof::kAlpha), kTh = static_cast<std::size_t>(Dof::kTheta);

/// The same computed number with the same bound: entries the assembly assigns from one expression.
bool same(const BoundedReal& x, const BoundedReal& y) { return x.v == y.v && x.e == y.e; }

/// Certainly 0 or certainly > 0.
bool certainly_non_negative(const BoundedReal& x) { return x.certainly_zero() || x.certainly_positive(); }

}  // namespace

std::optional<SymmetricSecondOrder> symmetric_form(const SecondOrderArrays<BoundedReal>& s) {
  for (std::size_t i = 0; i < kN; ++i) {
    if (!s.M[i][i].certainly_positive() || !certainly_non_negative(s.D[i][i])) return std::nullopt;
    if (!s.S[i][kTh].certainly_zero() && i != kAl && i != kTh) return std::nullopt;  // column theta
    if (!s.D[i][kTh].certainly_zero()) return std::nullopt;
    if (i != kTh && !same(s.S[kTh][i], s.S[kAl][i])) return std::nullopt;  // row theta = row alpha
    if (!same(s.D[kTh][i], s.D[kAl][i])) return std::nullopt;
    for (std::size_t j = 0; j < kN; ++j) {
      if (j == i) continue;
      if (!s.M[i][j].certainly_zero()) return std::nullopt;
      if (i != kTh && !s.D[i][j].certainly_zero()) return std::nullopt;
      if (i != kTh && j != kTh && !same(s.S[i][j], s.S[j][i])) return std::nullopt;
    }
  }
  if (!same(s.M[kTh][kTh], s.M[kAl][kAl])) return std::nullopt;
  // mu = p / q > 0 (M'_eta = mu M_theta > 0): p = Cs - Js 10 g h / L^2, q = Jc 10 g h / L^2.
  const BoundedReal p = s.S[kAl][kTh];
  const BoundedReal q = s.S[kTh][kTh] - p;
  if (!p.certainly_positive() || !q.certainly_positive()) return std::nullopt;

  SymmetricSecondOrder f;
  for (std::size_t i = 0; i < kN; ++i) {
    const auto ei = static_cast<Eigen::Index>(i);
    f.mass(ei) = s.M[i][i].v;
    f.damping(ei) = i == kTh ? 0.0 : s.D[i][i].v;
    for (std::size_t j = 0; j < kN; ++j) {
      const auto ej = static_cast<Eigen::Index>(j);
      const BoundedReal x = i == kTh || j == kTh ? BoundedReal(0.0) : s.S[i][j];
      f.S(ei, ej) = x.v;
      f.S_error(ei, ej) = x.e;
    }
  }
  const auto al = static_cast<Eigen::Index>(kAl), th = static_cast<Eigen::Index>(kTh);
  const BoundedReal alpha_alpha = s.S[kAl][kAl] + p;
  f.S(al, al) = alpha_alpha.v;
  f.S_error(al, al) = alpha_alpha.e;
  f.S(al, th) = f.S(th, al) = f.S(th, th) = p.v;
  f.S_error(al, th) = f.S_error(th, al) = f.S_error(th, th) = p.e;
  f.mass(th) = p.v / q.v * s.M[kTh][kTh].v;
  return f;
}

bool damping_is_pervasive(const SymmetricSecondOrder& s) {
  std::array<bool, kN> zero{};  // x_i = 0 is proved
  for (std::size_t i = 0; i < kN; ++i) zero[i] = s.damping(static_cast<Eigen::Index>(i)) > 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < kN; ++i) {
      if (!zero[i]) continue;
      int open = 0;  // entries of row i over the coordinates not known to be 0 that are not certainly 0
      std::size_t last = 0;
      bool decided = false;
      for (std::size_t j = 0; j < kN; ++j) {
        if (zero[j]) continue;
        const BoundedReal x(s.S(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)),
                            s.S_error(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        if (x.certainly_zero()) continue;
        ++open;
        last = j;
        decided = x.certainly_nonzero();
      }
      if (open == 1 && decided) {
        zero[last] = true;
        changed = true;
      }
    }
  }
  for (bool z : zero) {
    if (!z) return false;
  }
  return true;
}

std::optional<Verdict> energy_verdict(const ModelInputs<double>& x, double a, ModelVariant variant) {
  const std::optional<SymmetricSecondOrder> s =
      symmetric_form(assemble_model(convert_inputs<BoundedReal>(x), BoundedReal(a), variant));
  if (!s) return std::nullopt;
  switch (numerics::certified_definiteness<kNumDof>(s->S, s->S_error)) {
    case numerics::Definiteness::kIndefinite:
      return Verdict::kUnstable;
    case numerics::Definiteness::kPositiveDefinite:
      if (damping_is_pervasive(*s)) return Verdict::kStable;
      return std::nullopt;
    case numerics::Definiteness::kUnresolved:
      break;
  }
  return std::nullopt;
}

Verdict model_verdict(const LiftParameters& p, double a, ModelVariant variant) {
  p.validate();
  detail::require_positive("a", a);
  if (const std::optional<Verdict> v = energy_verdict(model_inputs(p), a, variant)) return *v;
  return spectral_verdict(state_matrix(p, a, variant));
}

}  // namespace liftdyn
