#pragma once
/// \file numerics.hpp
/// Umbrella header of the general numerics layer (namespace liftdyn::numerics): integrators, root
/// finding, box search, eigenvalues, shooting, parallel loops and their progress reports. It includes
/// nothing of the ship lift or the crane.

#include "liftdyn/numerics/box_search.hpp"
#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/hessenberg_qr.hpp"
#include "liftdyn/numerics/integration_summary.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/numerics/progress.hpp"
#include "liftdyn/numerics/rk45.hpp"
#include "liftdyn/numerics/rk45_options.hpp"
#include "liftdyn/numerics/root_finding.hpp"
#include "liftdyn/numerics/shooting.hpp"
#include "liftdyn/numerics/work_limits.hpp"
