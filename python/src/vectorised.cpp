/// The criteria over many designs in one call: a_cr_static, a_cr_eigen, spectral_abscissa and stable
/// for n designs given as columns (one array per field of LiftParameters, equal length or broadcast),
/// evaluated by the library's deterministic parallel loop without the GIL.

#include <limits>

#include "bindings.hpp"
#include "liftdyn/numerics/parallel_for.hpp"

namespace liftdyn::python {
namespace {

using Column = py::array_t<double>;

/// Read access to the columns of n designs, in the order of the module's FIELDS then OPTIONAL_FIELDS.
class Designs {
 public:
  Designs(const std::vector<Column>& required, const std::vector<std::optional<Column>>& optional) {
    for (const std::string& c : required_lift_columns())
      if (c != "name") names_.push_back(c);
    if (required.size() != names_.size())
      throw py::value_error("designs: expected " + std::to_string(names_.size()) + " required columns, got " +
                            std::to_string(required.size()));
    if (optional.size() != std::size(kOptional))
      throw py::value_error("designs: expected 5 optional columns (H, B, d, N, E)");
    for (const Column& c : required) add(c);
    for (const auto& c : optional) {
      present_.push_back(c.has_value());
      if (c)
        add(*c);
      else
        columns_.push_back(nullptr), strides_.push_back(0);
    }
  }
  py::ssize_t size() const { return n_; }

  /// Design i, validated; a problem throws std::invalid_argument("design 3: LiftParameters : K must be ...").
  LiftParameters at(py::ssize_t i) const {
    LiftParameters p;
    std::size_t k = 0;
    for (; k < names_.size(); ++k) set_parameter_value(p, names_[k], value(k, i));
    for (std::size_t j = 0; j < std::size(kOptional); ++j, ++k)
      if (present_[j]) set_parameter_value(p, kOptional[j], value(k, i));
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("design " + std::to_string(i) + ": " + e.what());
    }
    return p;
  }

 private:
  static constexpr const char* kOptional[] = {"H", "B", "d", "N", "E"};

  void add(const Column& c) {
    if (c.ndim() != 1) throw py::value_error("designs: every column must be one-dimensional");
    if (n_ < 0) n_ = c.shape(0);
    if (c.shape(0) != n_)
      throw py::value_error("designs: columns of different lengths (" + std::to_string(n_) + " and " +
                            std::to_string(c.shape(0)) + ")");
    columns_.push_back(reinterpret_cast<const char*>(c.data()));
    strides_.push_back(c.strides(0));
    keep_.push_back(c);
  }
  double value(std::size_t column, py::ssize_t i) const {
    return *reinterpret_cast<const double*>(columns_[column] + i * strides_[column]);
  }

  std::vector<std::string> names_;
  std::vector<bool> present_;
  std::vector<const char*> columns_;
  std::vector<py::ssize_t> strides_;
  std::vector<Column> keep_;  ///< Holds the arrays the pointers refer to.
  py::ssize_t n_ = -1;
};

/// Calls body(i) for every design in parallel without the GIL.
template <class Body>
void for_each_design(const Designs& designs, int threads, const char* caller, const Body& body) {
  const auto n = static_cast<std::size_t>(designs.size());
  const int t = numerics::resolve_threads(threads, n, caller);
  py::gil_scoped_release release;
  numerics::parallel_for(n, t, [&](std::size_t i) { body(static_cast<py::ssize_t>(i)); });
}

/// a_cr_static or a_cr_eigen over the designs: (a_cr with NaN where not found, status code, evaluations).
template <class Method>
py::tuple critical_many(Method method, const char* caller, const std::vector<Column>& required,
                        const std::vector<std::optional<Column>>& optional,
                        const CriticalDistanceOptions& options, bool undamped, int threads) {
  const Designs designs(required, optional);
  py::array_t<double> a_cr(designs.size());
  py::array_t<std::int8_t> status(designs.size());
  py::array_t<std::int32_t> evaluations(designs.size());
  double* a = a_cr.mutable_data();
  std::int8_t* s = status.mutable_data();
  std::int32_t* e = evaluations.mutable_data();
  for_each_design(designs, threads, caller, [&](py::ssize_t i) {
    const CriticalDistance c =
        with_damping(designs.at(i), undamped, [&](const LiftParameters& q) { return method(q, options); });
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
  for_each_design(designs, threads, caller, [&](py::ssize_t i) {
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
  const auto critical = [&m](const char* name, CriticalDistance (*method)(const LiftParameters&,
                                                                          const CriticalDistanceOptions&)) {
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
  critical("_a_cr_static_many", &a_cr_static);
  critical("_a_cr_eigen_many", &a_cr_eigen);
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
        return at_distance_many<bool>(&design_stable, "stable", required, optional, a, model, undamped,
                                      threads);
      },
      py::arg("required"), py::arg("optional"), py::arg("a"), py::arg("model"), py::arg("undamped"),
      py::arg("threads"));
}

}  // namespace liftdyn::python
