"""liftdyn.reliability() and liftdyn.reliability_design() give the program's numbers (json doubles are
printed round-trip, so they are compared exactly), its messages and its errors."""

import os

import pytest

import liftdyn


@pytest.fixture(scope="module")
def p(lifts):
    return lifts["GouPitan2"]


@pytest.fixture(scope="module")
def spec(data_dir):
    return os.path.join(data_dir, "uncertainty_example.csv")


SHARED = ("beta", "pf", "pf_ci95_lower", "pf_ci95_upper", "cov", "design_point", "importance",
          "a_cr_at_design_point", "model_evaluations", "model_failures", "status", "message", "method",
          "n_required", "criterion", "inputs")


@pytest.mark.parametrize("method, samples", [("form", 0), ("sorm", 0), ("importance", 1000), ("subset", 1000),
                                             ("monte-carlo", 20000)])
def test_reliability_is_the_programs(p, spec, cli_json, method, samples):
    args = ["reliability", "--lift", "GouPitan2", "--spec", spec, "--method", method, "--n-required", "1.85",
            "--seed", "7"] + (["--samples", samples] if samples else [])
    expected = cli_json(*args)
    got = liftdyn.reliability(p, spec, method=method, samples=samples, seed=7, n_required=1.85)
    for key in SHARED:
        assert getattr(got, key) == expected[key], key
    for key in ("pf_form", "pf_breitung", "pf_hohenbichler", "pf_tvedt", "levels", "failing_samples"):
        if key in expected:
            assert getattr(got, key) == expected[key], key
    assert got.to_dict()["pf"] == expected["pf"]
    assert f"ReliabilityResult(GouPitan2, {method}, n_required 1.85: Pf " in repr(got)
    assert "<table>" in got._repr_html_() and "importance" in got._repr_html_()


def test_reliability_threads_and_bad_input(p, spec):
    one = liftdyn.reliability(p, spec, method="subset", samples=500, seed=3, n_required=1.85, threads=1)
    two = liftdyn.reliability(p, spec, method="subset", samples=500, seed=3, n_required=1.85, threads=2)
    assert one.to_dict() == two.to_dict()
    with pytest.raises(ValueError, match="multiple of 10"):
        liftdyn.reliability(p, spec, method="subset", samples=105, n_required=1.85)
    with pytest.raises(ValueError, match="samples must be >= 1, got 0"):
        liftdyn.reliability(p, spec, method="importance")
    with pytest.raises(ValueError, match="method"):
        liftdyn.reliability(p, spec, method="bogus")
    with pytest.raises(ValueError, match="<spec>:2: column 'p2'"):
        liftdyn.reliability(p, {"K": ("uniform", 5, 1)}, method="form")


@pytest.mark.parametrize("vary, extra", [("a0", []), ("H,d", ["--cost", "rope"]), ("H,d", [])])
def test_reliability_design_is_the_programs(p, spec, cli_json, vary, extra):
    expected = cli_json("reliability-design", "--lift", "GouPitan2", "--spec", spec, "--n-required", "1.85",
                        "--pf-target", "1e-4", "--vary", vary, "--samples", "1000", "--seed", "2", *extra)
    got = liftdyn.reliability_design(p, spec, pf_target=1e-4, vary=vary, samples=1000, seed=2, n_required=1.85,
                                     cost=extra[1] if extra else "a-cr")
    keys = ["pf_form", "pf_check", "pf_check_ci95_lower", "pf_check_ci95_upper", "cov_check", "beta_form",
            "model_evaluations", "status", "message", "pf_target", "check_samples"]
    keys += ["a0", "delta_a0"] if vary == "a0" else ["H", "d", "cost", "cost_value", "a_cr", "K", "R",
                                                     "performance_measure", "constraint_active", "unconstrained",
                                                     "design_point", "importance"]
    for key in keys:
        assert getattr(got, key) == expected[key], key
    assert "ReliabilityDesignResult(GouPitan2, Pf <= 0.0001: " in repr(got)


def test_reliability_design_errors_are_the_programs(p, spec, cli):
    done = cli("reliability-design", "--lift", "GouPitan2", "--spec", spec, "--n-required", "3.3", "--pf-target",
               "1e-4", "--vary", "H,d", check=False)
    assert done.returncode == 2
    message = done.stderr.strip().removeprefix("liftdyn: error: ")
    with pytest.raises(ValueError) as error:
        liftdyn.reliability_design(p, spec, pf_target=1e-4, vary="H,d", n_required=3.3, samples=100)
    assert str(error.value) == message
    with pytest.raises(ValueError, match=r"pf-target must be in \(0, 0.5\), got 0.7"):
        liftdyn.reliability_design(p, spec, pf_target=0.7, vary="a0")
    with pytest.raises(ValueError, match=r"the H range \[200, 120\] is empty or inverted"):
        liftdyn.reliability_design(p, spec, pf_target=1e-4, vary="H,d", H_min=200, H_max=120)
    with pytest.raises(ValueError, match="vary"):
        liftdyn.reliability_design(p, spec, pf_target=1e-4, vary="H")


def test_reliability_plot_draws_the_importance_factors(p, spec):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r = liftdyn.reliability(p, spec, method="form", n_required=1.85)
    plot = r.plot()
    heights = [bar.get_height() for bar in plot.artists["importance"]]
    assert heights == [r.importance[name] for name in r.parameters]
    assert [t.get_text() for t in plot.axes[0].get_xticklabels()] == r.parameters
    design = liftdyn.reliability_design(p, spec, pf_target=1e-4, vary="H,d", cost="rope", n_required=1.85,
                                        samples=200)
    assert len(design.plot().artists["importance"]) == len(design.importance)
    with pytest.raises(ValueError, match="no design point"):
        liftdyn.reliability(p, spec, method="subset", samples=100, n_required=1.85).plot()
    plt.close("all")
