#pragma once
/// \file liftdyn.hpp
/// Umbrella header of the liftdyn engine.

#include "liftdyn/batch.hpp"
#include "liftdyn/crane.hpp"
#include "liftdyn/critical_distance.hpp"
#include "liftdyn/cvode_integrator.hpp"
#include "liftdyn/design_formulas.hpp"
#include "liftdyn/divergence.hpp"
#include "liftdyn/exact_propagator.hpp"
#include "liftdyn/hessenberg_qr.hpp"
#include "liftdyn/integration_summary.hpp"
#include "liftdyn/integrator.hpp"
#include "liftdyn/lift_data.hpp"
#include "liftdyn/lift_parameters.hpp"
#include "liftdyn/lti_problem.hpp"
#include "liftdyn/model.hpp"
#include "liftdyn/rk45.hpp"
#include "liftdyn/root_finding.hpp"
#include "liftdyn/simulation.hpp"
#include "liftdyn/stability.hpp"
#include "liftdyn/types.hpp"
