#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {}  // namespace liftdyn
