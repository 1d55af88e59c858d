#pragma once
/// \file shiplift.hpp
/// Umbrella header of the ship-lift layer (paper 1): parameters, model, stability, critical distances,
/// time domain, optimisation and parameter studies.

#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/critical_status.hpp"
#include "liftdyn/shiplift/cvode_integrator.hpp"
#include "liftdyn/shiplift/design_batch.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"
#include "liftdyn/shiplift/divergence.hpp"
#include "liftdyn/shiplift/energy_verdict.hpp"
#include "liftdyn/shiplift/exact_propagator.hpp"
#include "liftdyn/shiplift/frequency_response.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/integrator.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/lti_problem.hpp"
#include "liftdyn/shiplift/modal_damping.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/root_locus.hpp"
#include "liftdyn/shiplift/simulation.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/state_space.hpp"
#include "liftdyn/shiplift/sweep.hpp"
#include "liftdyn/shiplift/types.hpp"
