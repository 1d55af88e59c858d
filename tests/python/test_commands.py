"""Everything the program does, Python does: each command's Python counterpart gives the program's
numbers (json doubles are printed round-trip, so they are compared exactly), and every command of
`liftdyn --help` has a counterpart (or is listed as pending: a feature not built yet)."""

import math
import re

import numpy as np
import pytest

import liftdyn
from liftdyn import crane

# The command of the program -> its Python counterpart (a name in liftdyn, or crane.X), or "pending"
# for the commands without a Python counterpart yet. A command the program adds without a line here fails
# test_every_command_has_a_python_counterpart.
COUNTERPARTS = {
    "batch": "batch",                       # and batch_row() for one LiftRecord
    "stability": "stability",
    "critical": "critical",
    "simulate": "simulate",
    "pendulum constants": "crane.table_constants",
    "pendulum brake": "crane.plan",          # crane.plan("brake", method, ...)
    "pendulum accelerate": "crane.plan",     # crane.plan("accelerate", method, ...)
    "pendulum robustness": "crane.robustness",
    "pendulum compare": "crane.compare",
    "pendulum time-optimal": "crane.time_optimal",
    "coeff-min": "coeff_min",
    "coeff-curve": "coeff_curve",
    "optimize-hd": "optimize_hd",
    "sweep": "sweep",
    "root-locus": "root_locus",
    "lifts check": "lifts_check",
    "report": "report",
    "uncertainty": "uncertainty",
    "sobol": "sobol",
    "sensitivity": "sensitivity",
    "reliability": "reliability",
    "reliability-design": "reliability_design",
    "state-space": "state_space",
    "forced-response": "forced_response",
    "frequency-response": "frequency_response",
    "random-response": "random_response",
}
PENDING_ALLOWED: set[str] = set()


def subcommands(cli, *words):
    """The subcommands listed by `liftdyn WORDS --help`."""
    text = cli(*words, "--help").stdout
    section = text.split("Subcommands:", 1)
    if len(section) < 2:
        return []
    names = []
    for line in section[1].splitlines():
        match = re.match(r"^  (\S+)\s", line)
        if match:
            names.append(match.group(1))
        elif line.strip() and not line.startswith(" "):
            break
    return names


def commands(cli):
    """Every leaf command of the program: 'batch', 'pendulum brake', 'lifts check', ..."""
    leaves = []
    for name in subcommands(cli):
        nested = subcommands(cli, name)
        leaves += [f"{name} {sub}" for sub in nested] if nested else [name]
    return leaves


def resolve(name):
    obj = liftdyn
    for part in name.split("."):
        obj = getattr(obj, part)
    return obj


def problems(found, table):
    """What is wrong with the counterpart table for the commands found: a command without a line, a
    pending line for a built feature, a counterpart that is not callable."""
    out = [f"{c}: no Python counterpart (add it to COUNTERPARTS)" for c in found if c not in table]
    for command in (c for c in found if c in table):
        target = table[command]
        if target == "pending":
            if command not in PENDING_ALLOWED:
                out.append(f"{command}: only the features not built yet may be pending")
        elif not callable(resolve(target)):
            out.append(f"{command}: {target} is not callable")
    return out


def test_every_command_has_a_python_counterpart(cli):
    found = commands(cli)
    assert "pendulum time-optimal" in found and "lifts check" in found and len(found) >= 20
    assert problems(found, COUNTERPARTS) == []


def test_the_check_reports_a_missing_or_wrongly_pending_command(cli):
    found = commands(cli)
    without = {k: v for k, v in COUNTERPARTS.items() if k != "sensitivity"}
    assert problems(found, without) == ["sensitivity: no Python counterpart (add it to COUNTERPARTS)"]
    assert problems(found, {**COUNTERPARTS, "sobol": "pending"}) == [
        "sobol: only the features not built yet may be pending"]


def same(value, printed):
    """A Python value equals the program's json value: NaN or None for null, numbers exactly."""
    if printed is None:
        return value is None or (isinstance(value, float) and math.isnan(value))
    if isinstance(printed, float):
        return float(value) == printed
    return value == printed


