"""Shared fixtures of the pytest suite of the Python module (run by ctest as python.pytest).

ctest sets PYTHONPATH to the build tree's python/ directory, LIFTDYN_CLI to the command-line program
and LIFTDYN_DATA_DIR to data/; the comparisons run the program and read its json/csv output.
"""

import csv
import io
import json
import os
import subprocess

import pytest

import liftdyn


def _required_env(name):
    value = os.environ.get(name)
    if not value:
        pytest.exit(f"{name} is not set: run this suite through ctest (python.pytest)", returncode=2)
    return value


@pytest.fixture(scope="session")
def cli():
    """run(*args) -> stdout of the liftdyn program (exit 0 required)."""
    program = _required_env("LIFTDYN_CLI")

    def run(*args, check=True):
        done = subprocess.run([program, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"liftdyn {' '.join(map(str, args))} failed: {done.stderr}")
        return done

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    return lambda *args: json.loads(cli(*args, "--format", "json").stdout)


@pytest.fixture(scope="session")
def cli_csv(cli):
    return lambda *args: list(csv.DictReader(io.StringIO(cli(*args, "--format", "csv").stdout)))


@pytest.fixture(scope="session")
def lifts():
    return liftdyn.bundled_lifts()


@pytest.fixture(scope="session")
def data_dir():
    return _required_env("LIFTDYN_DATA_DIR")


def same_as_printed(value, cell):
    """The CLI's printed cell is exactly `value`: equal after parsing (round-trip output) or, while the
    CLI prints 10 significant digits, equal to `value` printed the CLI's way ({:.10g}). Empty cells
    stand for no value (None)."""
    if cell == "":
        return value is None
    return float(cell) == value or cell == f"{value:.10g}"
