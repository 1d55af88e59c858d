#pragma once
/// \file report.hpp
/// Umbrella header of the report layer: the reproduction report (docs/reproduction.md) from text
/// templates and the papers' published values, and the batch check of a lifts file (every critical
/// distance of each lift beside its published values). Uses every library layer; only the program and the
/// Python bindings use it.

#include "liftdyn/report/batch.hpp"
#include "liftdyn/report/published_values.hpp"
#include "liftdyn/report/reproduction_report.hpp"
#include "liftdyn/report/text_template.hpp"
