#include "liftdyn/shiplift/model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "internal/argument_checks.hpp"

namespace liftdyn {

SecondOrderSystem assemble_second_order(const LiftParameters& p, double a, ModelVariant variant) {
  p.validate();
  detail::require_positive("a", a);
  const SecondOrderArrays<double> arrays = assemble_model(model_inputs(p), a, variant);
  SecondOrderSystem s;
  for (int i = 0; i < kNumDof; ++i) {
    for (int j = 0; j < kNumDof; ++j) {
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      s.M(i, j) = arrays.M[ui][uj];
      s.D(i, j) = arrays.D[ui][uj];
      s.S(i, j) = arrays.S[ui][uj];
    }
  }
  if (!s.S.allFinite() || !s.D.allFinite() || !s.M.allFinite()) {
    throw std::invalid_argument(
        fmt::format("a = {:g} m makes the model matrices overflow (non-finite entries)", a));
  }
  return s;
}

StateMatrix state_matrix(const SecondOrderSystem& system) {
  SecondOrderArrays<double> arrays;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kNumDof); ++i) {
    for (std::size_t j = 0; j < static_cast<std::size_t>(kNumDof); ++j) {
      const auto ei = static_cast<Eigen::Index>(i), ej = static_cast<Eigen::Index>(j);
      arrays.M[i][j] = system.M(ei, ej);
      arrays.D[i][j] = system.D(ei, ej);
      arrays.S[i][j] = system.S(ei, ej);
    }
  }
  const auto a = state_matrix_of(arrays);
  StateMatrix A;
  for (int i = 0; i < kNumStates; ++i) {
    for (int j = 0; j < kNumStates; ++j)
      A(i, j) = a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  return A;
}

StateMatrix state_matrix(const LiftParameters& p, double a, ModelVariant variant) {
  return state_matrix(assemble_second_order(p, a, variant));
}

}  // namespace liftdyn
