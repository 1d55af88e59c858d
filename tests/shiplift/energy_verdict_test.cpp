// Tests of the energy verdict (include/liftdyn/shiplift/energy_verdict.hpp): the symmetric pencil has the
// eigenvalues of A (an independent check of the transformation), its pervasiveness test finds the modes
// that no damper reaches, and wherever the energy verdict decides it equals the certified spectral verdict
// of bounded_spectrum() (the path without any screen), over seeded random designs, both model variants,
// partly damped and undamped designs, modal damping ratios and the boundary of stability; away from the
// boundary it decides every fully damped design the spectral path decides. A disagreement fails.
#include "liftdyn/shiplift/energy_verdict.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/modal_damping.hpp"
#include "support/random_designs.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

using numerics::BoundedReal;

std::optional<SymmetricSecondOrder> symmetric_form_of(const LiftParameters& p, double a,
                                                      ModelVariant variant) {
  return symmetric_form(
      assemble_model(convert_inputs<BoundedReal>(model_inputs(p)), BoundedReal(a), variant));
}

/// The certified verdict without any screen: bounded_spectrum() and its bounds.
Verdict full_verdict(const LiftParameters& p, double a, ModelVariant variant) {
  const BoundedSpectrum s = bounded_spectrum(state_matrix(p, a, variant));
  return spectral_verdict(s.eigenvalues, s.error_bounds);
}

struct Tally {
  int total = 0, decided = 0, spectral_decided = 0, only_spectral = 0, only_energy = 0;
};

/// Compares energy_verdict() and model_verdict() with the full verdict of p at a. Where both decide they
/// must agree; `must_decide`: the energy verdict must decide wherever the full one does.
void compare(const LiftParameters& p, double a, ModelVariant variant, Tally& t, const std::string& label,
             bool must_decide) {
  const Verdict full = full_verdict(p, a, variant);
  const std::optional<Verdict> energy = energy_verdict(model_inputs(p), a, variant);
  ++t.total;
  const bool full_decided = full != Verdict::kMarginal;
  t.spectral_decided += full_decided;
  if (energy) {
    ++t.decided;
    EXPECT_NE(*energy, Verdict::kMarginal) << label;
    if (full_decided) {
      EXPECT_EQ(*energy, full) << label << " at a = " << a;
    }
    t.only_energy += !full_decided;
  } else if (full_decided) {
    ++t.only_spectral;
    if (must_decide)
      ADD_FAILURE() << label << " at a = " << a << ": the spectral verdict decides, not the energy one";
  }
  const Verdict model = model_verdict(p, a, variant);
  if (full_decided) {
    EXPECT_EQ(model, full) << label << " at a = " << a;
  }
}

using test::random_design;

/// The eigenvalues of the 14 x 14 companion matrix of lambda^2 M' + lambda D' + S'.
ComplexStateVector pencil_eigenvalues(const SymmetricSecondOrder& s) {
  StateMatrix C = StateMatrix::Zero();
  for (int i = 0; i < kNumDof; ++i) {
    for (int j = 0; j < kNumDof; ++j) C(i, kNumDof + j) = -s.S(i, j) / s.mass(i);
    C(i, i) = -s.damping(i) / s.mass(i);
    C(kNumDof + i, i) = 1.0;
  }
  return Eigen::EigenSolver<StateMatrix>(C, false).eigenvalues();
}

TEST(EnergyVerdict, TheSymmetricPencilHasTheEigenvaluesOfA) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const LiftParameters p = random_design(rng);
    for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      for (double a : {p.a0, 0.5 * p.a0}) {
        const std::optional<SymmetricSecondOrder> s = symmetric_form_of(p, a, variant);
        ASSERT_TRUE(s) << "random " << k;
        EXPECT_TRUE(s->S.isApprox(s->S.transpose(), 0.0)) << "S' symmetric";
        EXPECT_TRUE((s->mass.array() > 0.0).all() && (s->damping.array() >= 0.0).all());
        EXPECT_EQ(s->damping(static_cast<int>(Dof::kTheta)), 0.0) << "the sloshing coordinate has no damper";
        const ComplexStateVector mine = pencil_eigenvalues(*s);
        const ComplexStateVector theirs =
            Eigen::EigenSolver<StateMatrix>(state_matrix(p, a, variant), false).eigenvalues();
        const double largest = theirs.cwiseAbs().maxCoeff();
        // Each eigenvalue of the pencil is one of A's and each of A's one of the pencil's, to rounding.
        for (int i = 0; i < kNumStates; ++i) {
          EXPECT_LT((theirs.array() - mine(i)).abs().minCoeff(), 1e-9 * largest)
              << "random " << k << " " << i;
          EXPECT_LT((mine.array() - theirs(i)).abs().minCoeff(), 1e-9 * largest)
              << "random " << k << " " << i;
        }
      }
    }
  }
}

