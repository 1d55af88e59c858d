#include "liftdyn/crane/model_response.hpp"

#include <algorithm>
#include <cmath>

#include "crane/count_slack.hpp"
#include "internal/argument_checks.hpp"

namespace liftdyn::crane {

using numerics::IntegrationSummary;
using numerics::rk45_integrate;
using numerics::Rk45Step;

namespace {

/// RK45 tolerances of the responses (docs/crane.md): on paper 2's own model a response must reproduce
/// the exact terminal state to 1e-9 (tests/crane/model_response_test.cpp), so the integration error
/// stays two decades under that; the states are O(1) m, m/s and rad or smaller, so atol sits two
/// decades under rtol for the sway that a good plan leaves near 0.
constexpr double kResponseRtol = 1e-11;
constexpr double kResponseAtol = 1e-13;

}  // namespace

numerics::Rk45Options response_rk45_options() {
  numerics::Rk45Options o;
  o.rtol = kResponseRtol;
  o.atol = kResponseAtol;
  return o;
}

namespace {

using Visit = std::function<void(double, const SwayState&, double)>;

// Integrates the model under the plan, calling visit at t = 0 and at every step end and midpoint, and
// sample at each of `times` (ascending, in [0, T]) from the dense output.
ModelResponse drive(const Manoeuvre& m, const SwayModel& model, const std::vector<double>& times,
                    const Visit& visit, const Visit& sample) {
  ModelResponse r;
  std::size_t next = 0;
  const auto emit = [&](double t, const SwayState& x, double u) {
    r.psi_max = std::max(r.psi_max, std::abs(x[0]));
    if (visit) visit(t, x, u);
  };
  const auto emit_sample = [&](double t, const SwayState& x, double u) {
    if (sample) sample(t, x, u);
  };
  const numerics::Rk45Options rk45 = response_rk45_options();
  if (m.request.method != Method::kOptimal) {
    SwayState x = m.start;
    double t0 = 0.0;
    emit(0.0, x, m.stages.empty() ? 0.0 : m.stages.front().u);
    for (const ControlStage& stage : m.stages) {
      const double u = stage.u;
      const auto rhs = [&](double t, const SwayState& y, SwayState& dydt) {
        dydt << y[1], sway_acceleration(model, t, y[0], y[1], u), u;
      };
      const auto observer = [&](const Rk45Step<3>& step) {
        for (; next < times.size() && times[next] <= step.t_end(); ++next)
          emit_sample(times[next], step.interpolate(times[next]), u);
        const double mid = 0.5 * (step.t_begin() + step.t_end());
        emit(mid, step.interpolate(mid), u);
        emit(step.t_end(), step.x_end(), u);
        return true;
      };
      const IntegrationSummary s = rk45_integrate(rhs, t0, t0 + stage.duration, x, rk45, observer);
      if (s.failed()) r.status = s.status;
      t0 += stage.duration;
    }
    for (; next < times.size(); ++next)
      emit_sample(times[next], x, m.stages.empty() ? 0.0 : m.stages.back().u);
    r.terminal = x;
  } else {
    const OptimalControlProblem planned =
        m.controlled ? m.controlled->problem
                     : OptimalControlProblem{
                           SwayModel::linear(m.request.pendulum), m.request.task, m.request.V, m.T, {}};
    const Eigen::Vector3d lambda0 =
        m.controlled ? m.controlled->lambda0 : Eigen::Vector3d(m.optimal.initial.tail<3>());
    using Vector10 = Eigen::Matrix<double, 10, 1>;
    Vector10 z;
    z << optimal_control_start(planned, lambda0), m.start;
    const auto control = [&](double t, const Vector10& y) {
      return optimal_control_law(planned, t, y.head<7>());
    };
    const auto rhs = [&](double t, const Vector10& y, Vector10& dydt) {
      const double u = control(t, y);
      dydt.head<7>() = optimal_control_rhs(planned, t, y.head<7>());
      dydt.tail<3>() << y[8], sway_acceleration(model, t, y[7], y[8], u), u;
    };
    emit(0.0, z.tail<3>(), control(0.0, z));
    const auto observer = [&](const Rk45Step<10>& step) {
      for (; next < times.size() && times[next] <= step.t_end(); ++next) {
        const Vector10 y = step.interpolate(times[next]);
        emit_sample(times[next], y.tail<3>(), control(times[next], y));
      }
      const double mid = 0.5 * (step.t_begin() + step.t_end());
      const Vector10 ym = step.interpolate(mid);
      emit(mid, ym.tail<3>(), control(mid, ym));
      emit(step.t_end(), step.x_end().tail<3>(), control(step.t_end(), step.x_end()));
      return true;
    };
    const IntegrationSummary s = rk45_integrate(rhs, 0.0, m.T, z, rk45, observer);
    if (s.failed()) r.status = s.status;
    for (; next < times.size(); ++next) emit_sample(times[next], z.tail<3>(), control(m.T, z));
    r.terminal = z.tail<3>();
  }
  r.residual = sway_amplitude(model, m.T, r.terminal[0], r.terminal[1]);
  return r;
}

}  // namespace

ModelResponse model_response(const Manoeuvre& manoeuvre, const SwayModel& model, const Visit& visit) {
  return drive(manoeuvre, model, {}, visit, {});
}

std::vector<MotionPoint> sample_response(const Manoeuvre& manoeuvre, const SwayModel& model,
                                         const TrolleyData& trolley, double dt) {
  detail::require_positive("dt", dt);
  const double T = manoeuvre.T;
  if (std::ceil(T / dt) >= kMaxSamples)
    throw std::invalid_argument(
        fmt::format("dt = {} s gives more than {} points over T = {} s", dt, kMaxSamples, T));
  std::vector<double> times;
  for (long i = 0; i * dt < T * (1.0 - detail::kCountSlack); ++i) times.push_back(i * dt);
  times.push_back(T);
  std::vector<MotionPoint> points;
  drive(manoeuvre, model, times, {}, [&](double t, const SwayState& x, double u) {
    points.push_back({t, x[0], x[1], x[2], u, drive_force(trolley, model, t, x, u)});
  });
  return points;
}

}  // namespace liftdyn::crane

namespace liftdyn {

template <>
const FieldTable<crane::ModelResponse>& field_table<crane::ModelResponse>() {
  using R = const crane::ModelResponse&;
  static const FieldTable<crane::ModelResponse> table = {
      {"status", "", [](R r) { return field_enum(r.status); }},
      {"residual", "rad", [](R r) { return field_number(r.residual); }},
      {"psi_max", "rad", [](R r) { return field_number(r.psi_max); }},
      {"terminal_psi", "rad", [](R r) { return field_number(r.terminal[0]); }},
      {"terminal_psi_dot", "rad/s", [](R r) { return field_number(r.terminal[1]); }},
      {"terminal_v", "m/s", [](R r) { return field_number(r.terminal[2]); }},
  };
  return table;
}

}  // namespace liftdyn
