/// The criteria over many designs in one call: a_cr_static, a_cr_eigen, spectral_abscissa and stable
/// for n designs given as columns (one array per field of LiftParameters, equal length or broadcast),
/// evaluated by the library's deterministic parallel loop without the GIL.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "bindings.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/shiplift/static_criterion.hpp"

namespace liftdyn::python {
namespace {

using Column = py::array_t<double>;

/// Read access to the columns of n designs, in the order of the module's FIELDS then OPTIONAL_FIELDS.
class Designs {
 public:
  Designs(const std::vector<Column>& required, const std::vector<std::optional<Column>>& optional) {
    std::vector<std::string> names = required_lift_columns();
    names.erase(std::remove(names.begin(), names.end(), "name"), names.end());
    if (required.size() != names.size())
      throw py::value_error("designs: expected " + std::to_string(names.size()) + " required columns, got " +
                            std::to_string(required.size()));
    if (optional.size() != std::size(kOptional))
      throw py::value_error("designs: expected 5 optional columns (H, B, d, N, E)");
    for (std::size_t k = 0; k < required.size(); ++k) add(names[k], required[k]);
    for (std::size_t j = 0; j < optional.size(); ++j)
      if (optional[j]) add(kOptional[j], *optional[j]);
  }
  py::ssize_t size() const { return n_; }

  /// Design i, not validated (read_block() is the check).
  LiftParameters at(py::ssize_t i) const {
    LiftParameters p;
    for (std::size_t k = 0; k < fields_.size(); ++k) fields_[k].set(p, views_[k].at(i));
    return p;
  }

  /// Designs [begin, begin + m), read column by column (one sequential pass over each array's stretch):
  /// ok[j] is true when LiftParameters::validate() accepts design begin + j (the ranges of
  /// first_problem(): finite and > 0, or >= 0 for the inputs that may be zero), x[j] its 18 model
  /// inputs (the required columns).
  void read_block(py::ssize_t begin, int m, ModelInputs<double>* x, bool* ok) const {
    std::fill(ok, ok + m, true);
    for (const ColumnView& c : views_) {
      for (int j = 0; j < m; ++j) {
        const double v = c.at(begin + j);
        ok[j] = ok[j] && std::isfinite(v) && (v > 0.0 || (c.may_be_zero && v == 0.0));
        if (c.input >= 0) x[j][c.input] = v;
      }
    }
  }

  /// Throws what the scalar call says for design i, which read_block() refused:
  /// std::invalid_argument("design 3: lift <unnamed>: K must be > 0, got -1").
  [[noreturn]] void throw_problem(py::ssize_t i) const {
    try {
      at(i).validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("design " + std::to_string(i) + ": " + e.what());
    }
    throw std::logic_error("designs: the column check and LiftParameters::validate() disagree");
  }

 private:
  static constexpr const char* kOptional[] = {"H", "B", "d", "N", "E"};

  /// The column of `field`.
  void add(const std::string& field, const Column& c) {
    if (c.ndim() != 1) throw py::value_error("designs: every column must be one-dimensional");
    if (n_ < 0) n_ = c.shape(0);
    if (c.shape(0) != n_)
      throw py::value_error("designs: columns of different lengths (" + std::to_string(n_) + " and " +
                            std::to_string(c.shape(0)) + ")");
    fields_.emplace_back(field);
    const int input = model_input_index(field.c_str());  // -1 for H, B, d, N, E
    views_.push_back({reinterpret_cast<const char*>(c.data()), c.strides(0), input,
                      input >= 0 && model_input_may_be_zero(input)});
    keep_.push_back(c);
  }

  /// One column: where its values are, and what its field is.
  struct ColumnView {
    const char* data;
    py::ssize_t stride;  ///< [bytes]
    int input;           ///< model_input_index(), -1 for H, B, d, N, E.
    bool may_be_zero;    ///< The field accepts 0 (t1, t2, gamma1..3).
    double at(py::ssize_t i) const { return *reinterpret_cast<const double*>(data + i * stride); }
  };

