/// LiftParameters (paper 1, Sec. 2) from keyword arguments and dicts, and the lifts-file reader.

#include <limits>
#include <set>
#include <sstream>

#include "bindings.hpp"
#include "liftdyn/io/lifts_check.hpp"
#include "liftdyn/shiplift/modal_damping.hpp"

namespace liftdyn::python {
namespace {

/// Optional numeric fields of LiftParameters (the lifts file's optional columns).
struct OptionalField {
  const char* name;
  std::optional<double> LiftParameters::*member;
};
constexpr OptionalField kOptionalFields[] = {{"H", &LiftParameters::H},
                                             {"B", &LiftParameters::B},
                                             {"d", &LiftParameters::d},
                                             {"N", &LiftParameters::N},
                                             {"E", &LiftParameters::E}};

bool is_optional_field(const std::string& name) {
  for (const OptionalField& f : kOptionalFields)
    if (name == f.name) return true;
  return false;
}

/// The required numeric fields, in the lifts file's column order (without `name`).
std::vector<std::string> required_fields() {
  std::vector<std::string> fields;
  for (const std::string& c : required_lift_columns())
    if (c != "name") fields.push_back(c);
  return fields;
}

/// True for a real number: a Python int or float, or a NumPy value of an integer or floating dtype. Not
/// bool (True would become 1.0), complex (the imaginary part would be dropped), strings or objects.
bool is_real_number(const py::handle& value) {
  if (PyBool_Check(value.ptr())) return false;
  if (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr())) return true;
  if (!py::hasattr(value, "dtype")) return false;
  const std::string kind = py::str(value.attr("dtype").attr("kind"));
  return kind == "i" || kind == "u" || kind == "f";
}

/// The value of `field` as a double; TypeError for anything but a real number (is_real_number()).
double number(const std::string& field, const py::handle& value) {
  try {
    if (is_real_number(value)) return value.cast<double>();
  } catch (const py::cast_error&) {
  }
  throw py::type_error("LiftParameters: " + field + " must be a real number, got " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

/// LiftParameters from a mapping of field name -> value; every required field must be present, an
/// optional one may be None. Raises TypeError for a missing or unknown field or a value that is not a
/// real number, ValueError (the library's validate() message) for a value out of range.

LiftParameters from_mapping(const py::dict& fields) {
  LiftParameters p;
  for (const auto& item : fields) {
    const std::string key = py::str(item.first);
    if (key == "name") {
      p.name = py::str(item.second);
    } else if (is_optional_field(key)) {
      if (!item.second.is_none()) set_parameter_value(p, key, number(key, item.second));
    } else if (is_parameter_name(key)) {
      set_parameter_value(p, key, number(key, item.second));
    } else {
      throw py::type_error("LiftParameters: unknown field '" + key + "'");
    }
  }
  for (const std::string& f : required_fields())
    if (!fields.contains(f)) throw py::type_error("LiftParameters: missing field '" + f + "'");
  p.validate();
  return p;
}

py::dict to_mapping(const LiftParameters& p) {
  py::dict d;
  d["name"] = p.name;
  for (const std::string& f : required_fields()) d[f.c_str()] = parameter_value(p, f);
  for (const OptionalField& f : kOptionalFields)
    if (p.*f.member) d[f.name] = *(p.*f.member);
  return d;
}

std::string parameters_repr(const LiftParameters& p) {
  std::string out = "LiftParameters(name=" + py::repr(py::str(p.name)).cast<std::string>();
  for (const auto& item : to_mapping(p)) {
    const std::string key = py::str(item.first);
    if (key != "name") out += ", " + key + "=" + float_repr(item.second.cast<double>());
  }
  return out + ")";
}

bool same_parameters(const LiftParameters& a, const LiftParameters& b) {
  return to_mapping(a).equal(to_mapping(b));
}

/// `liftdyn lifts check`: what the engine reads from the table, as columns (name, line, every numeric
/// field, the published values as pub_*, source; an empty cell None in lists, NaN in arrays), their
/// units, and the warnings of the program (every mode undamped).
py::dict lifts_check(const LiftTable& table, const std::optional<double>& damping_ratio) {
  const std::set<std::string> published = published_keys(table);
  const auto n = static_cast<py::ssize_t>(table.lifts.size());
  py::list names, sources;
  py::array_t<std::int64_t> lines(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const LiftRecord& r = table.lifts[static_cast<std::size_t>(k)];
    names.append(r.parameters.name);
    sources.append(r.source);
    lines.mutable_at(k) = r.line;
  }
  const auto column = [&](auto value_of) {
    py::array_t<double> out(n);
    for (py::ssize_t k = 0; k < n; ++k)
      out.mutable_at(k) = value_of(table.lifts[static_cast<std::size_t>(k)]);
    return out;
  };
  const double none = std::numeric_limits<double>::quiet_NaN();
  py::dict columns, units;
  columns["name"] = names;
  columns["line"] = lines;
  for (const std::string& name : parameter_names()) {
    columns[name.c_str()] = column([&](const LiftRecord& r) {
      try {
        return parameter_value(r.parameters, name);
      } catch (const std::invalid_argument&) {  // an optional field the row leaves empty
        return none;
      }
    });
    units[name.c_str()] = parameter_unit(name);
  }
  for (const std::string& key : published)
    columns[("pub_" + key).c_str()] =
        column([&](const LiftRecord& r) { return r.published_value(key).value_or(none); });
  columns["source"] = sources;
  py::list warnings;
  for (const std::string& w : undamped_warnings(table, OptionSpelling::kKeyword)) warnings.append(w);
  py::dict d;
  d["lifts_file"] = table.file;
  if (damping_ratio) d["damping_ratio"] = *damping_ratio;
  d["lift_count"] = table.lifts.size();
  d["table"] = columns;
  d["units"] = units;
  d["warnings"] = warnings;
  return d;
}

}  // namespace

void bind_parameters(py::module_& m) {
  py::class_<LiftParameters> cls(m, "LiftParameters", R"doc(
Physical parameters of one fully balanced hoist vertical ship lift (paper 1, Sec. 2), SI units.

LiftParameters(name=..., a0=..., L=..., ...) takes the lifts file's columns as keyword arguments:
a0 [m], L [m], h [m], m1 [kg], m2 [kg], J1, J2, J3, Js [kg m^2], Cs [N m/rad], K [N/m],
C [N m/rad], R [m], t1 [-], t2 [-], gamma1 [N m s/rad], gamma2 [N m s/rad], gamma3 [N s/m]
(all required) and the optional H [m], B [m], d [m], N [-], E [Pa]. A missing or unknown field
raises TypeError; a value out of range raises ValueError with the library's message.
)doc");
  cls.def(py::init([](const py::kwargs& fields) { return from_mapping(fields); }))
      .def_static(
          "from_dict", [](const py::dict& fields) { return from_mapping(fields); }, py::arg("fields"),
          "LiftParameters from a dict of field name -> value (the keyword arguments of the constructor).")
      .def("to_dict", &to_mapping, "Field name -> value; optional fields only where present.")
      .def(
          "replace",
          [](const LiftParameters& p, const py::kwargs& changes) {
            py::dict d = to_mapping(p);
            for (const auto& item : changes) d[item.first] = item.second;
            return from_mapping(d);
          },
          "A validated copy with some fields changed (None removes an optional field).")
      .def("validate", &LiftParameters::validate, "Raises ValueError for the first field out of range.")
      .def("undamped", &LiftParameters::undamped,
           "A copy with gamma1 = gamma2 = gamma3 = 0 (paper 1, Sec. 4).")
      .def("hoist_stiffness", &LiftParameters::hoist_stiffness,
           "k_phi = K R^2 (1 + t2) + (1 + t1) C [N m/rad], the bracket of Eqs. (19.1)-(19.2).")
      .def("sloshing_omega_squared", &LiftParameters::sloshing_omega_squared,
           "omega_s^2 = 10 g h / L^2 [1/s^2], Eq. (5).")
      .def_readwrite("name", &LiftParameters::name)
      .def("__repr__", &parameters_repr)
      .def("__eq__", &same_parameters)
      .def(py::pickle([](const LiftParameters& p) { return to_mapping(p); },
                      [](const py::dict& d) { return from_mapping(d); }));
  for (const std::string& f : required_fields()) {
    cls.def_property(
        f.c_str(), [f](const LiftParameters& p) { return parameter_value(p, f); },
        [f](LiftParameters& p, const py::handle& v) { set_parameter_value(p, f, number(f, v)); });
  }
  py::list optional_names;
  for (const OptionalField& f : kOptionalFields) {
    cls.def_property(
        f.name, [f](const LiftParameters& p) { return p.*f.member; },
        [f](LiftParameters& p, const py::handle& v) {
          p.*f.member = v.is_none() ? std::nullopt : std::optional<double>(number(f.name, v));
        });
    optional_names.append(f.name);
  }
  m.attr("FIELDS") = py::tuple(py::cast(required_fields()));
  m.attr("OPTIONAL_FIELDS") = py::tuple(optional_names);

  py::class_<LiftRecord>(m, "LiftRecord", "One row of a lifts file: parameters, published values, source.")
      .def_readonly("parameters", &LiftRecord::parameters)
      .def_readonly("published", &LiftRecord::published, "pub_* columns with a value, key without 'pub_'.")
      .def_readonly("source", &LiftRecord::source)
      .def_readonly("line", &LiftRecord::line, "Line number in the file (1-based).")
      .def("__repr__", [](const LiftRecord& r) {
        return "LiftRecord(" + r.parameters.name + ", line " + std::to_string(r.line) + ")";
      });

  const auto ratio = py::arg("damping_ratio") = py::none();
  const char* ratio_doc =
      " damping_ratio [-] >= 0 replaces every lift's gammas by modal damping of that ratio (the rule of the "
      "bundled data, which uses 0.02), as the program's --damping-ratio.";
  py::class_<LiftTable>(m, "LiftTable", "The rows of one lifts file and the file's path (or label).")
      .def_readonly("file", &LiftTable::file)
      .def_readonly("lifts", &LiftTable::lifts, "LiftRecord list, file order.")
      .def("find", &LiftTable::find, py::arg("name"),
           "The record of lift `name`, matched case-insensitively as the program's --lift; ValueError naming "
           "the known lifts otherwise.")
      .def("__len__", [](const LiftTable& t) { return t.lifts.size(); })
      .def("__repr__", [](const LiftTable& t) {
        return "LiftTable(" + py::repr(py::str(t.file)).cast<std::string>() + ", " +
               std::to_string(t.lifts.size()) + " lifts)";
      });
  m.def(
      "read_lift_table",
      [](const std::string& path, const std::optional<double>& zeta) {
        return with_damping_ratio(read_lift_table(path), zeta);
      },
      py::arg("path"), py::kw_only(), ratio,
      (std::string("The lifts file at `path` (format: docs/cli.md). A malformed file raises LiftDataError (a "
                   "ValueError) naming file, line and column.") +
       ratio_doc)
          .c_str());
  m.def(
      "parse_lift_table",
      [](const std::string& text, const std::string& label, const std::optional<double>& zeta) {
        std::istringstream in(text);
        return with_damping_ratio(parse_lift_table(in, label), zeta);
      },
      py::arg("text"), py::arg("label") = "<string>", py::kw_only(), ratio,
      "read_lift_table() of a lifts file given as text.");
  m.def(
      "bundled_lift_table",
      [](const std::optional<double>& zeta) { return with_damping_ratio(bundled_lift_table(), zeta); },
      py::kw_only(), ratio,
      (std::string("The seven lifts of paper 1, Table 1 (data/ship_lifts.csv).") + ratio_doc).c_str());
  m.def("with_modal_damping", &with_modal_damping, py::arg("p"), py::arg("zeta"),
        "A copy of p whose gamma1, gamma2, gamma3 give each motion the modal damping ratio zeta [-] at a0 "
        "(gamma = 2 zeta sqrt(k m); shiplift/modal_damping.hpp).");
  m.attr("BUNDLED_DAMPING_RATIO") = kBundledDampingRatio;
  m.def(
      "_lifts_check",
      [](const std::string& path, const std::optional<double>& zeta) {
        return lifts_check(with_damping_ratio(read_lift_table(path), zeta), zeta);
      },
      py::arg("path"), py::arg("damping_ratio"));
}

}  // namespace liftdyn::python
