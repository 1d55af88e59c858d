#pragma once
/// \file reproduction_report.hpp
/// The reproduction report docs/reproduction.md: every published number of paper 1 (Table 1, Eq. 20,
/// Eqs. 22, Sec. 3.1 extrema and quadratics, Secs. 3.2-3.4, Sec. 4) and of paper 2 (Tables 1-2, the
/// costs of Eq. 8), the engine's value beside it, the deviation and the reason. The text is the
/// templates docs/report/*.md.in (embedded at build time); every number in it is computed here from
/// the bundled lifts file (lift_data.hpp) and the published values (published_values.hpp).

#include <string>

namespace liftdyn::report {

/// The whole report as Markdown. Deterministic: the same bytes for the same engine and data (the
/// sections run in parallel on disjoint outputs). Takes a few seconds (time-domain bisections with
/// three integrators on every bundled lift).
std::string reproduction_report();

}  // namespace liftdyn::report
