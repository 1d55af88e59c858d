"""Bad arguments raise ValueError / TypeError with the library's messages; numerical outcomes are
statuses of the result objects."""

import numpy as np
import pytest

import liftdyn


def test_bad_arguments_raise_value_error(lifts, cli):
    p = lifts["GouPitan2"]
    for call, message in [
        (lambda: liftdyn.state_matrix(p, -1.0), "a must be finite and > 0"),
        (lambda: liftdyn.state_matrix(p, 20.0, model="eq13"), "eq13"),
        (lambda: liftdyn.simulate(p, 20.0, integrator="euler"), "euler"),
        (lambda: liftdyn.simulate(p, 20.0, dt=0.0), "dt must be finite and > 0, got 0"),
        (lambda: liftdyn.a_cr_static(p, step_ratio=1.0), "step_ratio must be finite and > 1"),
        (lambda: liftdyn.a_cr_time(p, tolerance=0.0), "tolerance must be finite and > 0"),
        (lambda: liftdyn.sweep(p, "Kx", 1, 2, 3), "Kx"),
        (lambda: liftdyn.critical(p, "guess"), "method must be"),
        (lambda: liftdyn.crane.plan("brake", "optimal", L=7, V=1.05), "T"),
        (lambda: liftdyn.crane.plan("brake", "adaptive", L=-7, V=1.05), "L must be finite and > 0"),
        (lambda: liftdyn.crane.Pendulum(0.0), "L must be finite and > 0, got 0"),
    ]:
        with pytest.raises(ValueError, match=message):
            call()


def test_same_message_as_the_cli(lifts, cli):
    done = cli("stability", "--lift", "GouPitan2", "--a", 1e200, check=False)
    with pytest.raises(ValueError) as error:
        liftdyn.stability(lifts["GouPitan2"], 1e200)
    assert done.returncode == 2 and str(error.value) in done.stderr
    done = cli("pendulum", "brake", "--method", "optimal", "--L", 7, "--V", 1.05, "--T", 1e4, check=False)
    with pytest.raises(ValueError) as error:
        liftdyn.crane.plan("brake", "optimal", L=7, V=1.05, T=1e4)
    assert done.returncode == 2 and str(error.value) in done.stderr


def test_wrong_types_raise_type_error(lifts):
    with pytest.raises(TypeError):
        liftdyn.state_matrix("GouPitan2", 20.0)
    with pytest.raises(TypeError):
        liftdyn.state_matrix(lifts["GouPitan2"], "twenty")
    with pytest.raises(TypeError):
        liftdyn.a_cr_static(lifts["GouPitan2"], a_maximum=10.0)


def test_numerical_outcomes_are_statuses(lifts):
    p = lifts["GouPitan2"]
    c = liftdyn.a_cr_static(p, a_max=5.0)
    assert c.status == "unstable-at-maximum" and c.a_cr is None and not c.found and c.message
    with pytest.raises(ValueError, match="no critical distance"):
        float(c)
    assert float(liftdyn.a_cr_eigen(p)) == liftdyn.a_cr_eigen(p).a_cr
    r = liftdyn.simulate(p, 18.0, t_end=50.0, rtol=0.0, atol=1e-300, integrator="cvode")
    assert r.status == "solver-failure" and r.summary.failed and "CV_TOO_MUCH_ACC" in r.message
    assert len(r.t) < 501 and r.q.shape == (len(r.t), 7)
    assert liftdyn.a_prime_eq23(p.replace(C=1.0)) is None  # K R^2 >= (1 + t1) C
