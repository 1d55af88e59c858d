// Writes data/synthetic_accelerogram.csv to stdout: synthetic_accelerogram() with its defaults
// (shiplift/synthetic_accelerogram.hpp), every number printed round-trip, so reading the file back
// gives the library's record exactly. The test data.synthetic_accelerogram_reproduces runs it and
// compares its output with the committed file.
#include <fmt/format.h>

#include <cstdio>

#include "liftdyn/shiplift/synthetic_accelerogram.hpp"

int main() {
  const liftdyn::SyntheticAccelerogramOptions o;
  const liftdyn::LoadRecord r = liftdyn::synthetic_accelerogram(o);
  fmt::print(
      "# Synthetic longitudinal ground acceleration [m/s^2] (docs/model.md, \"Forced response\"):\n"
      "# Kanai-Tajimi filtered white noise, omega_g = {} rad/s, zeta_g = {}, S0 = {} m^2/s^3 (two-sided,\n"
      "# per rad/s), times the envelope of Jennings, Housner & Tsai (1968) with t1 = {} s, t2 = {} s,\n"
      "# c = {} 1/s; {} s at {} Hz, seed {}. Written by data/make_synthetic_accelerogram.cpp.\n"
      "t,value\n",
      o.spectrum.omega_g, o.spectrum.zeta_g, o.spectrum.S0, o.envelope.rise, o.envelope.strong_end,
      o.envelope.decay, o.duration, o.sample_rate, o.seed);
  for (std::size_t k = 0; k < r.t.size(); ++k) fmt::print("{},{}\n", r.t[k], r.value[k]);
  return std::fflush(stdout) == 0 ? 0 : 1;
}
