"""The loads of the forced model, as the program's commands: ``frequency_response`` (liftdyn
frequency-response), ``forced_response`` (liftdyn forced-response, the record given as arrays or a file)
and ``random_response`` (liftdyn random-response). The same library calls, so the same numbers."""

import numpy as np

from . import _liftdyn
from ._plot import Plot, _axes
from ._results import Result


class FrequencyResponse(Result):
    """``liftdyn frequency-response``: omega [rad/s], magnitude [unit: output over input], phase [rad]
    (arrays), the grid's peak (peak_omega, peak_magnitude) and the H-infinity norm (hinf_norm, hinf_omega,
    hinf_status, hinf_message)."""

    _key_fields = ("input", "output", "unit", "peak_omega", "peak_magnitude", "hinf_norm", "hinf_omega",
                   "hinf_status", "omega")

    @property
    def _columns(self):
        return {"omega": self.omega, "magnitude": self.magnitude, "phase": self.phase}

    _table = "_columns"

    def plot(self, ax=None):
        """Bode plot: |H| (log scale) and arg H [rad] against omega [rad/s], the H-infinity norm marked."""
        figure, axes = _axes(ax, 2)
        magnitude = axes[0].semilogy(self.omega, self.magnitude, lw=1)[0]
        artists = {"magnitude": magnitude, "phase": axes[1].plot(self.omega, self.phase, lw=1)[0]}
        if np.isfinite(self.hinf_norm):
            artists["hinf"] = axes[0].axhline(self.hinf_norm, color="tab:red", ls="--",
                                              label=f"H-infinity norm {self.hinf_norm:.4g}")
            axes[0].legend(loc="best")
        axes[0].set_ylabel(f"|H| [{self.unit}]")
        axes[1].set_ylabel("arg H [rad]")
        axes[1].set_xlabel("omega [rad/s]")
        axes[0].set_title(f"{self.output} / {self.input}")
        return Plot(figure, axes, artists)


def frequency_response(p, a, input, output, *, from_, to, steps, model="eq12"):
    """H(i omega) of one load and one response on omega = from_ .. to [rad/s] in `steps` points, with
    its peak and H-infinity norm, as ``liftdyn frequency-response``. A FrequencyResponse."""
    d = _liftdyn._frequency_response(p, a, input, output, from_, to, steps, model)
    return FrequencyResponse({"input": input, "output": output, **d})


class ForcedResponse(Result):
    """``liftdyn forced-response``: t [s] (the record's samples), y (dict output -> array, each in its
    unit), the peaks (peak, peak_value, peak_time: dicts output -> value), units, status, message."""

    _key_fields = ("input", "status", "t", "y", "peak")

    @property
    def _columns(self):
        return {"t": self.t, **self.y}

    _table = "_columns"

    def plot(self, ax=None, outputs=("chamber-pitch", "rope-force-1", "shaft-torque")):
        """The outputs against t [s], each peak marked (the outputs given that the result has)."""
        names = [n for n in outputs if n in self.y] or list(self.y)[:3]
        figure, axes = _axes(ax, len(names))
        artists = {}
        for axis, name in zip(axes, names):
            artists[name] = axis.plot(self.t, self.y[name], lw=1)[0]
            axis.plot([self.peak_time[name]], [self.peak_value[name]], "rx")
            axis.set_ylabel(f"{name} [{self.units[name]}]")
        axes[-1].set_xlabel("t [s]")
        axes[0].set_title(f"response to {self.input}")
        return Plot(figure, axes, artists)


def forced_response(p, a, input, t=None, value=None, *, record=None, outputs=None, model="eq12"):
    """The response to one sampled load from rest, the load linear between samples and each step exact,
    as ``liftdyn forced-response``: the record as arrays t [s], value [input unit], or as a t,value CSV
    file (record=PATH; the program's reader and its messages). A ForcedResponse."""
    if record is not None:
        if t is not None or value is not None:
            raise ValueError("give the record as t and value, or as record=PATH, not both")
        t, value = _liftdyn._read_load_record(str(record))
    elif t is None or value is None:
        raise ValueError("give the record as t and value (arrays), or as record=PATH")
    t = np.asarray(t, dtype=float).ravel()
    value = np.asarray(value, dtype=float).ravel()
    d = _liftdyn._forced_response(p, a, input, t.tolist(), value.tolist(), outputs, model)
    return ForcedResponse(d)


class RandomResponse(Result):
    """``liftdyn random-response``: rows (dict of arrays: output, rms, unit, rms_rate, upcrossing_rate,
    peak_factor, expected_peak, status, message; NaN where a value does not exist, status says why),
    and the input, spectrum, S0, duration, status, message."""

    _table = "rows"
    _key_fields = ("input", "spectrum", "S0", "duration", "status", "message")

    def plot(self, ax=None):
        """rms of every output relative to its largest (the units differ) as bars, the expected peak beside
        where there is one."""
        figure, (axis,) = _axes(ax)
        x = np.arange(len(self.rows["output"]))
        rms = np.asarray(self.rows["rms"], dtype=float)
        peak = np.asarray(self.rows["expected_peak"], dtype=float)
        scale = np.where(np.isfinite(peak) & (peak > 0), peak, rms)
        scale = np.where(np.isfinite(scale) & (scale > 0), scale, 1.0)
        bars = axis.bar(x - 0.2, rms / scale, width=0.4, label="rms")
        peaks = axis.bar(x + 0.2, np.nan_to_num(peak / scale), width=0.4, label="expected peak")
        axis.set_xticks(x, self.rows["output"], rotation=60, ha="right")
        axis.set_ylabel("relative to the larger of the two [-]")
        axis.set_title(f"{self.spectrum} {self.input}, S0 = {self.S0:g}")
        axis.legend(loc="best")
        return Plot(figure, [axis], {"rms": bars, "expected_peak": peaks})


def random_response(p, a, input, spectrum, S0, *, omega_g=None, zeta_g=None, omega_f=None, zeta_f=None,
                    duration=None, model="eq12"):
    """Stationary rms (and, with a duration [s], Davenport's expected peak) of every output under white
    noise or a Kanai-Tajimi / Clough-Penzien load on `input`, exactly by a Lyapunov equation, as ``liftdyn
    random-response``; S0 two-sided per rad/s. A RandomResponse; an unstable model has status 'unstable'
    and no numbers."""
    needed = {"white": (), "kanai-tajimi": ("omega_g", "zeta_g"),
              "clough-penzien": ("omega_g", "zeta_g", "omega_f", "zeta_f")}
    if spectrum not in needed:
        raise ValueError(f"unknown spectrum {spectrum!r} (expected one of: {', '.join(needed)})")
    given = {"omega_g": omega_g, "zeta_g": zeta_g, "omega_f": omega_f, "zeta_f": zeta_f}
    for name, v in given.items():
        if name in needed[spectrum] and v is None:
            raise ValueError(f"spectrum {spectrum!r} needs {name}")
        if name not in needed[spectrum] and v is not None:
            raise ValueError(f"{name} does not apply to spectrum {spectrum!r}")
    values = {k: (0.0 if v is None else float(v)) for k, v in given.items()}
    d = _liftdyn._random_response(p, a, input, spectrum, float(S0), values["omega_g"], values["zeta_g"],
                                  values["omega_f"], values["zeta_f"], duration, model)
    return RandomResponse(d)
