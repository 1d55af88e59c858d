#include "liftdyn/shiplift/sweep.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "liftdyn/numerics/grid.hpp"
#include "liftdyn/numerics/parallel_for.hpp"
#include "liftdyn/numerics/work_limits.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/design_formulas.hpp"

namespace liftdyn {
namespace {

double required(const std::optional<double>& v, const LiftParameters& p, const char* name,
                const char* needed_by) {
  if (!v) {
    throw std::invalid_argument(
        fmt::format("{} recomputes K by Eq. (32) and needs {}, which lift {} does not have "
                    "(set it first)",
                    needed_by, name, p.name));
  }
  return *v;
}

HdDesignOptions rope_data(const LiftParameters& p) {
  HdDesignOptions o;
  o.N = p.N.value_or(kPaperRopeCount);
  o.E = p.E.value_or(kPaperRopeModulus);
  return o;
}

std::optional<double> found(const CriticalDistance& c) { return c.value(); }

std::optional<double> ratio(const std::optional<double>& x, const std::optional<double>& y) {
  if (!x || !y || *y == 0.0) return std::nullopt;
  return *x / *y;
}

SweepRow evaluate_row(const LiftParameters& base, const SweepOptions& o, double value) {
  SweepRow row;
  row.value = value;
  LiftParameters p;
  try {
    p = with_parameter(base, o.parameter, value);
    p.validate();
  } catch (const std::invalid_argument& e) {
    row.status = std::string("invalid: ") + e.what();
    return row;
  }
  std::vector<std::string> reasons;
  CriticalDistanceOptions critical;
  critical.variant = o.variant;
  LiftParameters no_counterweight_ropes = p;
  no_counterweight_ropes.t2 = kVanishingStiffnessRatio;

  row.K = p.K;
  row.R = p.R;
  row.a_cr_eq18 = a_cr_eq18(p);
  if (!row.a_cr_eq18) reasons.emplace_back("eq18: no real value");
  row.a_prime_eq23 = a_prime_eq23(p);
  row.xi_eq30 = xi_eq30(p);
  if (!row.a_prime_eq23) reasons.emplace_back("eq23: no real value (K R^2 >= (1 + t1) C)");
  row.a_dprime_eq29 = a_dprime_eq29(p);
  row.eta_eq24 = eta_eq24(p, p.t2);
  if (!row.eta_eq24) reasons.emplace_back("eq24: no real value");

  // A value that makes the model matrices overflow (t2 = 1e300) is that row's status, like a value
  // that fails validation: the other rows are still computed.
  try {
    if (p.t1 == 0.0) {
      reasons.emplace_back(
          "t1 = 0: no motor stiffness, the lift moves vertically as a rigid body and det S(a) = 0 "
          "for every a (static, eigen undefined)");
    } else {
      const CriticalDistance s0 = a_cr_static(no_counterweight_ropes, critical);
      if (!found(s0)) reasons.push_back(std::string("static at t2 -> 0: ") + enum_name(s0.status));
      row.xi_static = ratio(found(s0), row.a_dprime_eq29);
      if (p.t2 == 0.0) {
        reasons.emplace_back(
            "t2 = 0: the counterweights are free, det S(a) = 0 for every a (static, eigen undefined)");
      } else {
        const CriticalDistance s = a_cr_static(p, critical);
        row.a_cr_static = found(s);
        if (!row.a_cr_static) reasons.push_back(std::string("static: ") + enum_name(s.status));
        row.eta_static = ratio(row.a_cr_static, found(s0));
        const CriticalDistance e = a_cr_eigen(p, critical);
        row.a_cr_eigen = found(e);
        if (!row.a_cr_eigen) reasons.push_back(std::string("eigen: ") + enum_name(e.status));
      }
    }
  } catch (const std::invalid_argument& e) {
    reasons.push_back(std::string("model: ") + e.what());
  }

  for (const auto& reason : reasons) row.status += (row.status.empty() ? "" : "; ") + reason;
  if (row.status.empty()) row.status = "ok";
  return row;
}

}  // namespace

LiftParameters with_parameter(const LiftParameters& p, const std::string& name, double value) {
  if (!is_parameter_name(name)) {
    throw std::invalid_argument("unknown parameter '" + name + "'");
  }
  if (name == "H") {
    LiftParameters q = p;
    const HdDesignOptions rope = rope_data(p);
    q.H = value;
    q.K = rope_stiffness_eq32(rope.E, required(p.d, p, "d", "H"), rope.N, value);
    return q;
  }
  if (name == "d") return hd_lift(p, required(p.H, p, "H", "d"), value, rope_data(p));
  LiftParameters q = p;
  set_parameter_value(q, name, value);
  return q;
}

std::vector<SweepRow> run_sweep(const LiftParameters& base, const SweepOptions& options) {
  if (!is_parameter_name(options.parameter)) {
    throw std::invalid_argument("unknown parameter '" + options.parameter +
                                "' (any numeric column of the lifts file, e.g. K, C, R, t1, t2, H, d)");
  }
  if (!std::isfinite(options.from) || !std::isfinite(options.to) || !(options.from < options.to)) {
    throw std::invalid_argument(
        fmt::format("the range from = {} to = {} of {} is empty or inverted (both finite, from < to)",
                    options.from, options.to, options.parameter));
  }
  numerics::require_grid_points("steps", options.steps);
  LiftParameters p = base;
  for (const auto& [name, value] : options.fixed) p = with_parameter(p, name, value);
  p.validate();
  // A missing H or d is the caller's mistake (the same for every row), not a status of one row.
  if (options.parameter == "H") required(p.d, p, "d", "H");
  if (options.parameter == "d") required(p.H, p, "H", "d");

  const auto n = static_cast<std::size_t>(options.steps);
  const int end_row = options.end_row < 0 ? options.steps : options.end_row;
  if (options.first_row < 0 || options.first_row > end_row || end_row > options.steps) {
    throw std::invalid_argument(fmt::format("run_sweep: rows [{}, {}) are not within the {} steps",
                                            options.first_row, end_row, options.steps));
  }
  const auto first = static_cast<std::size_t>(options.first_row);
  const std::size_t count = static_cast<std::size_t>(end_row) - first;
  std::vector<SweepRow> rows(count);
  numerics::ProgressReporter progress(options.progress, count);
  numerics::parallel_for(
      count, numerics::resolve_threads(options.threads, count, "run_sweep"),
      [&](std::size_t k) {
        rows[k] = evaluate_row(p, options, numerics::grid_point(options.from, options.to, first + k, n));
        progress.advance(1);
      },
      progress);
  return rows;
}

template <>
const FieldTable<SweepRow>& field_table<SweepRow>() {
  using R = const SweepRow&;
  static const FieldTable<SweepRow> table = {
      {"value", "", [](R r) { return field_number(r.value); }},
      {"a_cr_eq18", "m", [](R r) { return field_number(r.a_cr_eq18); }},
      {"a_prime_eq23", "m", [](R r) { return field_number(r.a_prime_eq23); }},
      {"a_dprime_eq29", "m", [](R r) { return field_number(r.a_dprime_eq29); }},
      {"a_cr_static", "m", [](R r) { return field_number(r.a_cr_static); }},
      {"a_cr_eigen", "m", [](R r) { return field_number(r.a_cr_eigen); }},
      {"eta_eq24", "-", [](R r) { return field_number(r.eta_eq24); }},
      {"eta_static", "-", [](R r) { return field_number(r.eta_static); }},
      {"xi_eq30", "-", [](R r) { return field_number(r.xi_eq30); }},
      {"xi_static", "-", [](R r) { return field_number(r.xi_static); }},
      {"K", "N/m", [](R r) { return field_number(r.K); }},
      {"R", "m", [](R r) { return field_number(r.R); }},
      {"status", "", [](R r) -> FieldValue { return r.status; }},
  };
  return table;
}

}  // namespace liftdyn
