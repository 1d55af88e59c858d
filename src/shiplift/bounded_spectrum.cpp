/// \file bounded_spectrum.cpp
/// bounded_spectrum() and spectral_verdict() of stability.hpp: the eigenvalues with their first-order
/// bounds from one Schur form, and the verified discs of numerics/eigenvalue_enclosure.hpp for the
/// eigenvalues whose sign those bounds leave open. spectral_verdict(A) asks the screen of
/// verdict_screen.hpp first and computes the bounded spectrum only where the screen leaves the case open.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "internal/eigenvalue_order.hpp"
#include "liftdyn/numerics/eigenvalue_enclosure.hpp"
#include "liftdyn/numerics/schur_conditions.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/verdict_screen.hpp"
#include "spectral_bounds.hpp"

namespace liftdyn {

namespace {

constexpr double kUnitRoundoff = 0.5 * std::numeric_limits<double>::epsilon();

bool discs_meet(std::complex<double> c1, double r1, std::complex<double> c2, double r2) {
  return !(std::abs(c1 - c2) > r1 + r2);
}

/// Replaces the first-order disc of every eigenvalue whose real part's sign it leaves open (|Re| <=
/// bound) by the verified disc of numerics::enclose_eigenvalue() on the balanced matrix B (a conjugate
/// pair once: the partner gets the conjugate disc). A verified disc is kept only where it meets no other
/// eigenvalue's disc (so it holds this eigenvalue and no other one's); else the first-order disc stays.
/// The centre stays the QR's eigenvalue, with the radius widened by its distance to the verified centre,
/// unless only the verified centre decides the sign; the result is sorted again (a moved centre moves
/// by less than its old bound).
void refine_undecided(const StateMatrix& B, BoundedSpectrum& s) {
  const BoundedSpectrum first = s;
  std::array<bool, kNumStates> refined{};
  std::array<int, kNumStates> partner;
  partner.fill(-1);
  bool any = false;
  for (int i = 0; i < kNumStates; ++i) {
    const std::complex<double> l = first.eigenvalues(i);
    if (refined[i] || std::abs(l.real()) > first.error_bounds(i)) continue;
    numerics::EigenvalueEnclosure e = numerics::enclose_eigenvalue<kNumStates>(B, l);
    if (!std::isfinite(e.radius)) continue;
    if (l.imag() == 0.0) {  // a real eigenvalue of the QR: keep the centre on the real axis
      e.radius += std::abs(e.center.imag());
      e.center.imag(0.0);
    }
    // The disc about the QR's own eigenvalue that holds the verified one, kept where it decides as much
    // (the printed eigenvalues stay those of the Schur form: an undamped lift's real parts stay 0).
    const double widened = (e.radius + std::abs(l - e.center)) * (1.0 + 4.0 * kUnitRoundoff);
    if (std::abs(l.real()) > widened || !(std::abs(e.center.real()) > e.radius)) {
      e.center = l;
      e.radius = widened;
    }
    s.eigenvalues(i) = e.center;
    s.error_bounds(i) = e.radius;
    refined[i] = any = true;
    for (int j = 0; j < kNumStates && l.imag() != 0.0; ++j) {
      if (j == i || refined[j] || first.eigenvalues(j) != std::conj(l)) continue;
      s.eigenvalues(j) = std::conj(e.center);
      s.error_bounds(j) = e.radius;
      refined[j] = true;
      partner[i] = j;
      partner[j] = i;
      break;
    }
  }
  if (!any) return;
  // Restoring a disc enlarges it, which may make another refined disc meet it: repeat until none does.
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < kNumStates; ++i) {
      for (int j = 0; j < kNumStates && refined[i]; ++j) {
        if (j == i || !discs_meet(s.eigenvalues(i), s.error_bounds(i), s.eigenvalues(j), s.error_bounds(j)))
          continue;
        for (const int k : {i, partner[i]}) {
          if (k < 0) continue;
          s.eigenvalues(k) = first.eigenvalues(k);
          s.error_bounds(k) = first.error_bounds(k);
          refined[k] = false;
        }
        changed = true;
      }
    }
  }
  std::array<int, kNumStates> order;
  for (int i = 0; i < kNumStates; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return detail::descending(s.eigenvalues(i), s.eigenvalues(j)); });
  const BoundedSpectrum unsorted = s;
  for (int i = 0; i < kNumStates; ++i) {
    s.eigenvalues(i) = unsorted.eigenvalues(order[i]);
    s.error_bounds(i) = unsorted.error_bounds(order[i]);
  }
}

}  // namespace