def test_state_space_is_the_program_s(cli_json, lifts):
    printed = cli_json("state-space", "--lift", "shuikou", "--a", "10", "--model", "appendix-a", "--inputs",
                       "hoist-torque-2,ground-acceleration", "--outputs", "sloshing-moment,rope-force-1")
    A, B, C, D = liftdyn.state_space(lifts["ShuiKou"], 10.0, inputs=["hoist-torque-2", "ground-acceleration"],
                                     outputs=["sloshing-moment", "rope-force-1"], model="appendix-a")
    for name, value in zip("ABCD", (A, B, C, D)):
        assert np.array_equal(value, np.array(printed[name])), name
    assert np.array_equal(A, liftdyn.state_matrix(lifts["ShuiKou"], 10.0, model="appendix-a"))
    full = liftdyn.state_space(lifts["ShuiKou"], 10.0)
    assert [m.shape for m in full] == [(14, 14), (14, 4), (11, 14), (11, 4)]
    with pytest.raises(ValueError, match="unknown input 'wind'"):
        liftdyn.state_space(lifts["ShuiKou"], 10.0, inputs=["wind"])


def test_sensitivity_is_the_program_s(cli_json, lifts):
    printed = cli_json("sensitivity", "--lift", "goupitan2", "--a", "30")
    s = liftdyn.sensitivity(lifts["GouPitan2"], 30.0)
    for key in ("lift", "a", "a_cr_static", "a_cr_eq18", "a_prime_eq23", "a_dprime_eq29", "spectral_abscissa",
                "status"):
        assert same(getattr(s, key), printed[key]), key
    assert list(s.rows["parameter"]) == [r["parameter"] for r in printed["rows"]]
    for k, row in enumerate(printed["rows"]):
        for key, value in row.items():
            assert same(s.rows[key][k], value), (row["parameter"], key)
    assert s.elasticities()["K"] == s.rows["elasticity_static"][list(s.rows["parameter"]).index("K")]
    assert s.elasticities("eq18")["K"] != s.elasticities()["K"]
    with pytest.raises(ValueError, match="criterion must be one of"):
        s.elasticities("eigen")
    with pytest.raises(ValueError, match="a"):
        liftdyn.sensitivity(lifts["GouPitan2"], -1.0)


def test_damping_ratio_is_the_program_s(cli_json):
    printed = cli_json("critical", "--lift", "ShuiKou", "--method", "eigen", "--damping-ratio", "0.05")
    damped = liftdyn.bundled_lifts(damping_ratio=0.05)["ShuiKou"]
    assert liftdyn.a_cr_eigen(damped).a_cr == printed["a_cr"]
    # The rule itself: gamma1 = 2 zeta sqrt(k_phi (J1 + J2)), linear in zeta.
    p = liftdyn.bundled_lifts()["ShuiKou"]
    assert damped.gamma1 == pytest.approx(2 * 0.05 * math.sqrt(p.hoist_stiffness() * (p.J1 + p.J2)), rel=1e-14)
    assert liftdyn.with_modal_damping(p, 0.05) == damped
    with pytest.raises(ValueError, match="zeta"):
        liftdyn.bundled_lifts(damping_ratio=-1.0)


def test_lifts_check_is_the_program_s(cli_json, data_dir):
    path = f"{data_dir}/ship_lifts.csv"
    printed = cli_json("lifts", "check", path, "--damping-ratio", "0.03")
    check = liftdyn.lifts_check(path, damping_ratio=0.03)
    assert check.lift_count == printed["lift_count"] == 7
    assert check.lifts_file == printed["lifts_file"]
    for k, row in enumerate(printed["lifts"]):
        for key, value in row.items():
            assert same(check.table[key][k], value), (row["name"], key)
    assert set(check.table) == set(printed["lifts"][0])
    assert check.warnings == []
    undamped = liftdyn.lifts_check(path, damping_ratio=0.0)
    assert len(undamped.warnings) == 7 and "every mode undamped" in undamped.warnings[0]
    # The program's words, naming the keyword where the program names its flag.
    printed = cli_json("lifts", "check", path, "--damping-ratio", "0")
    assert [w.replace("or damping_ratio", "or --damping-ratio") for w in undamped.warnings] == printed["warnings"]
    assert all(w.endswith("give gamma1..gamma3 or damping_ratio") for w in undamped.warnings)


