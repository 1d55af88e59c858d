#pragma once
/// \file global_sensitivity.hpp
/// Sobol indices of the critical distance over the uncertain inputs of an uncertainty problem
/// (uncertainty.hpp): the generic estimators of numerics/sobol.hpp with the lift as the model. Uniform
/// u_k of a row maps to input k by its (truncated) distribution; the model value is the chosen
/// criterion's a_cr, and a row where some evaluation has no a_cr is excluded and counted.

#include <cstdint>
#include <string>
#include <vector>

#include "liftdyn/field_table.hpp"
#include "liftdyn/numerics/progress.hpp"
#include "liftdyn/numerics/sobol.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {

/// The Sobol plan of a problem: N = problem.samples, k = number of inputs, the problem's seed,
/// reference = a_cr of the nominal lift, resolution = 1e-13 of it (the criteria's relative accuracy).
numerics::SobolPlan sobol_plan(const UncertaintyProblem& problem, int bootstrap);

/// Blocks [first, end) of the plan on `threads` threads (0 = all cores), in block order. `progress`
/// counts their base rows (each k + 2 model evaluations); it changes nothing in the sums.
std::vector<numerics::SobolBlockSums> run_sobol_blocks(const UncertaintyProblem& problem,
                                                       const numerics::SobolPlan& plan, std::uint64_t first,
                                                       std::uint64_t end, int threads,
                                                       const numerics::Progress& progress = {});

/// Model evaluations of the study: N (k + 2), every row of A, B and the k matrices A_B^(i).
std::uint64_t sobol_model_evaluations(const UncertaintyProblem& problem);

/// Why the study has no result at all, "all 500 rows failed: no row has an a_cr at all of its 4 points",
/// when no row has a value (result.rows == 0); empty otherwise (a result without indices says why in its
/// status and message).
std::string sobol_failure(const UncertaintyProblem& problem, const numerics::SobolResult& result);

/// The scalars of a Sobol result of a_cr (`sobol`): rows, excluded_rows (rows without a value), mean
/// [m] and variance [m^2] of a_cr (nothing unless the status is ok), status (the result's message:
/// "ok" or why there are no indices).
template <>
const FieldTable<numerics::SobolResult>& field_table<numerics::SobolResult>();

/// One row of `sobol`'s indices table: the first-order and total index of one input.
struct SobolIndexRow {
  std::string parameter;  ///< The input's name (model_input_name()).
  /// The indices [-]; without indices (the result not ok) each estimate is NaN, its interval empty and
  /// its status the result's message.
  numerics::SobolIndex first, total;
};

/// The rows of the result, one per input of the problem in its order.
std::vector<SobolIndexRow> sobol_index_rows(const UncertaintyProblem& problem,
                                            const numerics::SobolResult& result);

/// The columns of the indices table: parameter, then for S1 (first-order) and ST (total) the estimate,
/// the 95 % interval's ends [-] (nothing when the status says why) and the status: S1, S1_ci95_lower,
/// S1_ci95_upper, S1_status, ST, ST_ci95_lower, ST_ci95_upper, ST_status.
template <>
const FieldTable<SobolIndexRow>& field_table<SobolIndexRow>();

}  // namespace liftdyn
