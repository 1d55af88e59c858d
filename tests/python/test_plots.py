"""plot() of the results draws the result's own numbers and returns the matplotlib objects (figure, axes,
artists) for editing; without matplotlib it raises ImportError saying so."""

import builtins

import numpy as np
import pytest

import liftdyn
from liftdyn import crane

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def p(lifts):
    return lifts["GouPitan2"]


def test_root_locus(p):
    locus = liftdyn.root_locus(p, 10, 40, 31)
    plot = locus.plot()
    assert isinstance(plot.figure, matplotlib.figure.Figure) and len(plot.axes) == 1
    assert len(plot.artists["branches"]) == 14
    assert (plot.artists["branches"][3].get_xdata() == locus.branches[:, 3].real).all()
    assert list(plot.artists["crossings"][0].get_xdata()) == [c.eigenvalue.real for c in locus.crossings]


def test_time_response_into_given_axes(p):
    sim = liftdyn.simulate(p, 18.5, t_end=20)
    figure, axes = plt.subplots(2, 1)
    plot = sim.plot(ax=axes)
    assert plot.figure is figure and plot.axes == list(axes)
    assert (plot.artists["theta"].get_ydata() == sim.q[:, liftdyn.DOFS.index("theta")]).all()


def test_sensitivity_tornado(p):
    s = liftdyn.sensitivity(p)
    plot = s.plot()
    widths = {bar.get_y(): bar.get_width() for bar in plot.artists["bars"]}
    e = s.elasticities()
    shown = sorted((v for v in e.values() if abs(v) > 1e-12), key=abs)
    assert [widths[k] for k in sorted(widths)] == shown  # largest on top
    assert plot.axes[0].get_yticklabels()[-1].get_text() in ("Cs", "K")


def test_uncertainty_histogram_marks_the_required_margin(p, data_dir):
    u = liftdyn.uncertainty(p, f"{data_dir}/uncertainty_example.csv", samples=300, seed=1, n_required=1.9)
    plot = u.plot(a0=p.a0)
    assert [b.get_height() for b in plot.artists["bars"]] == u.histogram_count.tolist()
    assert plot.artists["required"].get_xdata()[0] == pytest.approx(p.a0 / 1.9)
    assert "outside the bins" in plot.axes[0].get_title()
    assert "required" not in u.plot().artists
    tails = [b.get_height() for b in plot.artists["tails"]]
    assert tails == [u.below_histogram, u.above_histogram]
    assert sum(tails) == u.outside_histogram and sum(u.histogram_count) + sum(tails) == u.found
    assert plot.artists["tails"][0].get_x() < u.histogram_lower[0] < u.histogram_upper[-1] < \
        plot.artists["tails"][1].get_x()


def test_sensitivity_tornado_of_two_criteria(p):
    s = liftdyn.sensitivity(p)
    plot = s.plot(criterion=("static", "eq18"))
    static, eq18 = s.elasticities("static"), s.elasticities("eq18")
    names = [t.get_text() for t in plot.axes[0].get_yticklabels()]
    assert [b.get_width() for b in plot.artists["bars"]] == [static[k] for k in names]
    assert [b.get_width() for b in plot.artists["bars_eq18"]] == pytest.approx([eq18[k] for k in names], nan_ok=True)
    assert abs(static[names[-1]]) == max(abs(v) for v in static.values())


def test_modes_in_the_complex_plane(p):
    s = liftdyn.stability(p, 36.2)
    plot = s.plot()
    order = lambda z: (z.real, z.imag)  # noqa: E731
    drawn = sorted((complex(x, y) for line in plot.artists.values() for x, y in zip(line.get_xdata(), line.get_ydata())),
                   key=order)
    assert drawn == sorted(s.damp()[2], key=order)  # every eigenvalue once, exactly
    assert set(plot.artists) == {m.dominant_dof for m in s.modes}


def test_sweep_draws_its_columns_against_the_parameter(p):
    sw = liftdyn.sweep(p, "t2", 0.5, 10, 20)
    assert isinstance(sw, dict) and sw.parameter == "t2"
    plot = sw.plot(ls="--")
    assert set(plot.artists) == {k for k in sw if k.startswith("a_cr_")}
    line = plot.artists["a_cr_static"]
    assert (line.get_xdata() == sw["t2"]).all() and (line.get_ydata() == sw["a_cr_static"]).all()
    assert line.get_linestyle() == "--"
    assert list(sw.plot(columns=["eta_static"]).artists) == ["eta_static"]


def test_sobol_bars_with_intervals(p, data_dir):
    s = liftdyn.sobol(p, f"{data_dir}/uncertainty_example.csv", samples=64, seed=1, bootstrap=20)
    plot = s.plot()
    assert [b.get_height() for b in plot.artists["ST"]] == pytest.approx(s.ST.tolist())
    assert len(plot.artists["S1"]) == len(s.parameters)


def test_crane_plan_and_robustness():
    m = crane.plan("brake", "optimal", L=7, V=1.05, T=5.3)
    plot = m.plot(dt=0.05)
    assert len(plot.axes) == 3
    assert (plot.artists["u"].get_ydata() == m.sample(0.05)["u"]).all()
    r = crane.robustness(7, 1.05, steps=5)
    plot = r.plot()
    assert set(plot.artists) == set(crane.METHODS)
    assert (plot.artists["zvd"].get_ydata() == r.rows["zvd"]).all()


def test_without_matplotlib_the_error_says_so(p, monkeypatch):
    real_import = builtins.__import__

    def no_matplotlib(name, *args, **kwargs):
        if name.startswith("matplotlib"):
            raise ImportError("no matplotlib here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    with pytest.raises(ImportError, match=r"plot\(\) needs matplotlib"):
        liftdyn.root_locus(p, 10, 40, 5).plot()
    assert np.isfinite(liftdyn.a_cr_eq18(p))
