// libFuzzer harness of the lifts reader (io/lift_data.hpp): any bytes are a lifts file. A malformed
// file must give LiftDataError; any other exception, a crash, a leak or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "liftdyn/io/lift_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const liftdyn::LiftTable table = liftdyn::parse_lift_table(in, "fuzz.csv");
    // Every row the reader returns is a valid lift that can be found again by its name.
    for (const auto& record : table.lifts) {
      record.parameters.validate();
      if (&table.find(record.parameters.name) != &record) __builtin_trap();
    }
  } catch (const liftdyn::LiftDataError&) {
  }
  return 0;
}
