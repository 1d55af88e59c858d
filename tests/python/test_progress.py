"""progress= of the long calls (liftdyn/_progress.py): the counts rise monotonically from 0 to the
total, a callable's exception stops the work and propagates, and the results are the same with and
without reports; uncertainty and sobol agree with the program."""

import os

import numpy as np
import pytest

import liftdyn


@pytest.fixture(scope="module")
def designs(lifts):
    p = lifts["GouPitan2"]
    n = 3000
    return {**{k: v for k, v in p.to_dict().items() if k != "name"}, "K": p.K * np.linspace(0.8, 1.25, n)}


def recorder():
    calls = []

    def record(done, total):
        calls.append((done, total))

    return calls, record


def check_counts(calls, total):
    assert calls[0] == (0, total)
    assert calls[-1] == (total, total)
    assert [c[1] for c in calls] == [total] * len(calls)
    done = [c[0] for c in calls]
    assert done == sorted(done)
    assert done.count(total) == 1


@pytest.mark.parametrize("threads", [1, 2])
def test_vectorised_calls_count_designs_and_change_no_result(designs, threads):
    n = len(designs["K"])
    plain = liftdyn.a_cr_eigen(designs, threads=threads)
    calls, record = recorder()
    reported = liftdyn.a_cr_eigen(designs, threads=threads, progress=record)
    check_counts(calls, n)
    assert plain.a_cr.tobytes() == reported.a_cr.tobytes()
    assert np.array_equal(plain.status, reported.status)
    assert np.array_equal(plain.evaluations, reported.evaluations)
    for call in (liftdyn.spectral_abscissa, liftdyn.stable):
        calls, record = recorder()
        with_reports = call(designs, 30.0, threads=threads, progress=record)
        check_counts(calls, n)
        assert np.array_equal(call(designs, 30.0, threads=threads), with_reports)
    calls, record = recorder()
    liftdyn.a_cr_static(designs, threads=threads, progress=record)
    check_counts(calls, n)


class Stop(Exception):
    pass


def test_an_exception_of_the_callable_stops_the_work_and_propagates(designs, lifts, data_dir):
    seen = []

    def stop_after_start(done, total):
        seen.append(done)
        if len(seen) == 2:
            raise Stop("enough")

    big = {**designs, "K": lifts["GouPitan2"].K * np.linspace(0.8, 1.25, 200_000)}
    with pytest.raises(Stop, match="enough"):
        liftdyn.a_cr_eigen(big, progress=stop_after_start)
    assert len(seen) == 2 and seen[1] < 200_000
    seen.clear()
    spec = os.path.join(data_dir, "uncertainty_example.csv")
    with pytest.raises(Stop):
        liftdyn.uncertainty(lifts["GouPitan2"], spec, samples=400_000, seed=1, progress=stop_after_start)
    seen.clear()
    with pytest.raises(Stop):
        liftdyn.sobol(lifts["GouPitan2"], spec, samples=100_000, seed=1, progress=stop_after_start)


def test_progress_must_be_none_a_bool_or_a_callable(designs):
    with pytest.raises(TypeError, match="progress must be"):
        liftdyn.a_cr_static(designs, progress="yes")


def test_progress_true_without_tqdm_writes_one_line_on_stderr(designs, monkeypatch, capsys):
    import builtins
    real_import = builtins.__import__

    def no_tqdm(name, *args, **kwargs):
        if name.startswith("tqdm"):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_tqdm)
    liftdyn.a_cr_static(designs, progress=True)
    err = capsys.readouterr().err
    n = len(designs["K"])
    assert err.startswith(f"\ra_cr_static: 0 of {n}")
    assert err.endswith(f"\ra_cr_static: {n} of {n}\n")


def test_progress_true_uses_tqdm_when_installed(designs, monkeypatch):
    import sys
    import types
    bars = []

    class FakeBar:
        def __init__(self, total, desc):
            self.total, self.desc, self.n, self.closed = total, desc, 0, False
            bars.append(self)

        def update(self, k):
            assert k >= 0
            self.n += k

        def close(self):
            self.closed = True

    auto = types.ModuleType("tqdm.auto")
    auto.tqdm = FakeBar
    package = types.ModuleType("tqdm")
    package.auto = auto
    monkeypatch.setitem(sys.modules, "tqdm", package)
    monkeypatch.setitem(sys.modules, "tqdm.auto", auto)
    liftdyn.a_cr_eigen(designs, progress=True)
    n = len(designs["K"])
    assert len(bars) == 1
    assert (bars[0].total, bars[0].desc, bars[0].n, bars[0].closed) == (n, "a_cr_eigen", n, True)


