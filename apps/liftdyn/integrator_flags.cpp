#include "integrator_flags.hpp"

#include "options.hpp"

namespace liftdyn::cli {

IntegratorOptions IntegratorFlags::options() const {
  IntegratorOptions options;
  options.kind = parse_enum<IntegratorKind>(integrator);
  options.rk45.rtol = options.cvode.rtol = rtol;
  options.rk45.atol = options.cvode.atol = atol;
  options.cvode.method = parse_enum<CvodeMethod>(cvode_method);
  return options;
}

void add_integrator_flags(CLI::App* command, IntegratorFlags& flags, IntegratorKind default_kind) {
  flags.integrator = enum_name(default_kind);
  command
      ->add_option("--integrator", flags.integrator,
                   "rk45 (Dormand-Prince), cvode (SUNDIALS) or exact (exp(A h))")
      ->check(CLI::IsMember(enum_name_list<IntegratorKind>()))
      ->capture_default_str();
  command->add_option("--rtol", flags.rtol, "relative tolerance of rk45 and cvode")
      ->check(positive_finite())
      ->capture_default_str();
  command->add_option("--atol", flags.atol, "absolute tolerance of rk45 and cvode [state units]")
      ->check(positive_finite())
      ->capture_default_str();
  command->add_option("--cvode-method", flags.cvode_method, "CVODE family: bdf or adams")
      ->check(CLI::IsMember(enum_name_list<CvodeMethod>()))
      ->capture_default_str();
}

}  // namespace liftdyn::cli
