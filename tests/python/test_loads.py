"""The loads in Python are the program's: frequency_response, forced_response and random_response give
the numbers of liftdyn frequency-response / forced-response / random-response exactly (json doubles are
printed round-trip), with arrays in and out, and show themselves (repr, HTML, plot)."""

import math
import os

import numpy as np
import pytest

import liftdyn


def same(value, printed):
    if printed is None:
        return value is None or (isinstance(value, float) and math.isnan(value))
    return float(value) == printed


def test_frequency_response_is_the_program_s(cli_json, lifts):
    printed = cli_json("frequency-response", "--lift", "goupitan2", "--a", "36.2", "--input", "hoist-torque-1",
                       "--output", "shaft-torque", "--from", "0", "--to", "20", "--steps", "201")
    r = liftdyn.frequency_response(lifts["GouPitan2"], 36.2, "hoist-torque-1", "shaft-torque", from_=0.0, to=20.0,
                                   steps=201)
    for key in ("peak_omega", "peak_magnitude", "hinf_norm", "hinf_omega", "hinf_status"):
        assert same(getattr(r, key), printed[key]) if key != "hinf_status" else r.hinf_status == printed[key], key
    for name in ("omega", "magnitude", "phase"):
        assert np.array_equal(getattr(r, name), np.array([row[name] for row in printed["response"]])), name
    assert "hinf_norm=" in repr(r) and "<thead>" in r._repr_html_()


def test_forced_response_is_the_program_s_from_a_file_and_from_arrays(cli_json, lifts, data_dir):
    path = os.path.join(data_dir, "synthetic_accelerogram.csv")
    printed = cli_json("forced-response", "--lift", "goupitan2", "--a", "36.2", "--input", "ground-acceleration",
                       "--record", path)
    p = lifts["GouPitan2"]
    from_file = liftdyn.forced_response(p, 36.2, "ground-acceleration", record=path)
    assert np.array_equal(from_file.t, [row["t"] for row in printed["response"]])
    for name in from_file.y:
        assert np.array_equal(from_file.y[name], [row[name] for row in printed["response"]]), name
    for row in printed["peaks"]:
        name = row["output"]
        assert from_file.peak[name] == row["peak"] and from_file.peak_time[name] == row["peak_time"], name
        assert from_file.peak_value[name] == row["peak_value"], name
    t, value = from_file.t, np.array([float(line.split(",")[1]) for line in open(path) if line[0].isdigit()])
    from_arrays = liftdyn.forced_response(p, 36.2, "ground-acceleration", t, value, outputs=["chamber-pitch"])
    assert list(from_arrays.y) == ["chamber-pitch"]
    assert np.array_equal(from_arrays.y["chamber-pitch"], from_file.y["chamber-pitch"])
    assert from_file.to_pandas().shape == (4001, 12)
    with pytest.raises(ValueError, match="record sample 2: t must increase"):
        liftdyn.forced_response(p, 36.2, "ground-acceleration", [0.0, 0.1, 0.1], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="gap"):
        liftdyn.forced_response(p, 36.2, "ground-acceleration", [0.0, 0.1, 0.2, 5.0], [0.0] * 4)


def test_random_response_is_the_program_s(cli_json, lifts):
    args = ("--spectrum", "kanai-tajimi", "--S0", "0.001", "--omega-g", "15.6", "--zeta-g", "0.6", "--duration", "20")
    printed = cli_json("random-response", "--lift", "goupitan2", "--a", "36.2", "--input", "ground-acceleration",
                       *args)
    r = liftdyn.random_response(lifts["GouPitan2"], 36.2, "ground-acceleration", "kanai-tajimi", 1e-3,
                                omega_g=15.6, zeta_g=0.6, duration=20.0)
    assert r.status == printed["status"] == "ok"
    for k, row in enumerate(printed["outputs"]):
        for key in ("rms", "rms_rate", "upcrossing_rate", "peak_factor", "expected_peak"):
            assert same(r.rows[key][k], row[key]), (row["output"], key)
        assert r.rows["status"][k] == row["status"]
    unstable = liftdyn.random_response(lifts["ShuiKou"], 10.0, "chamber-moment", "white", 1.0)
    assert unstable.status == "unstable" and np.all(np.isnan(unstable.rows["rms"]))
    with pytest.raises(ValueError, match="omega_g does not apply"):
        liftdyn.random_response(lifts["ShuiKou"], 10.0, "chamber-moment", "white", 1.0, omega_g=3.0)
    with pytest.raises(ValueError, match="needs zeta_g"):
        liftdyn.random_response(lifts["ShuiKou"], 10.0, "chamber-moment", "kanai-tajimi", 1.0, omega_g=3.0)


def test_the_load_results_plot(lifts):
    pytest.importorskip("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    p = lifts["GouPitan2"]
    f = liftdyn.frequency_response(p, 36.2, "ground-acceleration", "chamber-pitch", from_=0.0, to=5.0, steps=51)
    assert set(f.plot().artists) == {"magnitude", "phase", "hinf"}
    r = liftdyn.forced_response(p, 36.2, "chamber-moment", [0.0, 1.0, 2.0], [0.0, 1e6, 0.0])
    assert set(r.plot().artists) == {"chamber-pitch", "rope-force-1", "shaft-torque"}
    rr = liftdyn.random_response(p, 36.2, "ground-acceleration", "white", 1e-3)
    assert set(rr.plot().artists) == {"rms", "expected_peak"}
