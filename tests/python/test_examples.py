"""The two Python examples run (CI runs them here): Table 1 of paper 1 as a table, and the time
response near a_cr drawn to a PNG in the build tree."""

import os
import subprocess
import sys

import pytest

import liftdyn

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], check=True, capture_output=True,
                          text=True, env=os.environ).stdout


def test_table1_lists_every_bundled_lift_with_the_engine_values():
    lines = run("table1.py").splitlines()
    assert len(lines) == 1 + len(liftdyn.bundled_lifts())
    row = next(line.split() for line in lines if line.split()[0] == "GouPitan2")
    assert row[1:6] == ["36.2", "18.73", "18.243", "18.022", "18.022"] and row[-1] == "yes"


def test_time_response_writes_a_png():
    pytest.importorskip("matplotlib")
    out_dir = os.environ.get("LIFTDYN_EXAMPLE_OUTPUT", ".")
    os.makedirs(out_dir, exist_ok=True)
    png = os.path.join(out_dir, "time_response.png")
    if os.path.exists(png):
        os.remove(png)
    assert "wrote" in run("time_response.py", png)
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(png) > 10000
