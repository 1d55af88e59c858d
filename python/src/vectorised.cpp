/// The criteria over many designs in one call: a_cr_static, a_cr_eigen, spectral_abscissa and stable
/// for n designs given as a dict of float64 columns (liftdyn/_vectorised.py checks their types and
/// broadcasts them), proxies of the library's batch functions (shiplift/design_batch.hpp), run without
/// the GIL. Ctrl-C and the progress callable are served between blocks of designs.

#include <string>

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

using Column = py::array_t<double>;

/// The one-dimensional float64 array `column` as a ColumnView (stride 0 where NumPy broadcast it).
ColumnView column_view(const std::string& field, const Column& column) {
  if (column.ndim() != 1) throw py::value_error("designs: " + field + " must be one-dimensional");
  return {column.data(), column.strides(0), static_cast<std::size_t>(column.shape(0))};
}

/// The designs of a dict field name -> float64 array; `keep` holds the arrays the views refer to.
DesignColumns design_columns(const py::dict& columns, std::vector<Column>& keep) {
  DesignColumns designs;
  for (const auto& item : columns) {
    const std::string field = py::str(item.first);
    keep.push_back(item.second.cast<Column>());
    designs.add(field, column_view(field, keep.back()));
  }
  return designs;
}

/// The batch options of a vectorised call: its threads, its model, and its progress (python_progress():
/// Ctrl-C and the `progress` callable).
DesignBatchOptions batch_options(int threads, bool undamped, const py::object& progress) {
  DesignBatchOptions batch;
  batch.threads = threads;
  batch.undamped = undamped;
  batch.progress = python_progress(progress);
  return batch;
}

/// A batch of critical distances.
using CriticalBatch = void (*)(const DesignColumns&, const CriticalDistanceOptions&,
                               const DesignBatchOptions&, const CriticalDistanceColumns&);

/// (a_cr with NaN where not found, status code, evaluations) of every design.
py::tuple critical_many(CriticalBatch batch_function, const py::dict& columns,
                        const CriticalDistanceOptions& options, bool undamped, int threads,
                        const py::object& progress) {
  std::vector<Column> keep;
  const DesignColumns designs = design_columns(columns, keep);
  const auto n = static_cast<py::ssize_t>(designs.size());
  py::array_t<double> a_cr(n);
  py::array_t<std::int8_t> status(n);
  py::array_t<std::int32_t> evaluations(n);
  const CriticalDistanceColumns out{a_cr.mutable_data(), status.mutable_data(), evaluations.mutable_data()};
  const DesignBatchOptions batch = batch_options(threads, undamped, progress);
  {
    const py::gil_scoped_release release;
    batch_function(designs, options, batch, out);
  }
  return py::make_tuple(a_cr, status, evaluations);
}

/// A per-design quantity at the distances a (one per design) into an array of T.
template <class T>
py::array_t<T> at_distance_many(void (*batch_function)(const DesignColumns&, const ColumnView&, ModelVariant,
                                                       const DesignBatchOptions&, T*),
                                const py::dict& columns, const Column& a, const std::string& model,
                                bool undamped, int threads, const py::object& progress) {
  std::vector<Column> keep;
  const DesignColumns designs = design_columns(columns, keep);
  const ColumnView a_view = column_view("a", a);
  const ModelVariant variant = parse_enum<ModelVariant>(model);
  py::array_t<T> out(static_cast<py::ssize_t>(designs.size()));
  T* o = out.mutable_data();
  const DesignBatchOptions batch = batch_options(threads, undamped, progress);
  {
    const py::gil_scoped_release release;
    batch_function(designs, a_view, variant, batch, o);
  }
  return out;
}

/// stable_batch() as the codes of tri_state_code() (1 stable, 0 unstable, -1 unresolved).
void stable_codes_batch(const DesignColumns& designs, const ColumnView& a, ModelVariant variant,
                        const DesignBatchOptions& batch, std::int8_t* out) {
  std::vector<TriState> verdicts(designs.size());
  stable_batch(designs, a, variant, batch, verdicts.data());
  for (std::size_t i = 0; i < verdicts.size(); ++i) out[i] = tri_state_code(verdicts[i]);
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
  const auto critical = [&m](const char* name, CriticalBatch batch_function) {
    m.def(
        name,
        [batch_function](const py::dict& columns, const std::string& model, bool undamped, double a_min,
                         double a_max, double step_ratio, double relative_tolerance, int threads,
                         const py::object& progress) {
          return critical_many(batch_function, columns,
                               critical_options(model, a_min, a_max, step_ratio, relative_tolerance),
                               undamped, threads, progress);
        },
        py::arg("columns"), py::arg("model"), py::arg("undamped"), py::arg("a_min"), py::arg("a_max"),
        py::arg("step_ratio"), py::arg("relative_tolerance"), py::arg("threads"),
        py::arg("progress") = py::none());
  };
  critical("_a_cr_static_many", &a_cr_static_batch);
  critical("_a_cr_eigen_many", &a_cr_eigen_batch);
  m.def(
      "_spectral_abscissa_many",
      [](const py::dict& columns, const Column& a, const std::string& model, bool undamped, int threads,
         const py::object& progress) {
        return at_distance_many<double>(&spectral_abscissa_batch, columns, a, model, undamped, threads,
                                        progress);
      },
      py::arg("columns"), py::arg("a"), py::arg("model"), py::arg("undamped"), py::arg("threads"),
      py::arg("progress") = py::none());
  m.def(
      "_stable_many",
      [](const py::dict& columns, const Column& a, const std::string& model, bool undamped, int threads,
         const py::object& progress) {
        return at_distance_many<std::int8_t>(&stable_codes_batch, columns, a, model, undamped, threads,
                                             progress);
      },
      py::arg("columns"), py::arg("a"), py::arg("model"), py::arg("undamped"), py::arg("threads"),
      py::arg("progress") = py::none());
}

}  // namespace liftdyn::python
