#pragma once
/// \file liftdyn.hpp
/// Umbrella header of the liftdyn engine.

#include "liftdyn/batch.hpp"
#include "liftdyn/crane.hpp"
#include "liftdyn/critical_distance.hpp"
#include "liftdyn/hessenberg_qr.hpp"
#include "liftdyn/design_formulas.hpp"
#include "liftdyn/lift_data.hpp"
#include "liftdyn/lift_parameters.hpp"
#include "liftdyn/model.hpp"
#include "liftdyn/root_finding.hpp"
#include "liftdyn/stability.hpp"
#include "liftdyn/types.hpp"
