#pragma once
/// \file model_inputs.hpp
/// The 18 numeric inputs of paper 1's model (the required numeric columns of the lifts file) as one
/// struct templated on the scalar type, so the model assembly (model_assembly.hpp) and the design
/// formulas run on double, long double, std::complex<double> (complex step) and numerics::Dual<N>
/// (forward AD) alike. Units and meaning as in LiftParameters (lift_parameters.hpp).

#include <array>

#include "liftdyn/shiplift/lift_parameters.hpp"

namespace liftdyn {

/// Number of numeric model inputs: a0, L, h, m1, m2, J1, J2, J3, Js, Cs, K, C, R, t1, t2, gamma1..3.
inline constexpr int kNumModelInputs = 18;

template <class T>
struct ModelInputs {
  T a0, L, h, m1, m2, J1, J2, J3, Js, Cs, K, C, R, t1, t2, gamma1, gamma2, gamma3;

  /// Input k in the order of the lifts file's columns (model_input_name(k)).
  T& operator[](int k) { return this->*members()[static_cast<std::size_t>(k)]; }
  const T& operator[](int k) const { return this->*members()[static_cast<std::size_t>(k)]; }

 private:
  static const std::array<T ModelInputs::*, kNumModelInputs>& members() {
    static const std::array<T ModelInputs::*, kNumModelInputs> m = {
        &ModelInputs::a0,     &ModelInputs::L,      &ModelInputs::h,     &ModelInputs::m1, &ModelInputs::m2,
        &ModelInputs::J1,     &ModelInputs::J2,     &ModelInputs::J3,    &ModelInputs::Js, &ModelInputs::Cs,
        &ModelInputs::K,      &ModelInputs::C,      &ModelInputs::R,     &ModelInputs::t1, &ModelInputs::t2,
        &ModelInputs::gamma1, &ModelInputs::gamma2, &ModelInputs::gamma3};
    return m;
  }
};

/// Column name of input k ("a0", ..., "gamma3"); k in [0, kNumModelInputs).
const char* model_input_name(int k);
/// Index of the input named `name`, or -1 when it is not one of the 18.
int model_input_index(const char* name);
/// True for the inputs that may be 0 (t1, t2, gamma1..3: ">= 0"); the others must be > 0.
bool model_input_may_be_zero(int k);

/// The 18 inputs of a lift.
ModelInputs<double> model_inputs(const LiftParameters& p);
/// `base` with its 18 inputs replaced by `x` (name and optional fields kept). Does not validate.
LiftParameters with_model_inputs(const LiftParameters& base, const ModelInputs<double>& x);

/// Every input converted to the scalar U (e.g. double -> long double).
template <class U, class T>
ModelInputs<U> convert_inputs(const ModelInputs<T>& x) {
  ModelInputs<U> y;
  for (int k = 0; k < kNumModelInputs; ++k) y[k] = U(x[k]);
  return y;
}

}  // namespace liftdyn