namespace detail {

double schur_backward_error(const StateMatrix& B) { return kNumStates * kUnitRoundoff * B.norm(); }

StateVector second_order_bounds(const ComplexStateVector& lambda, const StateVector& conditions,
                                double backward_error, double coupling_limit) {
  const StateVector first_order = backward_error * conditions;
  StateVector bounds;
  for (int i = 0; i < kNumStates; ++i) {
    double coupling = 0.0;
    for (int j = 0; j < kNumStates; ++j) {
      // A defective neighbour (b_j infinite) has no such term: its own bound says it is unresolved.
      if (j == i || !std::isfinite(first_order(j))) continue;
      // sqrt(norm()) rather than abs(), whose hypot is slow; abs() where the square overflows.
      const std::complex<double> gap = lambda(i) - lambda(j);
      double distance = std::sqrt(std::norm(gap));
      if (!std::isfinite(distance)) distance = std::abs(gap);
      coupling += first_order(j) / distance;
    }
    bounds(i) = std::isfinite(first_order(i)) && coupling < coupling_limit
                    ? first_order(i) * (1.0 + coupling)
                    : std::numeric_limits<double>::infinity();
  }
  return bounds;
}

}  // namespace detail

BoundedSpectrum bounded_spectrum(const StateMatrix& A) {
  if (!A.allFinite())
    throw std::invalid_argument("eigenvalue error bounds: the state matrix has non-finite entries");
  const StateMatrix B =
      balance(A);  // a diagonal similarity: eigenvalues unchanged, better conditioned vectors
  bool converged = false;
  const numerics::SchurConditions<kNumStates> schur = numerics::eigenvalue_conditions(B, converged);
  BoundedSpectrum out;
  if (!converged) {  // no Schur form to bound: the eigenvalues of the other QR, unresolved
    out.eigenvalues = eigenvalues(A);
    out.error_bounds.setConstant(std::numeric_limits<double>::infinity());
    return out;
  }
  std::array<int, kNumStates> order;
  for (int i = 0; i < kNumStates; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return detail::descending(schur.eigenvalues(i), schur.eigenvalues(j)); });
  StateVector conditions;
  for (int i = 0; i < kNumStates; ++i) {
    out.eigenvalues(i) = schur.eigenvalues(order[i]);
    conditions(i) = schur.conditions(order[i]);  // infinite for a defective eigenvalue
  }
  // Second order while the coupling is below 1/2; beyond it the bound is infinite (unresolved).
  out.error_bounds =
      detail::second_order_bounds(out.eigenvalues, conditions, detail::schur_backward_error(B), 0.5);
  refine_undecided(B, out);
  return out;
}

Verdict spectral_verdict(const ComplexStateVector& lambda, const StateVector& bounds) {
  bool marginal = false;
  for (int i = 0; i < kNumStates; ++i) {
    if (lambda(i).real() > bounds(i)) return Verdict::kUnstable;
    if (!(lambda(i).real() < -bounds(i))) marginal = true;
  }
  return marginal ? Verdict::kMarginal : Verdict::kStable;
}

Verdict spectral_verdict(const StateMatrix& A) {
  if (const std::optional<Verdict> screened = screened_verdict(A)) return *screened;
  const BoundedSpectrum spectrum = bounded_spectrum(A);
  return spectral_verdict(spectrum.eigenvalues, spectrum.error_bounds);
}

TriState is_stable(Verdict v) {
  switch (v) {
    case Verdict::kStable:
      return TriState::kTrue;
    case Verdict::kUnstable:
      return TriState::kFalse;
    case Verdict::kMarginal:
      break;
  }
  return TriState::kUnresolved;
}

}  // namespace liftdyn
