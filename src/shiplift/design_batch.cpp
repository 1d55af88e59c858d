#include "liftdyn/shiplift/design_batch.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/energy_verdict.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn {

void DesignColumns::add(const std::string& field, const ColumnView& column) {
  if (!is_parameter_name(field)) throw std::invalid_argument("designs: unknown field '" + field + "'");
  if (!columns_.empty() && column.size != size_) {
    throw std::invalid_argument("designs: columns of different lengths (" + std::to_string(size_) + " and " +
                                std::to_string(column.size) + ")");
  }
  const ParameterField f(field);
  const auto at = std::find_if(columns_.begin(), columns_.end(),
                               [&](const Column& c) { return c.field.position() >= f.position(); });
  if (at != columns_.end() && at->field.position() == f.position())
    throw std::invalid_argument("designs: field '" + field + "' given twice");
  columns_.insert(at, Column{column, f, model_input_index(field.c_str())});
  size_ = column.size;
}

void DesignColumns::require_complete() const {
  for (int k = 0; k < kNumModelInputs; ++k) {
    const auto has = [&](const Column& c) { return c.input == k; };
    if (std::none_of(columns_.begin(), columns_.end(), has))
      throw std::invalid_argument(std::string("designs: missing field '") + model_input_name(k) + "'");
  }
}

LiftParameters DesignColumns::design(std::size_t i) const {
  LiftParameters p;
  for (const Column& c : columns_) c.field.set(p, c.view[i]);
  return p;
}

void DesignColumns::read(std::size_t begin, std::size_t m, ModelInputs<double>* x, bool* valid) const {
  std::fill(valid, valid + m, true);
  for (const Column& c : columns_) {
    const ParameterRange range = c.field.range();
    for (std::size_t j = 0; j < m; ++j) {
      const double v = c.view[begin + j];
      valid[j] = valid[j] && range_violation(range, v) == nullptr;
      if (c.input >= 0) x[j][c.input] = v;
    }
  }
}

namespace {

/// Calls body(i, model inputs of design i) for every design i in range, kDesignBlock designs at a time
/// on `batch.threads` threads (the calling thread reports the progress); the threads stop when the
/// progress callback throws or past the lowest failure, then its exception or the failure is thrown:
/// the evaluation's exception, or the problem of the design out of range.
template <class Body>
void for_each_design(const DesignColumns& designs, const DesignBatchOptions& batch, const char* caller,
                     const Body& body) {
  designs.require_complete();
  const std::size_t n = designs.size();
  const std::size_t blocks = (n + kDesignBlock - 1) / kDesignBlock;
  const int threads = numerics::resolve_threads(batch.threads, blocks, caller);
  numerics::ProgressReporter progress(batch.progress, n);
  numerics::parallel_for_chunks(
      n, kDesignBlock, threads,
      [&](std::size_t begin, std::size_t end) {
        ModelInputs<double> x[kDesignBlock];
        bool valid[kDesignBlock];
        const std::size_t m = end - begin;
        designs.read(begin, m, x, valid);
        for (std::size_t j = 0; j < m; ++j) {
          const std::size_t i = begin + j;
          // read() and LiftParameters::first_problem() apply range_violation() to the same values, so
          // the design read() refused has a problem.
          if (!valid[j]) {
            throw std::invalid_argument("design " + std::to_string(i) + ": lift <unnamed>: " +
                                        designs.design(i).first_problem().value().describe());
          }
          try {
            body(i, x[j]);
          } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("design " + std::to_string(i) + ": " + e.what());
          }
        }
        progress.advance(m);
      },
      progress);
}

/// Design i as the batch evaluates it: undamped when asked.
LiftParameters evaluated_design(const DesignColumns& designs, std::size_t i,
                                const DesignBatchOptions& batch) {
  return batch.undamped ? designs.design(i).undamped() : designs.design(i);
}

void write_row(const CriticalDistanceColumns& out, std::size_t i, CriticalStatus status, double a_cr,
               int evaluations) {
  out.a_cr[i] = status == CriticalStatus::kFound ? a_cr : std::numeric_limits<double>::quiet_NaN();
  out.status[i] = static_cast<std::int8_t>(status);
  out.evaluations[i] = evaluations;
}

void require_one_a_per_design(const DesignColumns& designs, const ColumnView& a, const char* caller) {
  designs.require_complete();
  if (a.size != designs.size()) {
    throw std::invalid_argument(std::string(caller) + ": a must have one value per design (" +
                                std::to_string(designs.size()) + "), got " + std::to_string(a.size));
  }
}

}  // namespace

void a_cr_static_batch(const DesignColumns& designs, const CriticalDistanceOptions& options,
                       const DesignBatchOptions& batch, const CriticalDistanceColumns& out) {
  options.validate();
  // The gammas do not enter S: `undamped` changes nothing.
  for_each_design(designs, batch, "a_cr_static", [&](std::size_t i, const ModelInputs<double>& x) {
    const StaticCriticalDistance s = static_critical_distance(x, options.search.a_min, options.search.a_max);
    write_row(out, i, s.status, s.a_cr, 0);
  });
}

void a_cr_eigen_batch(const DesignColumns& designs, const CriticalDistanceOptions& options,
                      const DesignBatchOptions& batch, const CriticalDistanceColumns& out) {
  options.validate();
  for_each_design(designs, batch, "a_cr_eigen", [&](std::size_t i, const ModelInputs<double>& x) {
    // The static root of the damped and the undamped model are the same (the gammas do not enter S).
    const StaticCriticalDistance s = static_critical_distance(x, options.search.a_min, options.search.a_max);
    const CriticalDistance c = a_cr_eigen(evaluated_design(designs, i, batch), options, s);
    write_row(out, i, c.status, c.a_cr, c.evaluations);
  });
}

void spectral_abscissa_batch(const DesignColumns& designs, const ColumnView& a, ModelVariant variant,
                             const DesignBatchOptions& batch, double* out) {
  require_one_a_per_design(designs, a, "spectral_abscissa");
  for_each_design(designs, batch, "spectral_abscissa", [&](std::size_t i, const ModelInputs<double>&) {
    out[i] = spectral_abscissa(state_matrix(evaluated_design(designs, i, batch), a[i], variant));
  });
}

void stable_batch(const DesignColumns& designs, const ColumnView& a, ModelVariant variant,
                  const DesignBatchOptions& batch, TriState* out) {
  require_one_a_per_design(designs, a, "stable");
  for_each_design(designs, batch, "stable", [&](std::size_t i, const ModelInputs<double>&) {
    out[i] = is_stable(model_verdict(evaluated_design(designs, i, batch), a[i], variant));
  });
}

}  // namespace liftdyn
