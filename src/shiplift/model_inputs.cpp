#include "liftdyn/shiplift/model_inputs.hpp"

#include <cstring>

namespace liftdyn {
namespace {

constexpr const char* kNames[kNumModelInputs] = {"a0", "L",  "h",  "m1",     "m2",     "J1",
                                                 "J2", "J3", "Js", "Cs",     "K",      "C",
                                                 "R",  "t1", "t2", "gamma1", "gamma2", "gamma3"};
}  // namespace

const char* model_input_name(int k) { return kNames[k]; }

int model_input_index(const char* name) {
  for (int k = 0; k < kNumModelInputs; ++k) {
    if (std::strcmp(name, kNames[k]) == 0) return k;
  }
  return -1;
}

bool model_input_may_be_zero(int k) {
  return ParameterField(kNames[k]).range() == ParameterRange::kNonNegative;
}

ModelInputs<double> model_inputs(const LiftParameters& p) {
  return {p.a0, p.L, p.h, p.m1, p.m2, p.J1, p.J2,     p.J3,     p.Js,
          p.Cs, p.K, p.C, p.R,  p.t1, p.t2, p.gamma1, p.gamma2, p.gamma3};
}

LiftParameters with_model_inputs(const LiftParameters& base, const ModelInputs<double>& x) {
  LiftParameters p = base;
  p.a0 = x.a0;
  p.L = x.L;
  p.h = x.h;
  p.m1 = x.m1;
  p.m2 = x.m2;
  p.J1 = x.J1;
  p.J2 = x.J2;
  p.J3 = x.J3;
  p.Js = x.Js;
  p.Cs = x.Cs;
  p.K = x.K;
  p.C = x.C;
  p.R = x.R;
  p.t1 = x.t1;
  p.t2 = x.t2;
  p.gamma1 = x.gamma1;
  p.gamma2 = x.gamma2;
  p.gamma3 = x.gamma3;
  return p;
}

}  // namespace liftdyn