def test_batch_is_the_program_s(cli_json):
    printed = cli_json("batch", "--no-time")
    table = liftdyn.batch(time_domain=False)
    assert len(table.rows) == len(printed["lifts"]) == 7
    for k, row in enumerate(printed["lifts"]):
        for key, value in row.items():
            py = table.table[key][k]
            if key == "stable_at_a0":
                assert py is {True: True, False: False, "unresolved": None}[value], key
            else:
                assert same(py, value), (row["name"], key)
        assert table.rows[k].to_dict()["a_cr_static"] == table.table["a_cr_static"][k]


def test_coeff_curve_is_the_program_s(cli_csv, lifts):
    rows = cli_csv("coeff-curve", "--lift", "GouPitan2", "--a-min", "0", "--a-max", "40", "--steps", "9")
    curve = liftdyn.coeff_curve(lifts["GouPitan2"], a_min=0, a_max=40, steps=9)
    for k, row in enumerate(rows):
        for key, cell in row.items():
            assert float(cell) == curve[key][k], key
    with pytest.raises(ValueError, match="steps"):
        liftdyn.coeff_curve(lifts["GouPitan2"], steps=1)


def test_report_is_the_program_s(cli):
    assert liftdyn.report() == cli("report").stdout


def test_time_optimal_is_the_program_s(cli_json):
    printed = cli_json("pendulum", "time-optimal", "--L", "7", "--V", "1.05", "--u-max", "0.3")
    t = crane.time_optimal(7, 1.05, 0.3)
    for key in ("T_min", "T_min_dual", "pulses", "pulse_width", "T", "cost", "psi_max", "u_peak", "F_max",
                "residual_psi", "residual_psi_dot", "m1", "m2"):
        assert same(getattr(t, key), printed[key]), key
    assert t.switching.tolist() == printed["switching"]
    assert t.T_fixed_methods == printed["T_fixed_methods"]
    assert t.stages["u"].tolist() == [s["u"] for s in printed["stages"]]
    trajectory = t.manoeuvre.sample(0.01)
    assert trajectory["psi"].tolist() == [r["psi"] for r in printed["trajectory"]]
    with pytest.raises(ValueError, match="u_max"):
        crane.time_optimal(7, 1.05, -1)


def test_robustness_is_the_program_s(cli_csv):
    rows = cli_csv("pendulum", "robustness", "--L", "7", "--V", "1.05", "--steps", "5", "--error-max", "0.3")
    r = crane.robustness(7, 1.05, steps=5, error_max=0.3)
    assert list(r.rows) == list(rows[0])
    for k, row in enumerate(rows):
        for key, cell in row.items():
            assert float(cell) == r.rows[key][k], key
    with pytest.raises(ValueError, match=r"error_max must be in \(0, 1\), got 1.5"):
        crane.robustness(7, 1.05, error_max=1.5)
    with pytest.raises(ValueError, match="steps"):
        crane.robustness(7, 1.05, steps=1)


def test_compare_is_the_program_s(cli_json):
    printed = cli_json("pendulum", "compare", "--L", "7", "--V", "1.05", "--u-max", "0.3")
    c = crane.compare(7, 1.05, u_max=0.3)
    assert c.methods["method"] == [r["method"] for r in printed["methods"]]
    for k, row in enumerate(printed["methods"]):
        for key, value in row.items():
            assert same(c.methods[key][k], value), (row["method"], key)
    assert "infeasible" in c.methods["status"] and c.numerical_failure is None
    with pytest.raises(ValueError, match="u_max must be finite and > 0, got -1"):
        crane.compare(7, 1.05, u_max=-1)


