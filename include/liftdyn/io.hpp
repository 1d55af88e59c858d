#pragma once
/// \file io.hpp
/// Umbrella header of the input layer: reading lifts files.

#include "liftdyn/io/lift_data.hpp"
