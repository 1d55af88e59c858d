#pragma once
/// \file crane.hpp
/// Umbrella header of the crane module (paper 2: trolley and constant-length pendulum).

#include "liftdyn/crane/comparison.hpp"
#include "liftdyn/crane/damping.hpp"
#include "liftdyn/crane/manoeuvre.hpp"
#include "liftdyn/crane/optimal.hpp"
#include "liftdyn/crane/pendulum.hpp"
#include "liftdyn/crane/studies.hpp"
