"""The reliability analysis of docs/reliability-analysis.md, as the program's ``reliability`` and
``reliability-design``: the same library calls, defaults and checks, results with the program's JSON
keys. The spec is a file's path, a pandas DataFrame or a dict, as for ``uncertainty``."""

from . import _liftdyn, _plot
from ._results import Result
from ._sampling import _spec

_H_MIN, _H_MAX, _D_MIN, _D_MAX = _liftdyn.DEFAULT_HD_BOX


class ReliabilityResult(Result):
    """Pf = P(a0 <= n_required a_cr) by one method: beta, pf with its 95 % interval and cov (sampling
    methods), the design point in physical units and the importance factors alpha^2 (parameter -> value;
    None without a design point), the evaluations, status and message, as ``liftdyn reliability``."""

    plot = _plot.reliability

    def __repr__(self):
        pf = "none" if self.pf is None else f"{self.pf:.4g}"
        interval = ("" if self.pf_ci95_lower is None
                    else f" [{self.pf_ci95_lower:.4g}, {self.pf_ci95_upper:.4g}]")
        beta = "" if self.beta is None else f", beta {self.beta:.6g}"
        return (f"ReliabilityResult({self.lift}, {self.method}, n_required {self.n_required:g}: Pf {pf}{interval}"
                f"{beta}, {self.model_evaluations} evaluations, {self.status})")


class ReliabilityDesignResult(Result):
    """The design for a target Pf, as ``liftdyn reliability-design``: a0 (vary 'a0') or H, d (vary 'H,d')
    with FORM's pf_form and the importance-sampling check pf_check with its interval."""

    plot = _plot.reliability

    def __repr__(self):
        design = (f"a0 {self.a0:.6g} m" if self.vary == "a0" and self.a0 is not None
                  else f"H {self.H:.6g} m, d {self.d:.6g} m" if self.vary == "H,d" and self.H is not None
                  else "no design")
        check = "none" if self.pf_check is None else f"{self.pf_check:.4g}"
        return (f"ReliabilityDesignResult({self.lift}, Pf <= {self.pf_target:g}: {design}, FORM {self.pf_form:.4g}, "
                f"check {check}, {self.status})" if self.pf_form is not None else
                f"ReliabilityDesignResult({self.lift}, Pf <= {self.pf_target:g}: {design}, {self.status})")


def reliability(p, spec, *, method, samples=0, seed=0, criterion="static", n_required=1.0, model="eq12",
                threads=0, target_cov=0.0, design_points=4):
    """Pf = P(a0 <= n_required a_cr) of lift p over the spec's inputs, as ``liftdyn reliability``: method
    'form' | 'sorm' | 'importance' | 'subset' | 'monte-carlo'; samples (sampling methods; subset: a level,
    a multiple of 10), seed, target_cov (> 0: rounds until the c.o.v. is met), design_points (multi-FORM).
    The same numbers for any ``threads``. A ReliabilityResult."""
    text, is_text = _spec(spec)
    return ReliabilityResult(_liftdyn._reliability(p, text, is_text, method, samples, seed, criterion, n_required,
                                                   model, threads, target_cov, _liftdyn.DEFAULT_MAX_SAMPLES,
                                                   design_points))


def reliability_design(p, spec, *, pf_target, vary, samples=_liftdyn.DEFAULT_DESIGN_CHECK_SAMPLES, seed=0,
                       criterion="static", n_required=1.0, model="eq12", threads=0, H_min=_H_MIN, H_max=_H_MAX,
                       d_min=_D_MIN, d_max=_D_MAX, cost="a-cr"):
    """The smallest mean a0 (vary='a0') or the (H, d) of least cost (vary='H,d', cost 'a-cr' | 'rope', over
    the box H_min .. d_max [m]) with Pf <= pf_target, by inverse FORM, checked by importance sampling with
    ``samples``, as ``liftdyn reliability-design``. No design of the box meeting the target raises
    ValueError with the program's message. A ReliabilityDesignResult."""
    text, is_text = _spec(spec)
    return ReliabilityDesignResult(_liftdyn._reliability_design(p, text, is_text, pf_target, vary, samples, seed,
                                                                criterion, n_required, model, threads, H_min,
                                                                H_max, d_min, d_max, cost))
