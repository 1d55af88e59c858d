"""Ctrl-C during a vectorised call, uncertainty or sobol: KeyboardInterrupt within 0.5 s, also with
several threads.

Each case runs in its own interpreter (a stray KeyboardInterrupt must not reach pytest): a timer
thread sends SIGINT to the process 1 s into a call over 4e6 designs or samples (tens of seconds even on
two threads: a_cr_eigen runs at about 1.4e5 designs per second per core), and the child prints the seconds from the signal to the KeyboardInterrupt, which comes only
once every worker has stopped (the call joins them before it returns)."""

import os
import subprocess
import sys

import pytest

CHILD = r"""
import os, signal, sys, threading, time
import numpy as np
import liftdyn

call, threads = sys.argv[1], int(sys.argv[2])
p = liftdyn.bundled_lifts()["GouPitan2"]
n = 4_000_000
designs = {**{k: v for k, v in p.to_dict().items() if k != "name"}, "K": p.K * np.linspace(0.8, 1.25, n)}
sent = []

def interrupt():
    sent.append(time.monotonic())
    os.kill(os.getpid(), signal.SIGINT)

threading.Timer(1.0, interrupt).start()
start = time.monotonic()
spec = os.path.join(os.environ["LIFTDYN_DATA_DIR"], "uncertainty_example.csv")
try:
    if call == "a_cr_eigen":
        liftdyn.a_cr_eigen(designs, threads=threads)
    elif call in ("uncertainty", "sobol"):  # tens of seconds with the eigen criterion
        getattr(liftdyn, call)(p, spec, samples=n, seed=1, criterion="eigen", threads=threads)
    else:
        getattr(liftdyn, call)(designs, 30.0, threads=threads)
except KeyboardInterrupt:
    print(time.monotonic() - sent[0])
else:
    print(f"the call ended after {time.monotonic() - start:.1f} s without KeyboardInterrupt")
"""


@pytest.mark.parametrize("call,threads", [("a_cr_eigen", 1), ("a_cr_eigen", 2), ("spectral_abscissa", 3),
                                          ("uncertainty", 2), ("sobol", 2)])
def test_sigint_raises_keyboard_interrupt_within_half_a_second(call, threads):
    done = subprocess.run([sys.executable, "-c", CHILD, call, str(threads)], capture_output=True, text=True,
                          env=os.environ, timeout=120)
    assert done.returncode == 0, done.stderr
    latency = float(done.stdout)  # fails with the child's message when no KeyboardInterrupt came
    assert 0.0 <= latency < 0.5
