"""mypy's stubtest passes on the built module: every name, signature and property of the stubs
(liftdyn/__init__.pyi, liftdyn/crane.pyi) agrees with the module at run time. What a stub cannot state
is allowed by name, computed here from the module rather than listed by hand: the metaclass of the
pybind11 classes (pybind11_type), and the __init__(*args, **kwargs) of those bound without a
constructor (it raises TypeError)."""

import os
import subprocess
import sys

import pytest

import liftdyn

CONFIG = os.path.join(os.path.dirname(__file__), "stubtest.ini")


def allowed(tmp_path):
    names = []
    for prefix, module in (("liftdyn", liftdyn), ("liftdyn.crane", liftdyn.crane)):
        for name in dir(module):
            cls = getattr(module, name)
            if isinstance(cls, type) and type(cls).__name__ == "pybind11_type":
                names.append(f"{prefix}.{name}")
                if type(vars(cls)["__init__"]).__name__ == "wrapper_descriptor":  # no constructor: it raises
                    names.append(f"{prefix}.{name}.__init__")
    path = tmp_path / "allowlist.txt"
    path.write_text("".join(f"{n.replace('.', chr(92) + '.')}\n" for n in names))
    return path, names


def test_stubtest_passes(tmp_path):
    pytest.importorskip("mypy.stubtest")
    allowlist, names = allowed(tmp_path)
    assert "liftdyn.HdDesign.__init__" in names and "liftdyn.LiftParameters.__init__" not in names
    done = subprocess.run([sys.executable, "-m", "mypy.stubtest", "liftdyn", "--concise", "--mypy-config-file",
                           CONFIG, "--allowlist", str(allowlist)], capture_output=True, text=True,
                          cwd=tmp_path, env={**os.environ, "PYTHONPATH": os.path.dirname(os.path.dirname(liftdyn.__file__))})
    assert done.returncode == 0, done.stdout + done.stderr
