// libFuzzer harness of the uncertainty-spec reader (io/uncertainty_spec.hpp): any bytes are a spec. A
// malformed spec must give UncertaintySpecError; any other exception, a crash, a leak or a hang is a
// finding. Every input it returns is a model input with a distribution that has probability where the
// input is valid.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "liftdyn/io/uncertainty_spec.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    for (const liftdyn::UncertainInput& input : liftdyn::parse_uncertainty_spec(in, "fuzz.csv")) {
      if (input.input < 0 || input.input >= liftdyn::kNumModelInputs) __builtin_trap();
      const double lower =
          liftdyn::model_input_may_be_zero(input.input) ? 0.0 : std::numeric_limits<double>::min();
      (void)input.distribution.truncated(lower, std::numeric_limits<double>::infinity());  // must not throw
    }
  } catch (const liftdyn::UncertaintySpecError&) {
  }
  return 0;
}