@pytest.mark.parametrize("flags, keywords", [
    (["--nonlinear"], {"nonlinear": True}),
    (["--hoist-speed", "-0.2"], {"hoist_speed": -0.2}),
])
@pytest.mark.parametrize("method", ["adaptive", "optimal"])
def test_plant_beyond_paper_2_is_the_program_s(cli_json, flags, keywords, method):
    T = ["--T", "5.3"] if method == "optimal" else []
    printed = cli_json("pendulum", "brake", "--method", method, "--L", "7", "--V", "1.05", *T, *flags)
    m = crane.plan("brake", method, L=7, V=1.05, T=5.3 if T else None, **keywords)
    response = m.model_response()
    assert list(response) == list(printed["sway_model"])  # the program's group, hoist_speed included
    for key, value in response.items():
        assert same(value, printed["sway_model"][key]), key
    assert m.sample(0.01)["psi"].tolist() == [r["psi"] for r in printed["trajectory"]]
    s = m.summary()
    assert s.cost == printed["cost"] and s.T == printed["T"]
    assert crane.plan("brake", method, L=7, V=1.05, T=5.3 if T else None).model_response() is None


def test_plant_keywords_are_checked():
    with pytest.raises(ValueError, match="hoist_speed must be a finite speed of at most 100 m/s, got 1000"):
        crane.plan("brake", "adaptive", L=7, V=1.05, hoist_speed=1000)
    with pytest.raises(ValueError, match="shortens the rope"):
        crane.plan("brake", "adaptive", L=1, V=1.05, hoist_speed=-5)
    with pytest.raises(ValueError, match="exclude each other"):
        crane.plan("brake", "adaptive", L=7, V=1.05, hoist_speed=-0.1, length_profile="x.csv")


def test_length_profile_as_the_program(cli_json, tmp_path):
    profile = tmp_path / "profile.csv"
    profile.write_text("t,L\n0,7\n10,6\n")
    printed = cli_json("pendulum", "brake", "--method", "zvd", "--L", "7", "--V", "1.05", "--length-profile",
                       str(profile))
    m = crane.plan("brake", "zvd", L=7, V=1.05, length_profile=profile)
    response = m.model_response()
    assert list(response) == list(printed["sway_model"])
    for key, value in response.items():
        assert same(value, printed["sway_model"][key]), key
    assert response["length_profile"] == str(profile) and response["hoist_speed"] is None
    assert response["L_end"] == pytest.approx(7 - m.T / 10, rel=1e-14)
    bad = tmp_path / "bad.csv"
    bad.write_text("t,L\n0,7\n1,-1\n")
    with pytest.raises(ValueError, match="bad.csv:3"):
        crane.plan("brake", "zvd", L=7, V=1.05, length_profile=bad)


def test_cross_check_of_an_optimal_plan_is_the_program_s(cli_json):
    printed = cli_json("pendulum", "brake", "--method", "optimal", "--L", "7", "--V", "1.05", "--T", "5.3")
    check = crane.cross_check_optimal(crane.plan("brake", "optimal", L=7, V=1.05, T=5.3))
    assert check["condition_number"] == printed["optimal"]["condition_number"]
    assert check["constants"] == printed["optimal"]["constants"]
    assert check["shooting_cost"] == printed["optimal"]["shooting"]["cost"]


def test_lift_names_match_case_insensitively(lifts):
    assert lifts["goupitan2"] is lifts["GouPitan2"] or lifts["goupitan2"] == lifts["GouPitan2"]
    assert "SHUIKOU" in lifts and lifts.get("shuikou") == lifts["ShuiKou"]
    assert list(lifts)[0] == "GouPitan2"  # the file's spelling is kept
    with pytest.raises(KeyError, match="unknown lift 'nope'.*it has: GouPitan2"):
        lifts["nope"]
    assert lifts.get("nope") is None and "nope" not in lifts and np.nan not in lifts
