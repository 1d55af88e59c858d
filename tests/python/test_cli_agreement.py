"""The Python results are the C++ results: bit for bit against the program's json (round-trip
doubles) and csv output (see conftest.same_as_printed) on the bundled lifts and on crane cases."""

import os

import numpy as np
import pytest

import liftdyn
from conftest import same_as_printed

LIFTS = [r.parameters.name for r in liftdyn.bundled_lift_records()]


def tri_state(value):
    """The JSON tri-state (true, false, "unresolved") as Python's (True, False, None)."""
    return None if value == "unresolved" else value


def test_tri_state_verdicts(cli, cli_json, data_dir):
    # The template's gammas are 0: unresolved everywhere (None in Python), never False.
    template = os.path.join(str(data_dir), "lift_template.csv")
    row = cli_json("batch", "--no-time", "--lifts", template)["lifts"][0]
    assert row["stable_at_a0"] == "unresolved" and "undamped modes" in row["message"]
    record = liftdyn.read_lift_records(template)[0]
    assert liftdyn.stable(record.parameters, record.parameters.a0) is None
    batch = liftdyn.batch_row(record)
    assert batch.stable_at_a0 is None and batch.message == row["message"]
    csv_row = cli("batch", "--no-time", "--lifts", template, "--format", "csv").stdout.splitlines()
    assert ",unresolved," in csv_row[1]
    # Many designs: an object array of True, False and None, equal to the one-design calls.
    p = record.parameters
    designs = {name: np.array([getattr(p, name)] * 3, dtype=float) for name in liftdyn.FIELDS if name != "name"}
    designs["gamma1"] = np.array([0.0, 1e7, 1e7])
    designs["a0"] = np.array([p.a0, p.a0, 0.01])
    out = liftdyn.stable(designs, designs["a0"])
    assert out.dtype == object and out[0] is None and out[1] is True and out[2] is False


def test_batch_columns(cli_json):
    rows = {row["name"]: row for row in cli_json("batch", "--no-time")["lifts"]}
    for record in liftdyn.bundled_lift_records():
        p, row = record.parameters, rows[record.parameters.name]
        static, eigen = liftdyn.a_cr_static(p), liftdyn.a_cr_eigen(p)
        assert liftdyn.a_cr_eq18(p) == row["a_cr_eq18"]
        assert liftdyn.a_prime_eq23(p) == row["a_prime_eq23"]
        assert liftdyn.a_dprime_eq29(p) == row["a_dprime_eq29"]
        assert (static.a_cr, static.status) == (row["a_cr_static"], row["a_cr_static_status"])
        assert (eigen.a_cr, eigen.status) == (row["a_cr_eigen"], row["a_cr_eigen_status"])
        assert liftdyn.safety_factor(p.a0, eigen.a_cr) == row["n_eigen"]
        assert liftdyn.stable(p, p.a0) == tri_state(row["stable_at_a0"])
        batch = liftdyn.batch_row(record)
        assert (batch.n_eq18, batch.a_cr_eigen.a_cr) == (row["n_eq18"], row["a_cr_eigen"])
        # to_dict() reads the field table the CLI's columns come from: the same names, in order, and values.
        d = batch.to_dict()
        assert list(d) == list(row)
        assert d["stable_at_a0"] == tri_state(row["stable_at_a0"])
        assert {k: v for k, v in d.items() if k != "stable_at_a0"} == {k: v for k, v in row.items() if k != "stable_at_a0"}
        assert batch.dev_a_cr_eq18_pct == row["dev_a_cr_eq18_pct"] and batch.pub_a_cr == row["pub_a_cr"]


@pytest.mark.parametrize("lift", LIFTS)
@pytest.mark.parametrize("method", ["static", "eigen", "eq18"])
def test_critical(cli_json, lifts, lift, method):
    out = cli_json("critical", "--lift", lift, "--method", method)
    c = liftdyn.critical(lifts[lift], method)
    assert (c.a_cr, c.status, c.evaluations, c.message) == (out["a_cr"], out["status"], out["evaluations"],
                                                            out["message"])


