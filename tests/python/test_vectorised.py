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


def test_values_numpy_would_coerce_are_type_errors(lifts):
    """Complex, strings, objects, bools and dates are refused, not converted: NumPy would drop the
    imaginary part (with only a warning), parse the strings and make True 1.0."""
    base = {k: v for k, v in lifts["GouPitan2"].to_dict().items() if k != "name"}
    K = base["K"]
    for bad in [np.array([K, K], dtype=complex), np.array([K + 1e3j, K]), np.array(["3e7", "4e7"]),
                np.array([K, None], dtype=object), np.array([K, K], dtype=object), np.array([True, False]),
                np.array(["2020-01-01"] * 2, dtype="datetime64[D]"), [K, "3e7"], True, "3e7", 3e7 + 0j,
                np.complex64(3e7), np.bool_(True)]:
        for name in (liftdyn.a_cr_static, liftdyn.a_cr_eigen):
            with pytest.raises(TypeError, match=r"^designs: K must be real numbers \(int or float\), got "):
                name({**base, "K": bad})
        with pytest.raises(TypeError, match=r"^designs: t1 must be real numbers"):
            liftdyn.stable({**base, "K": [K, K], "t1": bad}, 30.0)
    structured = np.zeros(2, dtype=[(f, "f8") for f in base if f != "t2"] + [("t2", "c16")])
    with pytest.raises(TypeError, match="t2 must be real numbers"):
        liftdyn.a_cr_static(structured)
    designs = {**base, "K": [K, K]}
    for bad in [np.array([True, False]), np.array(["30", "31"]), np.array([30 + 1j, 31])]:
        with pytest.raises(TypeError, match=r"^a must be real numbers"):
            liftdyn.spectral_abscissa(designs, bad)
    p = lifts["GouPitan2"]
    for bad in ["30", True, np.bool_(True), 30 + 0j]:
        with pytest.raises(TypeError, match=r"^a must be real numbers"):
            liftdyn.spectral_abscissa(p, bad)
    with pytest.raises(TypeError, match=r"^a must be a number for one design"):
        liftdyn.stable(p, np.array([30.0]))
    # Integers, float32 and pandas-like float columns are real numbers: exactly the float64 result.
    ints = liftdyn.a_cr_static({**base, "K": np.array([30000000, 40000000]), "t1": 2})
    floats = liftdyn.a_cr_static({**base, "K": np.array([3e7, 4e7]), "t1": 2.0})
    assert np.array_equal(ints.a_cr, floats.a_cr) and ints.found.all()
    assert liftdyn.spectral_abscissa(p, np.float32(30.0)) == liftdyn.spectral_abscissa(p, 30.0)


def test_masked_arrays_are_refused(lifts):
    base = {k: v for k, v in lifts["GouPitan2"].to_dict().items() if k != "name"}
    K = np.ma.array([base["K"], -1.0], mask=[False, True])
    with pytest.raises(TypeError, match="^designs: K: masked arrays are not accepted"):
        liftdyn.a_cr_static({**base, "K": K})
    with pytest.raises(TypeError, match="masked arrays are not accepted"):
        liftdyn.a_cr_static({**base, "K": np.ma.array([base["K"]] * 2)})  # even with nothing masked
    structured = np.ma.zeros(2, dtype=[(f, "f8") for f in base])
    with pytest.raises(TypeError, match="masked arrays are not accepted"):
        liftdyn.a_cr_eigen(structured)
    with pytest.raises(TypeError, match="^a: masked arrays are not accepted"):
        liftdyn.stable({**base, "K": [base["K"]] * 2}, np.ma.array([30.0, 31.0], mask=[0, 1]))
    # The designs meant, given as such, are evaluated.
    assert liftdyn.a_cr_static({**base, "K": K.compressed()}).found.all()


def test_one_design_refuses_values_that_are_not_real_numbers(lifts):
    fields = lifts["GouPitan2"].to_dict()
    for bad in [True, np.bool_(False), 3e7 + 0j, np.complex64(3e7), np.complex128(3e7), "3e7", None]:
        with pytest.raises(TypeError, match=r"^LiftParameters: K must be a real number, got "):
            liftdyn.LiftParameters(**{**fields, "K": bad})
    p = liftdyn.LiftParameters(**{**fields, "K": np.float32(3e7), "C": np.int64(1_500_000_000)})
    assert p.K == 3e7 and p.C == 1.5e9
    with pytest.raises(TypeError, match="K must be a real number, got bool"):
        p.K = True
    with pytest.raises(TypeError, match="H must be a real number, got complex"):
        p.H = 113 + 0j
    p.H = None
    assert p.H is None and "H" not in p.to_dict()
    p.H = 100
    assert p.H == 100.0


def test_search_defaults_are_the_library_ones(lifts):
    o = liftdyn._liftdyn.RootSearchOptions()
    p = lifts["ShuiKou"]
    assert (o.a_min, o.a_max) == (1e-3, 1000.0) and o.step_ratio > 1 and o.relative_tolerance > 0
    explicit = liftdyn.a_cr_eigen(p.to_dict() | {"K": [p.K]}, a_min=o.a_min, a_max=o.a_max, step_ratio=o.step_ratio,
                                  relative_tolerance=o.relative_tolerance)
    assert np.array_equal(liftdyn.a_cr_eigen(p.to_dict() | {"K": [p.K]}).a_cr, explicit.a_cr)
    assert liftdyn.a_cr_eigen(p).a_cr == explicit.a_cr[0]
    with pytest.raises(ValueError, match=r"^root search: step_ratio must be finite and > 1, got 1$"):
        liftdyn.a_cr_static(p.to_dict() | {"K": [p.K]}, step_ratio=1.0)