def test_uncertainty_is_the_programs_with_and_without_progress(lifts, data_dir, cli_json):
    spec = os.path.join(data_dir, "uncertainty_example.csv")
    for criterion in ("static", "eigen"):
        printed = cli_json("uncertainty", "--lift", "GouPitan2", "--spec", spec, "--samples", "2000", "--seed", "3",
                           "--criterion", criterion, "--n-required", "1.5")
        calls, record = recorder()
        with_reports = liftdyn.uncertainty(lifts["GouPitan2"], spec, samples=2000, seed=3, criterion=criterion,
                                           n_required=1.5, progress=record)
        check_counts(calls, 2000)
        plain = liftdyn.uncertainty(lifts["GouPitan2"], spec, samples=2000, seed=3, criterion=criterion,
                                    n_required=1.5, threads=1)
        for key in ("found", "failed", "unstable_at_a0", "below_required", "mean_a_cr", "sd_a_cr", "p_unstable",
                    "p_below_required", "quantiles_a_cr"):
            assert getattr(plain, key) == getattr(with_reports, key), key
        assert np.array_equal(plain.histogram_count, with_reports.histogram_count)
        statistics = {row["statistic"]: row for row in printed["statistics"]}
        assert statistics["mean_a_cr"]["value"] == with_reports.mean_a_cr["value"]
        assert statistics["p_below_required"]["ci95_upper"] == with_reports.p_below_required["ci95_upper"]
        assert printed["outcomes"]["found"] == with_reports.found
        assert [b["count"] for b in printed["histogram"]] == list(with_reports.histogram_count)
    assert "UncertaintyResult(GouPitan2, eigen, 2000 samples" in repr(with_reports)
    assert with_reports.to_dict()["samples"] == 2000


def test_sobol_is_the_programs_with_and_without_progress(lifts, data_dir, cli_json):
    spec = os.path.join(data_dir, "uncertainty_example.csv")
    printed = cli_json("sobol", "--lift", "GouPitan2", "--spec", spec, "--samples", "1500", "--seed", "4")
    calls, record = recorder()
    with_reports = liftdyn.sobol(lifts["GouPitan2"], spec, samples=1500, seed=4, progress=record)
    check_counts(calls, 1500)
    plain = liftdyn.sobol(lifts["GouPitan2"], spec, samples=1500, seed=4, threads=1)
    for key in ("S1", "S1_ci95_lower", "S1_ci95_upper", "ST", "ST_ci95_lower", "ST_ci95_upper"):
        assert getattr(plain, key).tobytes() == getattr(with_reports, key).tobytes(), key
    rows = {row["parameter"]: row for row in printed["indices"]}
    assert with_reports.parameters == list(rows)
    for i, name in enumerate(with_reports.parameters):
        assert rows[name]["S1"] == with_reports.S1[i]
        assert rows[name]["ST_ci95_upper"] == with_reports.ST_ci95_upper[i]
    assert printed["model_evaluations"] == with_reports.model_evaluations


def test_a_spec_as_a_dict_or_text_is_read_by_the_programs_reader(lifts, data_dir):
    spec = os.path.join(data_dir, "uncertainty_example.csv")
    with open(spec) as f:
        rows = [line.strip().split(",") for line in f if line.strip() and not line.startswith("#")][1:]
    as_dict = {r[0]: tuple(float(c) if c and c[0] in "-.0123456789" else (c or None) for c in r[1:]) for r in rows}
    from_file = liftdyn.uncertainty(lifts["GouPitan2"], spec, samples=500, seed=2)
    from_dict = liftdyn.uncertainty(lifts["GouPitan2"], as_dict, samples=500, seed=2)
    assert from_file.mean_a_cr == from_dict.mean_a_cr
    with pytest.raises(ValueError, match="<spec>:2"):
        liftdyn.uncertainty(lifts["GouPitan2"], {"K": ("normal", 3e7, -1.0)}, samples=10, seed=1)
    with pytest.raises(ValueError, match="samples must be <= 10"):
        liftdyn.uncertainty(lifts["GouPitan2"], spec, samples=10**12, seed=1)