@pytest.mark.parametrize("integrator", ["exact", "rk45", "cvode"])
def test_critical_time_with_each_integrator(cli_json, lifts, integrator):
    out = cli_json("critical", "--lift", "GouPitan2", "--method", "time", "--integrator", integrator, "--undamped")
    c = liftdyn.critical(lifts["GouPitan2"], "time", integrator=integrator, undamped=True)
    assert (c.a_cr, c.status, c.evaluations, c.message) == (out["a_cr"], out["status"], out["evaluations"],
                                                            out["message"])


@pytest.mark.parametrize("lift,a,undamped", [("GouPitan2", 36.2, False), ("ShuiKou", 10.0, True),
                                             ("GeHeyan1", 60.0, False)])
def test_stability(cli_json, lifts, lift, a, undamped):
    out = cli_json("stability", "--lift", lift, "--a", a, *(["--undamped"] if undamped else []))
    s = liftdyn.stability(lifts[lift], a, undamped=undamped)
    assert np.array_equal(s.state_matrix, np.array(out["state_matrix"]))
    assert np.array_equal(liftdyn.state_matrix(lifts[lift], a, undamped=undamped), s.state_matrix)
    assert np.array_equal(s.eigenvalues, np.array([complex(re, im) for re, im in out["eigenvalues"]]))
    assert np.array_equal(s.coefficients, np.array(out["coefficients"]))
    assert s.spectral_abscissa == out["spectral_abscissa"]
    # The report's eigenvalues come from the Schur form that bounds their errors, the fast
    # spectral_abscissa from the eigenvalue-only QR: two computations of the leading eigenvalue, each
    # within that eigenvalue's error bound of the exact one, so within twice the bound of each other.
    fast = liftdyn.spectral_abscissa(lifts[lift], a, undamped=undamped)
    assert abs(s.spectral_abscissa - fast) <= 2 * out["eigenvalue_error_bounds"][0]
    assert (s.sign_changes, s.hurwitz_positive, s.verdict, s.hurwitz_verdict, s.verdicts_agree) == (
        out["sign_changes"], tri_state(out["hurwitz_positive"]), out["verdict"], out["hurwitz_verdict"],
        out["verdicts_agree"])
    assert s.b14_determinant_mismatch == out["b14_determinant_mismatch"]
    assert [h["sign"] for h in out["hurwitz_determinants"]] == list(s.hurwitz_sign)
    assert [h["log10_abs"] for h in out["hurwitz_determinants"] if h["sign"]] == [
        x for x, sign in zip(s.hurwitz_log10_abs, s.hurwitz_sign) if sign]
    assert [(m.eigenvalue, m.natural_frequency, m.damping_ratio, m.dominant_dof) for m in s.modes] == [
        (complex(m["re"], m["im"]), m["natural_frequency"], m["damping_ratio"], m["dominant_dof"]) for m in out["modes"]]


@pytest.mark.parametrize("integrator", ["rk45", "cvode", "exact"])
def test_simulate(cli_csv, lifts, integrator):
    rows = cli_csv("simulate", "--lift", "GouPitan2", "--a", 18.5, "--t-end", 20, "--dt", 0.5, "--integrator", integrator)
    r = liftdyn.simulate(lifts["GouPitan2"], 18.5, t_end=20, dt=0.5, integrator=integrator)
    assert r.status == "success" and r.q.shape == (41, 7) and len(rows) == 41
    for k, row in enumerate(rows):
        assert same_as_printed(r.t[k], row["t"])
        for j, dof in enumerate(liftdyn.DOFS):
            assert same_as_printed(r.q[k, j], row[dof]), (k, dof, r.q[k, j], row[dof])
    assert np.array_equal(r.q, r.x[:, 1::2])


