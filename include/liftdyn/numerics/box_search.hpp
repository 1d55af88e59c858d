#pragma once
/// \file box_search.hpp
/// Minimisation of a function on a box [lower, upper] in R^n, the pattern both searches of paper 1
/// use (Sec. 3.1 extremum search, Sec. 3.4 (H, d) design): a global pass with DIRECT-L (Gablonsky &
/// Kelley 2001; needs finite bounds) on a fixed evaluation budget, then a local polish from its best
/// point (BOBYQA for n >= 2, COBYLA for n = 1). Both run on the unit cube the box is mapped to, so
/// the tolerances are relative to the box size. NLopt is used behind this header (src/ only).

#include <functional>
#include <string>
#include <vector>

#include "liftdyn/enum_names.hpp"

namespace liftdyn::numerics {

/// Options of minimize_on_box(). Every pass has an evaluation budget (NLopt's maxeval).
struct BoxSearchOptions {
  int global_max_evaluations = 300;  ///< DIRECT-L budget, >= 10; the pass always ends on it.
  int local_max_evaluations = 300;   ///< Polish budget, >= 10.
  /// The polish stops when a step changes every scaled coordinate (x - lower) / (upper - lower) by
  /// less than this, > 0: 1e-10 leaves about six digits of a unit-cube coordinate unused.
  double x_tolerance = 1e-10;
};

/// Outcome of the local polish (the global pass ends on its budget by design).
enum class SearchStatus {
  kConverged,        ///< The polish met x_tolerance.
  kEvaluationLimit,  ///< The polish used its whole budget; `x` is the best point seen.
  kRoundoffLimited,  ///< NLopt stopped on round-off; `x` is usable (the best point seen).
  kFailed,           ///< NLopt reported an error or the objective was never finite.
};

/// What a search did: evaluations of each pass and NLopt's result codes as text.
struct SearchSummary {
  SearchStatus status = SearchStatus::kFailed;
  int global_evaluations = 0;
  int local_evaluations = 0;
  std::string global_result;  ///< NLopt's result name, e.g. "MAXEVAL_REACHED"
  std::string local_result;   ///< e.g. "XTOL_REACHED"
  /// One line for people: "converged after 300 + 41 evaluations (...)".
  std::string brief_report() const;
};

struct BoxMinimum {
  std::vector<double> x;  ///< The best point seen, inside [lower, upper].
  double f = 0.0;         ///< objective(x).
  SearchSummary summary;
};

/// Minimises objective(x) over lower <= x <= upper (same size n >= 1, finite, lower < upper).
/// A non-finite objective value counts as +infinity (a point DIRECT-L discards). Throws
/// std::invalid_argument for bad bounds or options. Deterministic: DIRECT-L and the polish use no
/// random numbers.
BoxMinimum minimize_on_box(const std::function<double(const std::vector<double>&)>& objective,
                           const std::vector<double>& lower, const std::vector<double>& upper,
                           const BoxSearchOptions& options = {});

}  // namespace liftdyn::numerics

namespace liftdyn {

/// Names of numerics::SearchStatus (enum_names.hpp).
template <>
struct EnumNames<numerics::SearchStatus> {
  static constexpr const char* kWhat = "search status";
  static constexpr std::array kEntries{
      std::pair{numerics::SearchStatus::kConverged, "converged"},
      std::pair{numerics::SearchStatus::kEvaluationLimit, "evaluation-limit"},
      std::pair{numerics::SearchStatus::kRoundoffLimited, "roundoff-limited"},
      std::pair{numerics::SearchStatus::kFailed, "failed"}};
};

}  // namespace liftdyn
