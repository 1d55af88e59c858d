#pragma once
/// \file report.hpp
/// Umbrella header of the report layer: the reproduction report (docs/reproduction.md) from text
/// templates and the papers' published values. Uses every other layer; none uses it.

#include "liftdyn/report/published_values.hpp"
#include "liftdyn/report/reproduction_report.hpp"
#include "liftdyn/report/text_template.hpp"