def test_sweep(cli_csv, lifts):
    rows = cli_csv("sweep", "--lift", "GouPitan2", "--param", "t2", "--from", 0.5, "--to", 10, "--steps", 5)
    s = liftdyn.sweep(lifts["GouPitan2"], "t2", 0.5, 10, 5)
    assert list(s) == list(rows[0])  # one field table: the CLI's columns are the dict's keys, in order
    for k, row in enumerate(rows):
        for column in ["t2", "a_cr_eq18", "a_prime_eq23", "a_dprime_eq29", "a_cr_static"]:
            assert same_as_printed(s[column][k], row[column]), (column, k)


def test_coeff_min_and_optimize_hd(cli_json, lifts):
    out = cli_json("coeff-min", "--lift", "GouPitan2")
    rows = out if isinstance(out, list) else out.get("minima", out.get("coefficients"))
    py = liftdyn.coeff_min(lifts["GouPitan2"])
    assert [(c.i, c.min, c.argmin) for c in py] == [(r["i"], r["min"], r["argmin"]) for r in rows]
    hd = cli_json("optimize-hd", "--lift", "ShuiKou")
    design = liftdyn.optimize_hd(lifts["ShuiKou"])
    assert (design.eq18.H, design.eq18.d, design.eq18.a_min) == (hd["H"], hd["d"], hd["a_min"])


def test_root_locus(cli_json, lifts):
    out = cli_json("root-locus", "--lift", "GouPitan2", "--from", 10, "--to", 40, "--steps", 31)
    r = liftdyn.root_locus(lifts["GouPitan2"], 10, 40, 31)
    assert [c["a"] for c in out["crossings"]] == [c.a for c in r.crossings]
    assert r.branches.shape == (31, 14) and len(r.crossings) >= 1


@pytest.mark.parametrize("task", ["brake", "accelerate"])
@pytest.mark.parametrize("method", liftdyn.crane.METHODS)
def test_crane_manoeuvres(cli_json, cli_csv, task, method):
    T = ["--T", 5.3] if method == "optimal" else []
    out = cli_json("pendulum", task, "--method", method, "--L", 7, "--V", 1.05, *T)
    m = liftdyn.crane.plan(task, method, L=7, V=1.05, T=5.3 if T else None)
    s = m.summary()
    for key in ["T", "cost", "psi_max", "u_peak", "residual_psi", "residual_psi_dot", "F_max"]:
        assert getattr(s, key) == out[key], key
    assert [(st.duration, st.u) for st in m.stages] == [(st["duration"], st["u"]) for st in out["stages"]]
    rows = cli_csv("pendulum", task, "--method", method, "--L", 7, "--V", 1.05, *T, "--dt", 0.25)
    trajectory = m.sample(0.25)
    assert len(rows) == len(trajectory["t"])
    for k, row in enumerate(rows):
        for column in ["t", "psi", "psi_dot", "v", "u", "F_d"]:
            assert same_as_printed(trajectory[column][k], row[column]), (k, column)


@pytest.mark.parametrize("factor", [1.0, 0.75])
def test_crane_tables_1_2_constants(cli_csv, factor):
    rows = cli_csv("pendulum", "constants", "--T-factor", factor)
    table = liftdyn.crane.table_constants(factor)
    assert len(rows) == len(table) == 9
    for row, (L, V, C) in zip(rows, table):
        assert same_as_printed(L, row["L"]) and same_as_printed(V, row["V"])
        for i in range(6):
            assert same_as_printed(C[i], row[f"C{i + 1}"])


def test_crane_robustness(cli_csv):
    rows = cli_csv("pendulum", "robustness", "--L", 7, "--V", 1.05, "--steps", 5)
    T = liftdyn.crane.Pendulum(7).period()
    plans = {m: liftdyn.crane.plan("brake", m, L=7, V=1.05, T=T) for m in liftdyn.crane.METHODS}
    for i, row in enumerate(rows):
        error = -0.2 + 2 * 0.2 * i / (len(rows) - 1)  # the program's grid of rope-length errors
        assert same_as_printed(error, row["length_error"])
        for method, plan in plans.items():
            assert same_as_printed(plan.residual_sway(error), row[method])
