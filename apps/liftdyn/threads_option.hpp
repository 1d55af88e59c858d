#pragma once
/// \file threads_option.hpp
/// --threads T of the parallel commands (coeff-min, coeff-curve, sweep, root-locus): the number of
/// threads, 0 for all cores. The output does not depend on it.

#include <CLI/CLI.hpp>

#include "options.hpp"

namespace liftdyn::cli {

inline void add_threads_option(CLI::App* command, int& threads) {
  threads = 0;
  command
      ->add_option("--threads", threads,
                   "threads, an integer >= 0 (0 = all cores); the output does not depend on it")
      ->check(integer_at_least(0));
}

}  // namespace liftdyn::cli
