// libFuzzer harness of the length-profile reader (io/length_profile_file.hpp): any bytes are a profile.
// A malformed profile must give std::invalid_argument; any other exception, a crash, a leak or a hang
// is a finding. A profile it returns gives a finite length > 0 everywhere.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "liftdyn/io/length_profile_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const liftdyn::crane::LengthProfile profile = liftdyn::parse_length_profile(in, "fuzz.csv");
    for (const double t : {-1.0, 0.0, profile.first_time(), profile.last_time(), 1e6}) {
      const double L = profile.length(t);
      if (!(std::isfinite(L) && L > 0.0)) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
