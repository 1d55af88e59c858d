"""A vectorised call over many designs equals the loop of scalar calls, bit for bit."""

import numpy as np
import pytest

import liftdyn


@pytest.fixture(scope="module")
def designs(lifts):
    """60 designs around GouPitan2 and ShuiKou: K, C, t2 and Cs varied, every field an array."""
    rng = np.random.default_rng(7)
    base = [lifts["GouPitan2"].to_dict(), lifts["ShuiKou"].to_dict()]
    rows = []
    for k in range(60):
        row = dict(base[k % 2])
        del row["name"]
        for field in ["K", "C", "t2", "Cs"]:
            row[field] *= float(rng.uniform(0.5, 2.0))
        rows.append(row)
    return {f: np.array([r[f] for r in rows]) for f in rows[0]}


def scalar_designs(designs):
    n = len(designs["K"])
    return [liftdyn.LiftParameters(**{f: v[i] for f, v in designs.items()}) for i in range(n)]


@pytest.mark.parametrize("name", ["a_cr_static", "a_cr_eigen"])
def test_critical_many_equals_the_loop(designs, name):
    many = getattr(liftdyn, name)(designs)
    loop = [getattr(liftdyn, name)(p) for p in scalar_designs(designs)]
    assert np.array_equal(many.a_cr, [c.a_cr if c.found else np.nan for c in loop], equal_nan=True)
    assert list(many.status_names()) == [c.status for c in loop]
    assert list(many.evaluations) == [c.evaluations for c in loop]
    assert many.found.all()


def test_spectral_abscissa_and_stable_many_equal_the_loop(designs):
    a = np.linspace(5.0, 40.0, len(designs["K"]))
    sigma = liftdyn.spectral_abscissa(designs, a)
    ok = liftdyn.stable(designs, a)
    loop = scalar_designs(designs)
    assert np.array_equal(sigma, [liftdyn.spectral_abscissa(p, x) for p, x in zip(loop, a)])
    assert list(ok) == [liftdyn.stable(p, x) for p, x in zip(loop, a)]
    assert 0 < ok.sum() < len(ok)
    assert np.array_equal(liftdyn.stable(designs, 30.0), [liftdyn.stable(p, 30.0) for p in loop])


def test_structured_array_broadcast_and_threads_give_the_same_result(designs, lifts):
    structured = np.zeros(len(designs["K"]), dtype=[(f, "f8") for f in designs])
    for f, v in designs.items():
        structured[f] = v
    reference = liftdyn.a_cr_static(designs).a_cr
    assert np.array_equal(liftdyn.a_cr_static(structured).a_cr, reference)
    for threads in (1, 3):
        assert np.array_equal(liftdyn.a_cr_static(designs, threads=threads).a_cr, reference)
    base = lifts["GouPitan2"].to_dict()
    Ks = np.array([1e7, 3e7, 9e7])
    many = liftdyn.a_cr_static({**base, "K": Ks})
    assert np.array_equal(many.a_cr, [liftdyn.a_cr_static(lifts["GouPitan2"].replace(K=K)).a_cr for K in Ks])
    assert np.array_equal(liftdyn.a_cr_eigen({**base, "K": Ks}, undamped=True).a_cr,
                          [liftdyn.a_cr_eigen(lifts["GouPitan2"].replace(K=K), undamped=True).a_cr for K in Ks])


def test_statuses_and_errors_of_many_designs(lifts):
    base = lifts["GouPitan2"].to_dict()
    many = liftdyn.a_cr_static({**base, "K": [3e7, 3e7]}, a_max=5.0)
    assert list(many.status_names()) == [liftdyn.a_cr_static(lifts["GouPitan2"], a_max=5.0).status] * 2
    assert np.isnan(many.a_cr).all() and not many.found.any()
    with pytest.raises(ValueError, match=r"^design 2: lift <unnamed>: K must be > 0, got -1$"):
        liftdyn.a_cr_static({**base, "K": [3e7, 3e7, -1.0, -2.0]})
    # The columns are checked one by one: the first bad design wins, and in it the first bad field in
    # the lifts file's order, in the scalar call's words; zeros pass where the scalar call allows them.
    bad = {**base, "K": [3e7, 3e7, -1.0], "gamma1": [0.0, np.nan, 0.0], "a0": [36.2, -5.0, 36.2]}
    with pytest.raises(ValueError, match=r"^design 1: lift <unnamed>: a0 must be > 0, got -5$"):
        liftdyn.a_cr_static(bad)
    with pytest.raises(ValueError, match=r"^design 1: lift <unnamed>: gamma1 must be finite, got nan$"):
        liftdyn.a_cr_eigen({**bad, "a0": 36.2})
    with pytest.raises(ValueError, match=r"^design 0: lift <unnamed>: H must be > 0, got 0$"):
        liftdyn.a_cr_static({**base, "K": [3e7], "H": [0.0]})
    assert liftdyn.a_cr_static({**base, "t1": [0.0, 2.0]}).status_names()[1] == "found"
    with pytest.raises(ValueError, match="missing field 'Cs'"):
        liftdyn.a_cr_static({k: v for k, v in base.items() if k != "Cs"})
    with pytest.raises(ValueError, match="unknown field 'Kx'"):
        liftdyn.a_cr_static({**base, "Kx": 1.0})
    with pytest.raises(ValueError, match="different lengths"):
        liftdyn.a_cr_static({**base, "K": [1e7, 2e7], "C": [1e9, 2e9, 3e9]})
    with pytest.raises(ValueError, match="threads must be >= 0"):
        liftdyn.a_cr_static({**base, "K": [1e7]}, threads=-1)
    with pytest.raises(TypeError):
        liftdyn.a_cr_static([1, 2, 3])
