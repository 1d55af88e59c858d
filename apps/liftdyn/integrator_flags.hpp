#pragma once
/// \file integrator_flags.hpp
/// The integrator options shared by `simulate`, `critical --method time` and `batch`:
/// --integrator rk45|cvode|exact, --rtol, --atol, --cvode-method bdf|adams.

#include <CLI/CLI.hpp>
#include <string>

#include "liftdyn/shiplift/integrator.hpp"

namespace liftdyn::cli {

struct IntegratorFlags {
  std::string integrator;
  double rtol = numerics::Rk45Options{}.rtol;  ///< RK45 and CVODE relative tolerance (their Options structs)
  double atol = numerics::Rk45Options{}.atol;  ///< RK45 and CVODE absolute tolerance
  std::string cvode_method = enum_name(CvodeOptions{}.method);

  /// The library options these flags select.
  IntegratorOptions options() const;
};

/// Adds the flags to `command`; `default_kind` is the --integrator default.
void add_integrator_flags(CLI::App* command, IntegratorFlags& flags, IntegratorKind default_kind);

}  // namespace liftdyn::cli
