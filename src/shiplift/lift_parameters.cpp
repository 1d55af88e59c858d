#include "liftdyn/shiplift/lift_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {
namespace {

struct RequiredField {
  const char* name;
  double LiftParameters::*member;
  ParameterRange range;
  const char* unit;
};

struct OptionalField {
  const char* name;
  std::optional<double> LiftParameters::*member;
  const char* unit;
};

constexpr RequiredField kRequiredFields[] = {
    {"a0", &LiftParameters::a0, ParameterRange::kPositive, "m"},
    {"L", &LiftParameters::L, ParameterRange::kPositive, "m"},
    {"h", &LiftParameters::h, ParameterRange::kPositive, "m"},
    {"m1", &LiftParameters::m1, ParameterRange::kPositive, "kg"},
    {"m2", &LiftParameters::m2, ParameterRange::kPositive, "kg"},
    {"J1", &LiftParameters::J1, ParameterRange::kPositive, "kg m^2"},
    {"J2", &LiftParameters::J2, ParameterRange::kPositive, "kg m^2"},
    {"J3", &LiftParameters::J3, ParameterRange::kPositive, "kg m^2"},
    {"Js", &LiftParameters::Js, ParameterRange::kPositive, "kg m^2"},
    {"Cs", &LiftParameters::Cs, ParameterRange::kPositive, "N m/rad"},
    {"K", &LiftParameters::K, ParameterRange::kPositive, "N/m"},
    {"C", &LiftParameters::C, ParameterRange::kPositive, "N m/rad"},
    {"R", &LiftParameters::R, ParameterRange::kPositive, "m"},
    {"t1", &LiftParameters::t1, ParameterRange::kNonNegative, "-"},
    {"t2", &LiftParameters::t2, ParameterRange::kNonNegative, "-"},
    {"gamma1", &LiftParameters::gamma1, ParameterRange::kNonNegative, "N m s/rad"},
    {"gamma2", &LiftParameters::gamma2, ParameterRange::kNonNegative, "N m s/rad"},
    {"gamma3", &LiftParameters::gamma3, ParameterRange::kNonNegative, "N s/m"},
};

constexpr OptionalField kOptionalFields[] = {
    {"H", &LiftParameters::H, "m"}, {"B", &LiftParameters::B, "m"},  {"d", &LiftParameters::d, "m"},
    {"N", &LiftParameters::N, "-"}, {"E", &LiftParameters::E, "Pa"},
};

/// The I-th required field's value.
template <std::size_t I>
FieldValue required_field(const LiftParameters& p) {
  return field_number(p.*kRequiredFields[I].member);
}
/// The I-th optional field's value, nothing when absent.
template <std::size_t I>
FieldValue optional_field(const LiftParameters& p) {
  return field_number(p.*kOptionalFields[I].member);
}
/// One field per entry of kRequiredFields, then of kOptionalFields.
template <std::size_t... I, std::size_t... J>
FieldTable<LiftParameters> parameter_fields(std::index_sequence<I...>, std::index_sequence<J...>) {
  return {Field<LiftParameters>{kRequiredFields[I].name, kRequiredFields[I].unit, &required_field<I>}...,
          Field<LiftParameters>{kOptionalFields[J].name, kOptionalFields[J].unit, &optional_field<J>}...};
}

std::string format_value(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::string ParameterProblem::describe() const {
  return field + " must be " + requirement + ", got " + format_value(value);
}

std::optional<ParameterProblem> LiftParameters::first_problem() const {
  for (const auto& f : kRequiredFields) {
    const double v = this->*f.member;
    if (const char* requirement = range_violation(f.range, v))
      return ParameterProblem{f.name, requirement, v};
  }
  for (const auto& f : kOptionalFields) {
    const auto& v = this->*f.member;
    if (!v) continue;
    if (const char* requirement = range_violation(ParameterRange::kPositive, *v))
      return ParameterProblem{f.name, requirement, *v};
  }
  return std::nullopt;
}

void LiftParameters::validate() const {
  if (const auto problem = first_problem()) {
    throw std::invalid_argument("lift " + (name.empty() ? std::string("<unnamed>") : name) + ": " +
                                problem->describe());
  }
}

LiftParameters LiftParameters::undamped() const {
  LiftParameters copy = *this;
  copy.gamma1 = copy.gamma2 = copy.gamma3 = 0.0;
  return copy;
}

double LiftParameters::hoist_stiffness() const { return K * R * R * (1.0 + t2) + (1.0 + t1) * C; }

double LiftParameters::sloshing_omega_squared() const { return 10.0 * kStandardGravity * h / (L * L); }

double parameter_value(const LiftParameters& p, const std::string& field) {
  for (const auto& f : kRequiredFields) {
    if (field == f.name) return p.*f.member;
  }
  for (const auto& f : kOptionalFields) {
    if (field == f.name) {
      if (!(p.*f.member)) {
        throw std::invalid_argument("lift " + p.name + " has no value for " + field);
      }
      return *(p.*f.member);
    }
  }
  throw std::invalid_argument("unknown parameter '" + field + "'");
}

ParameterField::ParameterField(const std::string& field) {
  for (const auto& f : kRequiredFields) {
    if (field == f.name) {
      required_ = f.member;
      range_ = f.range;
      return;
    }
    ++position_;
  }
  for (const auto& f : kOptionalFields) {
    if (field == f.name) {
      optional_ = f.member;
      return;
    }
    ++position_;
  }
  throw std::invalid_argument("unknown parameter '" + field + "'");
}

void set_parameter_value(LiftParameters& p, const std::string& field, double value) {
  ParameterField(field).set(p, value);
}

const char* parameter_unit(const std::string& field) {
  for (const auto& f : kRequiredFields) {
    if (field == f.name) return f.unit;
  }
  for (const auto& f : kOptionalFields) {
    if (field == f.name) return f.unit;
  }
  throw std::invalid_argument("unknown parameter '" + field + "'");
}

std::vector<std::string> parameter_names() {
  std::vector<std::string> names;
  for (const auto& f : kRequiredFields) names.emplace_back(f.name);
  for (const auto& f : kOptionalFields) names.emplace_back(f.name);
  return names;
}

bool is_parameter_name(const std::string& field) {
  for (const auto& f : kRequiredFields) {
    if (field == f.name) return true;
  }
  for (const auto& f : kOptionalFields) {
    if (field == f.name) return true;
  }
  return false;
}

template <>
const FieldTable<LiftParameters>& field_table<LiftParameters>() {
  static const FieldTable<LiftParameters> table =
      parameter_fields(std::make_index_sequence<std::size(kRequiredFields)>(),
                       std::make_index_sequence<std::size(kOptionalFields)>());
  return table;
}

}  // namespace liftdyn
