#pragma once
/// \file design_batch.hpp
/// Many designs in one call: n designs given as columns (one array of doubles per numeric field of
/// LiftParameters, as NumPy holds them), checked by the ranges of LiftParameters::validate(), and the
/// criteria a_cr_static, a_cr_eigen, spectral_abscissa and the stable verdict evaluated over them by the
/// library's parallel loop (parallel_for.hpp). Each design's value is that of the scalar call on it, bit
/// for bit, whatever the number of threads. The Python module's vectorised calls are proxies of these.
///
/// The designs are read in blocks of kDesignBlock, column by column (one sequential pass over each
/// column's stretch), and the workers take the blocks in increasing order. Errors do not depend on the
/// threads either: the lowest design that is out of range, or whose evaluation throws, is reported.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "liftdyn/numerics/progress.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/lift_parameters.hpp"
#include "liftdyn/shiplift/model.hpp"
#include "liftdyn/shiplift/model_inputs.hpp"
#include "liftdyn/shiplift/stability.hpp"

namespace liftdyn {

/// Designs read (and evaluated) together: 23 columns x 256 doubles = 46 kB, in L2 while the block is
/// evaluated. Between two blocks a worker sees a cancellation or an earlier failure.
inline constexpr std::size_t kDesignBlock = 256;

/// `size` doubles at data, data + stride, data + 2 stride, ... (stride [bytes]; 0 repeats one value; no
/// alignment required): a column of a NumPy array or of a C array. Not owned.
struct ColumnView {
  const void* data = nullptr;
  std::ptrdiff_t stride = sizeof(double);  ///< [bytes]
  std::size_t size = 0;

  double operator[](std::size_t i) const {
    double v;
    std::memcpy(&v, static_cast<const char*>(data) + static_cast<std::ptrdiff_t>(i) * stride, sizeof v);
    return v;
  }
};

/// n designs as columns: every required field of LiftParameters and any of the optional H, B, d, N, E
/// (a design has an optional field exactly when its column is given). Refers to the columns' memory.
class DesignColumns {
 public:
  /// Sets the column of `field` (a name of parameter_names()). Throws std::invalid_argument for an
  /// unknown field ("designs: unknown field 'Kx'"), a field given twice, or a length other than that of
  /// the columns before ("designs: columns of different lengths (3 and 2)").
  void add(const std::string& field, const ColumnView& column);
  /// Throws std::invalid_argument("designs: missing field 'Cs'") for the first required field (in the
  /// lifts file's order) without a column. The batch functions below call it first.
  void require_complete() const;
  /// n, the number of designs (0 before the first column).
  std::size_t size() const { return size_; }

  /// Design i (no name; the optional fields whose column is given), not validated.
  LiftParameters design(std::size_t i) const;
  /// Designs [begin, begin + m), m <= kDesignBlock, read column by column: valid[j] is whether design
  /// begin + j passes LiftParameters::validate() (the same range_violation() on the same values, so
  /// design(begin + j).first_problem() names the problem where it does not), x[j] its 18 model inputs.
  void read(std::size_t begin, std::size_t m, ModelInputs<double>* x, bool* valid) const;

 private:
  struct Column {
    ColumnView view;
    ParameterField field;
    int input;  ///< model_input_index() of the field, -1 for H, B, d, N, E.
  };
  std::vector<Column> columns_;  ///< In the order of parameter_names().
  std::size_t size_ = 0;
};

/// How a batch runs.
struct DesignBatchOptions {
  int threads = 0;        ///< Workers, 0 = all cores; >= 0. The results do not depend on it.
  bool undamped = false;  ///< Evaluate every design's undamped model (LiftParameters::undamped(), paper
                          ///< 1, Sec. 4); the gamma columns are still checked as given.
  /// Reports the designs evaluated, a block at a time, on the calling thread (numerics/progress.hpp).
  /// An exception its callback throws stops every worker after its current block and is rethrown once
  /// all have stopped; the outputs are then partly written. The Python module checks for Ctrl-C here.
  numerics::Progress progress;
};

/// Where a batch of critical distances goes: arrays of designs.size() entries owned by the caller.
struct CriticalDistanceColumns {
  double* a_cr = nullptr;               ///< [m]; NaN where the status is not kFound.
  std::int8_t* status = nullptr;        ///< static_cast<std::int8_t>(CriticalStatus).
  std::int32_t* evaluations = nullptr;  ///< CriticalDistance::evaluations.
};

/// a_cr_static() of every design (the closed form of static_criterion.hpp from the columns, without the
/// message). Throws std::invalid_argument for invalid options, a missing column, or the lowest design out
/// of range: "design 3: lift <unnamed>: K must be > 0, got -1" (the scalar call's words after "design
/// i: "); resolve_threads()'s error for threads < 0; what `batch.progress` throws.
void a_cr_static_batch(const DesignColumns& designs, const CriticalDistanceOptions& options,
                       const DesignBatchOptions& batch, const CriticalDistanceColumns& out);
/// a_cr_eigen() of every design, its static root computed once from the columns (a_cr_eigen(p, options,
/// static_root)). Errors as a_cr_static_batch(); an evaluation that throws std::invalid_argument (model
/// matrices that overflow at a_max) is reported as "design i: <its message>".
void a_cr_eigen_batch(const DesignColumns& designs, const CriticalDistanceOptions& options,
                      const DesignBatchOptions& batch, const CriticalDistanceColumns& out);
/// max Re(lambda) [1/s] of A(a[i]) (Eq. 14) of every design i into out[i]: spectral_abscissa() of
/// stability.hpp. `a` [m] has one value per design (stride 0 for one value for all); an invalid a[i]
/// is reported as "design i: a must be finite and > 0, got -1". Errors otherwise as a_cr_eigen_batch().
void spectral_abscissa_batch(const DesignColumns& designs, const ColumnView& a, ModelVariant variant,
                             const DesignBatchOptions& batch, double* out);
/// is_stable(spectral_verdict(A(a[i]))) into out[i]: kTrue (certainly stable), kFalse (certainly
/// unstable) or kUnresolved (marginal within the verdict's bounds); as spectral_abscissa_batch().
void stable_batch(const DesignColumns& designs, const ColumnView& a, ModelVariant variant,
                  const DesignBatchOptions& batch, TriState* out);

}  // namespace liftdyn
