// Reads the installed lifts file and prints the critical distance of GouPitan2 (exit 0 when found).
#include <cstdio>
#include <liftdyn/liftdyn.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const liftdyn::LiftTable table = liftdyn::read_lift_table(argv[1]);
  const liftdyn::CriticalDistance c = liftdyn::a_cr_static(table.find("GouPitan2").parameters);
  std::printf("%s\n", c.message.c_str());
  return c.status == liftdyn::CriticalStatus::kFound ? 0 : 1;
}
