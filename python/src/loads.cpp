/// The loads of the forced model (state_space.hpp): frequency response, forced response to a sampled
/// load and stationary random response, each the library call of the program's command, returned as
/// dicts of arrays that python/liftdyn/_loads.py wraps in result objects.

#include "bindings.hpp"
#include "liftdyn/io/load_record_file.hpp"
#include "liftdyn/shiplift/forced_response.hpp"
#include "liftdyn/shiplift/frequency_response.hpp"
#include "liftdyn/shiplift/random_response.hpp"

namespace liftdyn::python {
namespace {

py::object optional_number(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}

}  // namespace

void bind_loads(py::module_& m) {
  m.def(
      "_read_load_record",
      [](const std::string& path) {
        const LoadRecord r = read_load_record(path);
        return py::make_tuple(py::array_t<double>(static_cast<py::ssize_t>(r.t.size()), r.t.data()),
                              py::array_t<double>(static_cast<py::ssize_t>(r.value.size()), r.value.data()));
      },
      py::arg("path"));
  m.def(
      "_frequency_response",
      [](const LiftParameters& p, double a, const std::string& input, const std::string& output, double from,
         double to, int steps, const std::string& model) {
        const LoadInput in = parse_enum<LoadInput>(input);
        const ResponseOutput out = parse_enum<ResponseOutput>(output);
        FrequencyResponse r;
        {
          py::gil_scoped_release release;
          r = frequency_response(state_space(p, a, {in}, {out}, parse_enum<ModelVariant>(model)), 0, 0, from,
                                 to, steps);
        }
        py::dict d;
        d["omega"] = py::array_t<double>(static_cast<py::ssize_t>(r.omega.size()), r.omega.data());
        d["magnitude"] =
            py::array_t<double>(static_cast<py::ssize_t>(r.magnitude.size()), r.magnitude.data());
        d["phase"] = py::array_t<double>(static_cast<py::ssize_t>(r.phase.size()), r.phase.data());
        d["peak_omega"] = r.peak_omega;
        d["peak_magnitude"] = r.peak_magnitude;
        d["hinf_norm"] = r.hinf.norm;
        d["hinf_omega"] = r.hinf.status == HinfStatus::kUnstable ? std::nan("") : r.hinf.omega;
        d["hinf_status"] = enum_name(r.hinf.status);
        d["hinf_message"] = r.hinf.message;
        d["unit"] = std::string(unit_of(out)) + "/(" + unit_of(in) + ")";
        return d;
      },
      py::arg("p"), py::arg("a"), py::arg("input"), py::arg("output"), py::arg("from_"), py::arg("to"),
      py::arg("steps"), py::arg("model"));
  m.def(
      "_forced_response",
      [](const LiftParameters& p, double a, const std::string& input, std::vector<double> t,
         std::vector<double> value, std::optional<std::vector<std::string>> outputs,
         const std::string& model) {
        const LoadInput in = parse_enum<LoadInput>(input);
        const std::vector<ResponseOutput> outs =
            outputs ? parse_enum_list<ResponseOutput>(*outputs) : every_response_output();
        ForcedResponse r;
        {
          py::gil_scoped_release release;
          r = forced_response(state_space(p, a, {in}, outs, parse_enum<ModelVariant>(model)), 0,
                              LoadRecord{std::move(t), std::move(value)});
        }
        py::dict y, peak, peak_value, peak_time, units;
        for (std::size_t j = 0; j < outs.size(); ++j) {
          const char* name = enum_name(outs[j]);
          const Eigen::VectorXd column = r.y.col(static_cast<Eigen::Index>(j));
          y[name] = py::array_t<double>(column.size(), column.data());
          peak[name] = r.peaks[j].peak;
          peak_value[name] = r.peaks[j].value;
          peak_time[name] = r.peaks[j].time;
          units[name] = unit_of(outs[j]);
        }
        py::dict d;
        d["input"] = input;
        d["t"] = py::array_t<double>(static_cast<py::ssize_t>(r.t.size()), r.t.data());
        d["y"] = y;
        d["peak"] = peak;
        d["peak_value"] = peak_value;
        d["peak_time"] = peak_time;
        d["units"] = units;
        d["status"] = enum_name(r.summary.status);
        d["message"] = r.summary.message;
        return d;
      },
      py::arg("p"), py::arg("a"), py::arg("input"), py::arg("t"), py::arg("value"), py::arg("outputs"),
      py::arg("model"));
  m.def(
      "_random_response",
      [](const LiftParameters& p, double a, const std::string& input, const std::string& spectrum, double S0,
         double omega_g, double zeta_g, double omega_f, double zeta_f, std::optional<double> duration,
         const std::string& model) {
        const LoadInput in = parse_enum<LoadInput>(input);
        const GroundSpectrum s{parse_enum<SpectrumKind>(spectrum), S0, omega_g, zeta_g, omega_f, zeta_f};
        const std::vector<ResponseOutput> outs = every_response_output();
        RandomResponse r;
        {
          py::gil_scoped_release release;
          r = random_response(state_space(p, a, {in}, outs, parse_enum<ModelVariant>(model)), 0, s, duration);
        }
        py::list names, units, status, message;
        const auto n = static_cast<py::ssize_t>(outs.size());
        py::array_t<double> rms(n), rms_rate(n), rate(n), factor(n), peak(n);
        const auto put = [](py::array_t<double>& a, py::ssize_t k, const std::optional<double>& v) {
          a.mutable_at(k) = v ? *v : std::nan("");
        };
        for (py::ssize_t k = 0; k < n; ++k) {
          const OutputStatistics& o = r.outputs[static_cast<std::size_t>(k)];
          names.append(enum_name(outs[static_cast<std::size_t>(k)]));
          units.append(unit_of(outs[static_cast<std::size_t>(k)]));
          put(rms, k, o.rms);
          put(rms_rate, k, o.rms_rate);
          put(rate, k, o.upcrossing_rate);
          put(factor, k, o.peak_factor);
          put(peak, k, o.expected_peak);
          status.append(enum_name(o.status));
          message.append(o.message);
        }
        py::dict rows;
        rows["output"] = names;
        rows["rms"] = rms;
        rows["unit"] = units;
        rows["rms_rate"] = rms_rate;
        rows["upcrossing_rate"] = rate;
        rows["peak_factor"] = factor;
        rows["expected_peak"] = peak;
        rows["status"] = status;
        rows["message"] = message;
        py::dict d;
        d["input"] = input;
        d["spectrum"] = spectrum;
        d["S0"] = S0;
        d["duration"] = optional_number(duration);
        d["status"] = enum_name(r.status);
        d["message"] = r.message;
        d["rows"] = rows;
        return d;
      },
      py::arg("p"), py::arg("a"), py::arg("input"), py::arg("spectrum"), py::arg("S0"), py::arg("omega_g"),
      py::arg("zeta_g"), py::arg("omega_f"), py::arg("zeta_f"), py::arg("duration"), py::arg("model"));
}

}  // namespace liftdyn::python
