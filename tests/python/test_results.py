"""Results that show themselves: every class of the module has a readable repr (never '<... object at
0x...>'), an HTML table with a <thead> for notebooks and to_dict(); the tabular ones give to_pandas().
The classes are enumerated from the module, so a class added without an instance here fails."""

import math

import numpy as np
import pytest

import liftdyn
from liftdyn import crane


@pytest.fixture(scope="module")
def instances(lifts):
    """One instance of every result class, by class name."""
    p = lifts["GouPitan2"]
    m = crane.plan("brake", "optimal", L=7, V=1.05, T=5.3)
    spec = {"K": ("lognormal", 3.0e7, 0.05), "Cs": ("normal", 4.77e9, 2.0e8)}
    designs = {**p.to_dict(), "K": p.K * np.array([0.9, 1.0, 1.1])}
    locus = liftdyn.root_locus(p, 10, 40, 31)
    hd = liftdyn.optimize_hd(p)
    objects = [
        p, liftdyn.bundled_lift_records()[0], liftdyn.bundled_lift_table(), liftdyn._liftdyn.RootSearchOptions(),
        liftdyn.a_cr_static(p), liftdyn.eq19_terms(p), liftdyn.second_order_system(p, 36.2),
        liftdyn.stability(p, 36.2), liftdyn.stability(p, 36.2).modes[0], liftdyn.simulate(p, 18.5, t_end=5),
        liftdyn.simulate(p, 18.5, t_end=5).summary, hd, hd.eq18, hd.eq18.kkt[0], hd.eq18.summary,
        liftdyn.coeff_min(p)[0], locus, locus.crossings[0], liftdyn.batch_row(liftdyn.bundled_lift_records()[0]),
        liftdyn.a_cr_static(designs), liftdyn.uncertainty(p, spec, samples=200, seed=1),
        liftdyn.sobol(p, spec, samples=64, seed=1, bootstrap=20),
        liftdyn.reliability(p, spec, method="form", n_required=1.85),
        liftdyn.reliability_design(p, spec, pf_target=1e-4, vary="a0", n_required=1.85, samples=100),
        liftdyn.sensitivity(p), liftdyn.batch(time_domain=False), liftdyn.sweep(p, "t2", 1, 2, 3),
        crane.Pendulum(7.0), crane.TrolleyData(), crane.adaptive_damping(7, 1)[0],
        crane.shaper_impulses("zvd", 7.0)[0], m.optimal, m, m.summary(), crane.time_optimal(7, 1.05, 0.3),
        crane.robustness(7, 1.05, steps=3), crane.compare(7, 1.05),
        liftdyn.frequency_response(p, 36.2, "ground-acceleration", "chamber-pitch", from_=0.0, to=1.0, steps=3),
        liftdyn.forced_response(p, 36.2, "chamber-moment", [0.0, 1.0], [0.0, 1.0]),
        liftdyn.random_response(p, 36.2, "ground-acceleration", "white", 1e-3),
    ]
    return {type(x).__name__: x for x in objects}


@pytest.fixture(scope="module")
def all_instances(instances, data_dir):
    return {**instances, "LiftsCheck": liftdyn.lifts_check(f"{data_dir}/ship_lifts.csv")}


def result_classes():
    """Every public class of the compiled module and its crane part, and the Python results, but
    enumerations (which print their names) and exceptions."""
    found = {}
    for module in (liftdyn._liftdyn, liftdyn._liftdyn.crane, liftdyn, crane):
        for name in dir(module):
            cls = getattr(module, name)
            if not name.startswith("_") and isinstance(cls, type) and "__members__" not in vars(cls) and not issubclass(cls, BaseException) \
                    and cls.__module__.startswith("liftdyn") and cls is not liftdyn.Lifts:
                found[name] = cls
    return found


def test_every_class_has_an_instance_here(all_instances):
    missing = set(result_classes()) - set(all_instances)
    assert missing == set(), f"add an instance of {sorted(missing)} to the fixture"
    assert {"HdDesign", "RootLocus", "BatchRow", "SecondOrderSystem", "Eq19Terms", "Manoeuvre",
            "ManoeuvreSummary", "ShaperImpulse"} <= set(all_instances)


@pytest.mark.parametrize("name", sorted(result_classes()))
def test_results_show_themselves(all_instances, name):
    x = all_instances[name]
    text = repr(x)
    assert " object at 0x" not in text
    assert text.startswith(name) or text.startswith(type(x).__name__)
    d = x.to_dict()
    assert isinstance(d, dict) and d
    html = x._repr_html_()
    assert "<table>" in html and "<thead>" in html and "</tbody></table>" in html


