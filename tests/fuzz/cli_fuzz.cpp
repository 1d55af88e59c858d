// libFuzzer harness of the command line: the input is the argument list, one argument per line, and
// is passed to the program's own entry liftdyn::cli::run() (apps/liftdyn/main.cpp) with standard input
// and output on /dev/null. Every command, its parser and its computation are reached; an exception
// escaping run(), a crash, a leak or a hang is a finding (run() itself turns every error into an exit
// code and one line on stderr).
#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../../apps/liftdyn/commands.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const int null = open("/dev/null", O_RDWR);
  dup2(null, 0);
  dup2(null, 1);
  close(null);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> arguments{"liftdyn"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      arguments.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty()) arguments.push_back(current);
  if (arguments.size() > 64) return 0;  // far more than any command takes
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int code = liftdyn::cli::run(static_cast<int>(arguments.size()), argv.data());
  if (code != 0 && code != 2 && code != 3) __builtin_trap();  // the documented exit codes only
  return 0;
}
