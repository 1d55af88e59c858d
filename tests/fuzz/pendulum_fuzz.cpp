// libFuzzer harness of the pendulum inputs (crane/manoeuvre.hpp): task, method, L, V, T and u_max
// from the input bytes (any doubles, including inf, nan, subnormals and 1e308). A refusal must be
// std::invalid_argument; a plan that is not usable must say so in its status (require_planned() turns
// it into that refusal); a summary that overflows must say so (ManoeuvreSummary::finite(), which the
// command line refuses); a usable plan with a finite summary must give a residual sway that is a
// number. Any other exception, a crash, a sanitizer report, a leak or a hang is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "liftdyn/crane/manoeuvre.hpp"

namespace {

double take_double(const std::uint8_t*& data, std::size_t& size) {
  double v = 0.0;
  if (size >= sizeof v) {
    std::memcpy(&v, data, sizeof v);
    data += sizeof v;
    size -= sizeof v;
  }
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace liftdyn::crane;
  if (size < 2) return 0;
  ManoeuvreRequest request;
  request.task = data[0] & 1 ? Task::kAccelerate : Task::kBrake;
  request.method = kAllMethods[data[1] % (sizeof kAllMethods / sizeof kAllMethods[0])];
  const bool with_u_max = data[1] & 0x80;
  data += 2;
  size -= 2;
  request.pendulum.L = take_double(data, size);
  request.V = take_double(data, size);
  request.T = take_double(data, size);
  if (with_u_max) request.u_max = take_double(data, size);
  const double length_error = take_double(data, size);
  try {
    const Manoeuvre m = plan_manoeuvre(request);
    require_planned(m);
    const ManoeuvreSummary s = summarize(m, TrolleyData{});
    if (!s.finite()) return 0;  // extreme L or V: the summary says it overflowed
    if (std::isfinite(length_error) && length_error > -1.0) {
      const double residual = residual_sway(m, length_error);
      if (std::isnan(residual)) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