  std::vector<ParameterField> fields_;  ///< One a column: the required fields, then the optional given.
  std::vector<ColumnView> views_;       ///< One a field, in the order of fields_.
  std::vector<Column> keep_;            ///< Holds the arrays the pointers refer to.
  py::ssize_t n_ = -1;
};

/// Calls body(i, model inputs of design i) for every valid design in parallel without the GIL, in blocks
/// of kBlock designs read column by column; then, if some design is not valid, throws the problem of the
/// first (lowest index) of them.
template <class Body>
void for_each_design(const Designs& designs, int threads, const char* caller, const Body& body) {
  constexpr int kBlock = 256;  // 23 columns x 256 doubles: 46 kB, in L2 while the block is evaluated
  const auto n = static_cast<std::size_t>(designs.size());
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  const int t = numerics::resolve_threads(threads, blocks, caller);
  std::atomic<std::size_t> first_invalid{n};
  {
    py::gil_scoped_release release;
    numerics::parallel_for(blocks, t, [&](std::size_t b) {
      const std::size_t begin = b * kBlock;
      const int m = static_cast<int>(std::min<std::size_t>(kBlock, n - begin));
      ModelInputs<double> x[kBlock];
      bool ok[kBlock];
      designs.read_block(static_cast<py::ssize_t>(begin), m, x, ok);
      for (int j = 0; j < m; ++j) {
        const std::size_t i = begin + static_cast<std::size_t>(j);
        if (ok[j]) {
          body(static_cast<py::ssize_t>(i), x[j]);
          continue;
        }
        std::size_t seen = first_invalid.load();
        while (i < seen && !first_invalid.compare_exchange_weak(seen, i)) {
        }
      }
    });
  }
  if (first_invalid.load() < n) designs.throw_problem(static_cast<py::ssize_t>(first_invalid.load()));
}

/// One design's critical distance for critical_many().
using CriticalOfDesign = CriticalDistance (*)(const Designs&, py::ssize_t, const ModelInputs<double>&,
                                              const CriticalDistanceOptions&, bool);

/// a_cr_eigen of design i.
CriticalDistance eigen_of_design(const Designs& designs, py::ssize_t i, const ModelInputs<double>&,
                                 const CriticalDistanceOptions& options, bool undamped) {
  return with_damping(designs.at(i), undamped,
                      [&](const LiftParameters& q) { return a_cr_eigen(q, options); });
}

/// a_cr_static of design i from its model inputs: the closed form of static_criterion.hpp that a_cr_static()
/// evaluates, without building the design or formatting its message. The gammas do not enter S, so
/// `undamped` changes nothing.
CriticalDistance static_of_design(const Designs&, py::ssize_t, const ModelInputs<double>& x,
                                  const CriticalDistanceOptions& options, bool) {
  const StaticCriticalDistance s = static_critical_distance(x, options.search.a_min, options.search.a_max);
  CriticalDistance c;
  c.status = s.status;
  c.a_cr = s.a_cr;
  c.evaluations = 0;
  return c;
}

/// a_cr_static or a_cr_eigen over the designs: (a_cr with NaN where not found, status code, evaluations).
py::tuple critical_many(CriticalOfDesign of_design, const char* caller, const std::vector<Column>& required,
                        const std::vector<std::optional<Column>>& optional,
                        const CriticalDistanceOptions& options, bool undamped, int threads) {
  options.validate();
  const Designs designs(required, optional);
  py::array_t<double> a_cr(designs.size());
  py::array_t<std::int8_t> status(designs.size());
  py::array_t<std::int32_t> evaluations(designs.size());
  double* a = a_cr.mutable_data();
  std::int8_t* s = status.mutable_data();
  std::int32_t* e = evaluations.mutable_data();
  for_each_design(designs, threads, caller, [&](py::ssize_t i, const ModelInputs<double>& x) {
    const CriticalDistance c = of_design(designs, i, x, options, undamped);
    a[i] = c.value().value_or(std::numeric_limits<double>::quiet_NaN());
    s[i] = static_cast<std::int8_t>(c.status);
    e[i] = c.evaluations;
  });
  return py::make_tuple(a_cr, status, evaluations);
}

/// A per-design quantity at the distances a (one per design, or one for all) into an array of T.
template <class T, class Function>
py::array_t<T> at_distance_many(Function f, const char* caller, const std::vector<Column>& required,
                                const std::vector<std::optional<Column>>& optional, const Column& a,
                                const std::string& model, bool undamped, int threads) {
  const Designs designs(required, optional);
  if (a.ndim() != 1 || a.shape(0) != designs.size())
    throw py::value_error(std::string(caller) + ": a must be a number or an array of one value per design");
  const ModelVariant variant = parse_enum<ModelVariant>(model);
  py::array_t<T> out(designs.size());
  T* o = out.mutable_data();
  const auto a_at = a.unchecked<1>();
  for_each_design(designs, threads, caller, [&](py::ssize_t i, const ModelInputs<double>&) {
    o[i] = with_damping(designs.at(i), undamped,
                        [&](const LiftParameters& q) { return f(q, a_at(i), variant); });
  });
  return out;
}

}  // namespace

void bind_vectorised(py::module_& m) {
  m.def(
      "_spectral_abscissa",
      [](const LiftParameters& p, double a, const std::string& model, bool undamped) {
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        return with_damping(p, undamped,
                            [&](const LiftParameters& q) { return design_spectral_abscissa(q, a, variant); });
      },
      py::arg("p"), py::arg("a"), py::arg("model"), py::arg("undamped"));
  m.def(
      "_stable",
      [](const LiftParameters& p, double a, const std::string& model, bool undamped) {
        const ModelVariant variant = parse_enum<ModelVariant>(model);
        return with_damping(p, undamped,
                            [&](const LiftParameters& q) { return design_stable(q, a, variant); });
      },
      py::arg("p"), py::arg("a"), py::arg("model"), py::arg("undamped"));
  const auto critical = [&m](const char* name, CriticalOfDesign method) {
    m.def(
        name,
        [method, name](const std::vector<Column>& required,
                       const std::vector<std::optional<Column>>& optional, const std::string& model,
                       bool undamped, double a_min, double a_max, double step_ratio,
                       double relative_tolerance, int threads) {
          return critical_many(method, name, required, optional,
                               critical_options(model, a_min, a_max, step_ratio, relative_tolerance),
                               undamped, threads);
        },
        py::arg("required"), py::arg("optional"), py::arg("model"), py::arg("undamped"), py::arg("a_min"),
        py::arg("a_max"), py::arg("step_ratio"), py::arg("relative_tolerance"), py::arg("threads"));
  };
  critical("_a_cr_static_many", &static_of_design);
  critical("_a_cr_eigen_many", &eigen_of_design);
  m.def(
      "_spectral_abscissa_many",
      [](const std::vector<Column>& required, const std::vector<std::optional<Column>>& optional,
         const Column& a, const std::string& model, bool undamped, int threads) {
        return at_distance_many<double>(&design_spectral_abscissa, "spectral_abscissa", required, optional, a,
                                        model, undamped, threads);
      },
      py::arg("required"), py::arg("optional"), py::arg("a"), py::arg("model"), py::arg("undamped"),
      py::arg("threads"));
  m.def(
      "_stable_many",
      [](const std::vector<Column>& required, const std::vector<std::optional<Column>>& optional,
         const Column& a, const std::string& model, bool undamped, int threads) {
        return at_distance_many<std::int8_t>(&design_stable, "stable", required, optional, a, model, undamped,
                                             threads);
      },
      py::arg("required"), py::arg("optional"), py::arg("a"), py::arg("model"), py::arg("undamped"),
      py::arg("threads"));
}

}  // namespace liftdyn::python
