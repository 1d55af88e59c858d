#pragma once
/// \file liftdyn.hpp
/// Umbrella header of the liftdyn engine: every layer. Layers: numerics (general, knows no physics),
/// shiplift (paper 1), crane (paper 2), io (files), report (the reproduction report). See docs/design.md.

#include "liftdyn/constants.hpp"
#include "liftdyn/crane.hpp"
#include "liftdyn/field_table.hpp"
#include "liftdyn/io.hpp"
#include "liftdyn/numerics.hpp"
#include "liftdyn/report.hpp"
#include "liftdyn/shiplift.hpp"
#include "liftdyn/version.hpp"