TEST(EnergyVerdict, TheErrorBoundsContainTheLongDoubleStiffness) {
  // S' from the model in long double (rounding 2^-64) lies within the bounds of the double one.
  std::mt19937_64 rng(9);
  for (int k = 0; k < 100; ++k) {
    const LiftParameters p = random_design(rng);
    for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      const std::optional<SymmetricSecondOrder> s = symmetric_form_of(p, p.a0, variant);
      ASSERT_TRUE(s);
      const auto l = assemble_model(convert_inputs<long double>(model_inputs(p)),
                                    static_cast<long double>(p.a0), variant);
      constexpr auto al = static_cast<std::size_t>(Dof::kAlpha), th = static_cast<std::size_t>(Dof::kTheta);
      for (std::size_t i = 0; i < 7; ++i) {
        for (std::size_t j = 0; j < 7; ++j) {
          long double exact = i == th || j == th ? 0.0L : l.S[i][j];
          if ((i == al || i == th) && (j == al || j == th)) exact = l.S[al][th];
          if (i == al && j == al) exact = l.S[al][al] + l.S[al][th];
          const auto ei = static_cast<int>(i), ej = static_cast<int>(j);
          EXPECT_LE(std::abs(exact - static_cast<long double>(s->S(ei, ej))),
                    static_cast<long double>(s->S_error(ei, ej)) + 1e-18L * std::abs(exact))
              << "random " << k << " S'(" << i << ", " << j << ")";
          EXPECT_LE(s->S_error(ei, ej), 1e-14 * std::abs(s->S(ei, ej)) + 1e-300) << "a bound of useful size";
        }
      }
    }
  }
}

TEST(EnergyVerdict, PervasivenessFindsTheUndampedModes) {
  const LiftParameters p = test::goupitan();
  auto pervasive = [&](double g1, double g2, double g3, ModelVariant variant) {
    LiftParameters q = p;
    q.gamma1 = g1 * p.gamma1;
    q.gamma2 = g2 * p.gamma2;
    q.gamma3 = g3 * p.gamma3;
    const std::optional<SymmetricSecondOrder> s = symmetric_form_of(q, p.a0, variant);
    EXPECT_TRUE(s);
    return s && damping_is_pervasive(*s);
  };
  for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
    EXPECT_TRUE(pervasive(1, 1, 1, variant));
    EXPECT_TRUE(pervasive(1, 0, 1, variant));  // X08: the rope arm couples the pitch to the hoists
    EXPECT_TRUE(pervasive(0, 1, 1, variant));  // the counterweight ropes couple the hoists to y2, y3
    // The symmetric hoist-and-heave mode (phi1 = phi2, y2 = y3, no pitch) is undamped when gamma1 =
    // gamma3 = 0 (X28), and nothing is damped in the undamped model: marginal, by the spectral path too.
    EXPECT_FALSE(pervasive(0, 1, 0, variant));
    EXPECT_FALSE(pervasive(0, 0, 0, variant));
    LiftParameters q = p;
    q.gamma1 = q.gamma3 = 0.0;
    EXPECT_EQ(full_verdict(q, p.a0, variant), Verdict::kMarginal);
    EXPECT_EQ(energy_verdict(model_inputs(q), p.a0, variant), std::nullopt);
  }
  EXPECT_TRUE(pervasive(0, 0, 1, ModelVariant::kEq12));  // X16
}

TEST(EnergyVerdict, AgreesWithTheSpectralVerdictOnRandomDesigns) {
  std::mt19937_64 rng(2024);
  Tally damped, partly, undamped;
  for (int k = 0; k < 300; ++k) {
    const LiftParameters p = random_design(rng);
    const LiftParameters q = test::partly_damped(p, k);
    const std::string label = "random " + std::to_string(k);
    const ModelVariant variant = k % 2 == 0 ? ModelVariant::kEq12 : ModelVariant::kAppendixA;
    const double a_s = a_cr_static(p).a_cr;
    for (double a : {p.a0, 0.2 * p.a0, 0.5 * p.a0, 2.0 * p.a0, 0.999 * a_s, 1.001 * a_s}) {
      compare(p, a, variant, damped, label, /*must_decide=*/true);
      compare(q, a, variant, partly, label + " partly damped", false);
    }
    if (k % 10 == 0) compare(p.undamped(), p.a0, variant, undamped, label + " undamped", false);
  }
  EXPECT_EQ(damped.decided, damped.total) << "every fully damped design away from the boundary";
  EXPECT_GT(partly.decided, partly.total / 3) << partly.decided << " of " << partly.total;
  EXPECT_EQ(undamped.decided, 0);
  RecordProperty("partly_damped", partly.total);
  RecordProperty("partly_damped_decided", partly.decided);
  RecordProperty("partly_damped_spectral_decided", partly.spectral_decided);
  RecordProperty("partly_damped_only_spectral", partly.only_spectral);
  RecordProperty("partly_damped_only_energy", partly.only_energy);
  RecordProperty("damped_only_energy", damped.only_energy);
}

