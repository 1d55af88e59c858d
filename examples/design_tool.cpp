// A small design tool on the installed liftdyn package: for one lift of a lifts file, the critical
// distance a_cr [m] (det S(a) = 0 and max Re(lambda) = 0, paper 1) and the safety factor n = a0 / a_cr
// as the rope stiffness K is scaled. Build: find_package(liftdyn CONFIG) (see examples/CMakeLists.txt).
//   design_tool LIFTS.csv LIFT [K-factor ...]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <liftdyn/liftdyn.hpp>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: design_tool LIFTS.csv LIFT [K-factor ...]\n");
    return 2;
  }
  try {
    const liftdyn::LiftParameters base = liftdyn::read_lift_table(argv[1]).find(argv[2]).parameters;
    std::vector<double> factors;
    for (int i = 3; i < argc; ++i) factors.push_back(std::atof(argv[i]));
    if (factors.empty()) factors.push_back(1.0);
    std::printf("K_factor,K,a_cr_static,a_cr_eigen,n_eigen\n");
    for (const double factor : factors) {
      liftdyn::LiftParameters p = base;
      p.K *= factor;
      const liftdyn::CriticalDistance s = liftdyn::a_cr_static(p);
      const liftdyn::CriticalDistance e = liftdyn::a_cr_eigen(p);
      if (!s.value() || !e.value()) {
        std::fprintf(stderr, "design_tool: K factor %g: %s; %s\n", factor, s.message.c_str(),
                     e.message.c_str());
        return 3;
      }
      std::printf("%g,%.17g,%.17g,%.17g,%.17g\n", factor, p.K, s.a_cr, e.a_cr,
                  liftdyn::safety_factor(p.a0, e.a_cr));
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "design_tool: %s\n", error.what());
    return 2;
  }
  return 0;
}
