#include "liftdyn/shiplift/lift_parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "liftdyn/shiplift/types.hpp"

namespace liftdyn {
namespace {

enum class Range { kPositive, kNonNegative };

struct RequiredField {
  const char* name;
  double LiftParameters::*member;
  Range range;
  const char* unit;
};

struct OptionalField {
  const char* name;
  std::optional<double> LiftParameters::*member;
  const char* unit;
};

constexpr RequiredField kRequiredFields[] = {
    {"a0", &LiftParameters::a0, Range::kPositive, "m"},
    {"L", &LiftParameters::L, Range::kPositive, "m"},
    {"h", &LiftParameters::h, Range::kPositive, "m"},
    {"m1", &LiftParameters::m1, Range::kPositive, "kg"},
    {"m2", &LiftParameters::m2, Range::kPositive, "kg"},
    {"J1", &LiftParameters::J1, Range::kPositive, "kg m^2"},
    {"J2", &LiftParameters::J2, Range::kPositive, "kg m^2"},
    {"J3", &LiftParameters::J3, Range::kPositive, "kg m^2"},
    {"Js", &LiftParameters::Js, Range::kPositive, "kg m^2"},
    {"Cs", &LiftParameters::Cs, Range::kPositive, "N m/rad"},
    {"K", &LiftParameters::K, Range::kPositive, "N/m"},
    {"C", &LiftParameters::C, Range::kPositive, "N m/rad"},
    {"R", &LiftParameters::R, Range::kPositive, "m"},
    {"t1", &LiftParameters::t1, Range::kNonNegative, "-"},
    {"t2", &LiftParameters::t2, Range::kNonNegative, "-"},
    {"gamma1", &LiftParameters::gamma1, Range::kNonNegative, "N m s/rad"},
    {"gamma2", &LiftParameters::gamma2, Range::kNonNegative, "N m s/rad"},
    {"gamma3", &LiftParameters::gamma3, Range::kNonNegative, "N s/m"},
};

constexpr OptionalField kOptionalFields[] = {
    {"H", &LiftParameters::H, "m"}, {"B", &LiftParameters::B, "m"},  {"d", &LiftParameters::d, "m"},
    {"N", &LiftParameters::N, "-"}, {"E", &LiftParameters::E, "Pa"},
};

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
    if (!std::isfinite(v)) return ParameterProblem{f.name, "finite", v};
    if (f.range == Range::kPositive && !(v > 0.0)) return ParameterProblem{f.name, "> 0", v};
    if (f.range == Range::kNonNegative && !(v >= 0.0)) return ParameterProblem{f.name, ">= 0", v};
  }
  for (const auto& f : kOptionalFields) {
    const auto& v = this->*f.member;
    if (!v) continue;
    if (!std::isfinite(*v)) return ParameterProblem{f.name, "finite", *v};
    if (!(*v > 0.0)) return ParameterProblem{f.name, "> 0", *v};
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
      return;
    }
  }
  for (const auto& f : kOptionalFields) {
    if (field == f.name) {
      optional_ = f.member;
      return;
    }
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

}  // namespace liftdyn
