#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz harnesses into
tests/fuzz/corpus/{lift_data,cli,pendulum,uncertainty_spec,length_profile}/ from the hostile-input suite
(tests/hostile/generate_cases.py) and the inputs of the reliability issues: the lifts files of the
structure, name and column cases (below 8 kB), the specs and length profiles of the spec and profile
cases (below 8 kB), the argument lists of the flag, io and
reproducer cases (one argument per line, lifts files replaced by the bundled one), and pendulum inputs
(task, method, L, V, T, u_max, length error) including the issue's extreme ones. Run it again after
changing the suite; the corpora are committed."""
import hashlib
import os
import shutil
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "hostile"))
from generate_cases import CASES  # noqa: E402

METHODS = ["adaptive", "digital", "optimal", "zv", "zvd", "ei"]


def write(corpus, data):
    directory = os.path.join(HERE, "corpus", corpus)
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, hashlib.sha1(data).hexdigest()[:16]), "wb") as f:
        f.write(data)


CORPORA = ("lift_data", "cli", "pendulum", "uncertainty_spec", "length_profile")
for corpus in CORPORA:
    shutil.rmtree(os.path.join(HERE, "corpus", corpus), ignore_errors=True)

for case in CASES:
    lifts = case["lifts"]
    if lifts is not None and case["group"] in ("structure", "name", "column", "reproducer"):
        data = lifts.encode("utf-8")
        if len(data) < 8192 and (case["group"] != "column" or case["id"].endswith((".hex", ".subnormal", ".1e308"))):
            write("lift_data", data)
    for key, corpus in (("spec", "uncertainty_spec"), ("profile", "length_profile")):
        text = case.get(key)
        if text is not None and len(text.encode("utf-8")) < 8192:
            write(corpus, text.encode("utf-8"))
    if case["group"] in ("flag", "io", "reproducer") and case["io"] is None and case["stdin"] is None:
        argv = [a.replace("{lifts}", "/dev/null") for a in case["argv"]]
        write("cli", "\n".join(argv).encode("utf-8"))
write("cli", b"batch\n--no-time\n--lifts\n/dev/zero")
write("cli", b"pendulum\nswing")
write("cli", b"--frob")
write("cli", b"--help")

# Pendulum: byte 0 task (bit 0), byte 1 method (low bits) and u_max flag (bit 7), then doubles.
for task in (0, 1):
    for m, method in enumerate(METHODS):
        for L, V, T, u_max, error in [(6, 1.05, 5, None, 0.1), (1e-300, 1.05, 5, None, 0.0), (6, 1.05, 1e4, None, -0.1),
                                      (6, 1e300, 5, None, 0.0), (6, 1.05, 5, 0.5, 0.2), (6, 0, 5, None, 0.5)]:
            flag = m | (0x80 if u_max is not None else 0)
            data = bytes([task, flag]) + struct.pack("<ddd", L, V, T)
            if u_max is not None:
                data += struct.pack("<d", u_max)
            write("pendulum", data + struct.pack("<d", error))
with open(os.path.join(HERE, "..", "..", "data", "uncertainty_example.csv"), "rb") as f:
    write("uncertainty_spec", f.read())
for name in CORPORA:
    print(name, len(os.listdir(os.path.join(HERE, "corpus", name))), "seeds")