def test_a_repr_shows_the_key_numbers_and_status(all_instances):
    hd = all_instances["HdDesign"]
    assert f"eq18.a_min={hd.eq18.a_min:.6g}" in repr(hd)
    assert f"a_cr_static_check={hd.a_cr_static_check:.6g}" in repr(hd)
    row = all_instances["BatchRow"]
    assert "name='GouPitan2'" in repr(row) and "status='ok'" in repr(row)
    assert f"a_cr_static={row.to_dict()['a_cr_static']:.6g}" in repr(row)
    m = all_instances["Manoeuvre"]
    assert "method='optimal'" in repr(m) and "status='planned'" in repr(m) and "T=5.3" in repr(m)
    assert repr(all_instances["Eq19Terms"]).startswith("Eq19Terms(A1=")
    assert "M=array(7, 7)" in repr(all_instances["SecondOrderSystem"])
    assert repr(all_instances["ShaperImpulse"]) == "ShaperImpulse(amplitude=0.25, time=0)"
    assert "psi_max=" in repr(all_instances["ManoeuvreSummary"])
    assert "crossings=[" in repr(all_instances["RootLocus"])


def test_to_dict_is_plain_data(all_instances):
    hd = all_instances["HdDesign"].to_dict()
    assert hd["eq18"]["a_min"] == all_instances["HdDesign"].eq18.a_min
    assert isinstance(hd["eq18"]["kkt"][0], dict)
    m = all_instances["Manoeuvre"].to_dict()
    assert m["T"] == 5.3 and isinstance(m["optimal"], dict)
    assert all_instances["Eq19Terms"].to_dict() == {k: getattr(all_instances["Eq19Terms"], k)
                                                    for k in ("A1", "A2", "B1", "B2", "B3")}


def test_html_of_a_table_has_its_columns(all_instances):
    html = all_instances["Sensitivity"]._repr_html_()
    assert "<th>parameter</th>" in html and "<th>elasticity_static</th>" in html and "<td>a0</td>" in html and "<td>K</td>" not in html
    assert "8 more rows" in html  # 18 parameters, 10 shown


TABULAR = {"Simulation": ("t", "theta"), "RootLocus": ("a", "lambda_13"), "Stability": ("natural_frequency",),
           "CriticalDistances": ("a_cr", "status"), "UncertaintyResult": ("bin_lower", "count"),
           "SobolResult": ("parameter", "ST"), "Sensitivity": ("parameter", "elasticity_eq18"),
           "BatchTable": ("name", "a_cr_static"), "LiftsCheck": ("name", "K", "source"),
           "Robustness": ("length_error", "zvd"), "Comparison": ("method", "status"), "Sweep": ("t2", "a_cr_static")}


@pytest.mark.parametrize("name", sorted(TABULAR))
def test_to_pandas(all_instances, name):
    pandas = pytest.importorskip("pandas")
    frame = all_instances[name].to_pandas()
    assert isinstance(frame, pandas.DataFrame) and len(frame) > 0
    for column in TABULAR[name]:
        assert column in frame.columns


def test_to_pandas_values(all_instances):
    pytest.importorskip("pandas")
    sim = all_instances["Simulation"]
    frame = sim.to_pandas()
    assert frame["theta"].tolist() == sim.q[:, liftdyn.DOFS.index("theta")].tolist()
    assert all_instances["BatchTable"].to_pandas()["a_cr_static"].tolist() == \
        all_instances["BatchTable"].table["a_cr_static"].tolist()


def test_to_pandas_refuses_a_result_that_is_not_a_table(all_instances):
    with pytest.raises(AttributeError):
        all_instances["Eq19Terms"].to_pandas()


def test_to_pandas_without_pandas_says_so(all_instances, monkeypatch):
    import builtins
    real_import = builtins.__import__

    def no_pandas(name, *args, **kwargs):
        if name == "pandas":
            raise ImportError("no pandas here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    with pytest.raises(ImportError, match="to_pandas\\(\\) needs pandas"):
        all_instances["Sensitivity"].to_pandas()


def test_modal_data_as_control_damp(lifts):
    s = liftdyn.stability(lifts["GouPitan2"], 36.2)
    wn, zeta, poles = s.damp()
    assert wn.shape == zeta.shape == poles.shape == (14,)
    # Independently of the modal table: |lambda| and -Re / |lambda| of the same eigenvalues.
    assert np.allclose(wn, np.abs(poles), rtol=1e-12)
    assert np.allclose(zeta, -poles.real / np.abs(poles), rtol=1e-9, atol=1e-15)
    assert sorted(poles, key=lambda z: (z.real, z.imag)) == pytest.approx(
        sorted(s.eigenvalues, key=lambda z: (z.real, z.imag)), rel=1e-12)
    w2, z2, p2 = liftdyn.damp(lifts["GouPitan2"], 36.2)
    assert (w2 == wn).all() and (p2 == poles).all()


def test_time_series_as_solve_ivp(lifts):
    sim = liftdyn.simulate(lifts["GouPitan2"], 18.5, t_end=2, dt=0.5)
    assert sim.y.shape == (14, len(sim.t)) and (sim.y[:, 2] == sim.x[2]).all()
    assert sim.q.shape == (len(sim.t), 7)  # the contract's (n, 7), as the program's csv rows


def test_nan_free_repr_of_missing_values(all_instances):
    c = all_instances["Comparison"]
    assert math.isnan(c.methods["residual_minus10"][-1]) or c.methods["status"][-1] == "ok"
    assert "nan" not in repr(c)