TEST(EnergyVerdict, TheBundledLiftsTheirVariantsAndModalDamping) {
  Tally t;
  for (const LiftRecord& r : test::bundled_lifts().lifts) {
    const LiftParameters& p = r.parameters;
    for (ModelVariant variant : {ModelVariant::kEq12, ModelVariant::kAppendixA}) {
      for (double a : {p.a0, 0.5 * p.a0, 0.1 * p.a0, 10.0 * p.a0}) {
        compare(p, a, variant, t, p.name, true);
        compare(p.undamped(), a, variant, t, p.name + " undamped", false);
        for (double zeta : {1e-3, 0.05, 0.3})
          compare(with_modal_damping(p, zeta), a, variant, t, p.name + " zeta " + std::to_string(zeta), true);
      }
    }
    // K, C or Cs far from the data: Cs x 1e-6 < Js 10 g h / L^2 makes M' indefinite (no energy verdict).
    for (const char* field : {"K", "C", "Cs"}) {
      for (int e = -6; e <= 6; e += 2) {
        LiftParameters q = p;
        set_parameter_value(q, field, parameter_value(q, field) * std::pow(10.0, e));
        compare(q, q.a0, ModelVariant::kEq12, t, p.name + " " + field + " x 1e" + std::to_string(e), false);
      }
    }
  }
  for (const LiftRecord& r : test::partly_damped_designs().lifts)
    compare(r.parameters, r.parameters.a0, ModelVariant::kEq12, t, r.parameters.name, false);
  EXPECT_GT(t.decided, t.total / 2);
  RecordProperty("total", t.total);
  RecordProperty("decided", t.decided);
  RecordProperty("spectral_decided", t.spectral_decided);
  RecordProperty("only_energy", t.only_energy);
  RecordProperty("only_spectral", t.only_spectral);
}

TEST(EnergyVerdict, TheBoundaryOfStability) {
  // A relative 1e-12 to 1e-6 either side of the static root the energy verdict decides (unstable below,
  // stable above), in agreement with the spectral verdict where that decides; at the root itself (det S =
  // 0 to rounding) it does not decide.
  std::mt19937_64 rng(77);
  Tally near;
  for (int k = 0; k < 40; ++k) {
    const LiftParameters p = random_design(rng);
    const std::string label = "random " + std::to_string(k);
    const CriticalDistance c = a_cr_static(p);
    ASSERT_EQ(c.status, CriticalStatus::kFound);
    EXPECT_EQ(energy_verdict(model_inputs(p), c.a_cr, ModelVariant::kEq12), std::nullopt) << label;
    for (double d : {-1e-6, -1e-9, -1e-12, 1e-12, 1e-9, 1e-6})
      compare(p, c.a_cr * (1.0 + d), ModelVariant::kEq12, near, label, false);
    EXPECT_EQ(energy_verdict(model_inputs(p), c.a_cr * (1.0 - 1e-9), ModelVariant::kEq12), Verdict::kUnstable)
        << label;
    EXPECT_EQ(energy_verdict(model_inputs(p), c.a_cr * (1.0 + 1e-9), ModelVariant::kEq12), Verdict::kStable)
        << label;
  }
  EXPECT_EQ(near.decided, near.total);
  RecordProperty("near_spectral_decided", near.spectral_decided);
}

TEST(EnergyVerdict, LeavesNonFiniteAndMalformedInputsToTheSpectralPath) {
  ModelInputs<double> x = model_inputs(test::goupitan());
  x.K = std::numeric_limits<double>::infinity();
  EXPECT_EQ(energy_verdict(x, 30.0, ModelVariant::kEq12), std::nullopt);
  x = model_inputs(test::goupitan());
  x.m1 = -1.0;  // M not positive
  EXPECT_EQ(energy_verdict(x, 30.0, ModelVariant::kEq12), std::nullopt);
  x = model_inputs(test::goupitan());
  x.gamma2 = -1.0;  // D not >= 0
  EXPECT_EQ(energy_verdict(x, 30.0, ModelVariant::kEq12), std::nullopt);
  EXPECT_THROW(model_verdict(test::goupitan(), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
