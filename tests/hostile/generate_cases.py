#!/usr/bin/env python3
"""The hostile-input suite of docs/reliability.md: CASES, the list that tests/hostile/run_cases.py runs
under ctest (`generate_cases.py [--group G]` prints it as JSON lines). Each case:

  id       unique name, "<group>.<detail>"
  group    structure | column | name | flag | io | reproducer | spec | profile | seed | threads | output |
           compare | message
  argv     the program's arguments; "{lifts}", "{spec}", "{profile}" stand for the case's files, "{tmp}"
           for its temporary directory
  lifts    text of the lifts file written for the case (or null)
  spec     text of the uncertainty spec written for the case (or null)
  profile  text of the length profile written for the case (or null)
  rlimit_as  address-space limit [bytes] the program runs under (or null), as `prlimit --as`
  stdin    text on standard input (or null: /dev/null)
  io       special plumbing: "stdout-dev-full", "stdout-closed", "lifts-fifo", "lifts-dir",
           "lifts-missing", "output-file" (the result goes to {tmp}/out, which must then be whole) (or null)
  expect   the class: "error" (exit 2 or 3, empty stdout, one line on stderr matching `field`),
           "result" (exit 0, complete stdout), "rows" (exit 0 with every row ok, or exit 2/3 with
           every row printed, the bad one with its status, the reference row ok),
           "error-or-result" (either of the first two: work the program may do or refuse)
  field    regex the error line must match (names the field, value or line), or null
  pending  helper whose fix the expectation needs beyond this branch (or null)
"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "..", "data", "ship_lifts.csv")


def bundled():
    header, rows = None, []
    with open(DATA) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            if header is None:
                header = line.split(",")
            else:
                rows.append(line)
    return header, rows


HEADER, ROWS = bundled()
GOU = next(r for r in ROWS if r.startswith("GouPitan2,"))


def split_row(row):
    # The bundled rows quote only the last (source) column.
    head, _, source = row.partition(',"')
    cells = head.split(",")
    return cells + ['"' + source] if source else cells


def join(cells):
    return ",".join(cells)


def with_cell(row, column, value):
    cells = split_row(row)
    cells[HEADER.index(column)] = value
    return join(cells)


def lifts_with(column, value, reference=True):
    cells = split_row(GOU)
    cells[HEADER.index(column)] = value
    cells[0] = "Bad" if column != "name" else cells[0]
    text = join(HEADER) + "\n" + join(cells) + "\n"
    if reference:
        ref = split_row(GOU)
        ref[0] = "Reference"
        text += join(ref) + "\n"
    return text


REQUIRED_POSITIVE = ["a0", "L", "h", "m1", "m2", "J1", "J2", "J3", "Js", "Cs", "K", "C", "R"]
REQUIRED_NON_NEGATIVE = ["t1", "t2", "gamma1", "gamma2", "gamma3"]
OPTIONAL_POSITIVE = ["H", "B", "d", "N", "E"]
PUBLISHED = ["pub_a0", "pub_a_cr", "pub_a_prime", "pub_a_dprime", "pub_n"]
VALUES = {"nan": "nan", "inf": "inf", "negzero": "-0", "1e308": "1e308", "1e309": "1e309",
          "subnormal": "4.9e-324", "negative": "-1", "zero": "0", "text": "abc", "hex": "0x1p3"}
REJECTED_BY_READER = {"nan", "inf", "1e309", "text", "hex"}
BATCH = ["batch", "--no-time", "--format", "csv", "--lifts", "{lifts}"]

cases = []


def case(id, argv, expect, field=None, lifts=None, stdin=None, io=None, pending=None, group=None, spec=None,
         profile=None, rlimit_as=None):
    cases.append({"id": id, "group": group or id.split(".")[0], "argv": argv, "lifts": lifts, "stdin": stdin,
                  "io": io, "expect": expect, "field": field, "pending": pending, "spec": spec,
                  "profile": profile, "rlimit_as": rlimit_as})


# ---- every numeric column x every hostile value --------------------------------------------------
for column in REQUIRED_POSITIVE + REQUIRED_NON_NEGATIVE + OPTIONAL_POSITIVE + PUBLISHED:
    for label, value in VALUES.items():
        where = rf"lifts\.csv:2: column '{column}'"
        pending = None
        if label in REJECTED_BY_READER:
            expect, field = "error", where
        elif column in PUBLISHED:
            expect, field = "result", None
            # 100 (x - p) / p overflows for p = 1e308 and 4.9e-324: the deviation must be empty, not inf.
            if label in ("1e308", "subnormal") and column in ("pub_a_cr", "pub_a_prime", "pub_a_dprime"):
                pending = "outputs"
        elif label in ("negative",) or (label in ("zero", "negzero") and column not in REQUIRED_NON_NEGATIVE):
            expect, field = "error", where
        else:
            expect, field = "rows", None
            # Eq. (23) overflows to inf and dev_a_prime_pct, formatted with {:.2f}, prints it.
            if (column, label) in (("Cs", "1e308"), ("K", "subnormal")):
                pending = "outputs"
        case(f"column.{column}.{label}", BATCH, expect, field, lifts=lifts_with(column, value), pending=pending)

# ---- lift names ----------------------------------------------------------------------------------
NAMES = {"cr": "Gou\rPitan", "nul": "Gou\x00Pitan", "ansi": "Gou\x1b[31mPitan", "space": "Gou Pitan",
         "semicolon": "Gou;Pitan", "slash": "Gou/Pitan", "tab": "Gou\tPitan", "empty": "",
         "utf8": "Gou\u00e9Pitan", "long": "G" * 65, "del": "Gou\x7fPitan"}
for label, name in NAMES.items():
    # A CR inside a name ends the line (CR-only line endings are accepted): the row is cut short.
    field = r"lifts\.csv:2: 1 fields" if label == "cr" else r"lifts\.csv:2: column 'name' \(field 1\): (empty )?lift name"
    case(f"name.{label}", BATCH, "error", field, lifts=lifts_with("name", name, reference=False))
case("name.duplicate-case-insensitive", BATCH, "error", r"lifts\.csv:4: column 'name' \(field 1\): duplicate lift name 'REFERENCE' \(first on line 3\)",
     lifts=lifts_with("a0", "36.2") + join(["REFERENCE"] + split_row(GOU)[1:]) + "\n")
case("name.valid-punctuation", BATCH, "result", lifts=lifts_with("name", "Three-Gorges_2.0+", False))
case("name.unknown-lift-escaped", ["stability", "--lift", "No\x1b[2JSuch", "--a", "10"], "error",
     r"unknown lift 'No\\x1B\[2JSuch'")

# ---- file structure ------------------------------------------------------------------------------
H = join(HEADER)
R = GOU
STRUCTURE = {
    "empty": ("", "error", r"no header row"),
    "comments-only": ("# a\n# b\n", "error", r"no header row"),
    "blank-lines-only": ("\n\n  \n", "error", r"no header row"),
    "header-only": (H + "\n", "error", r"no lift rows"),
    "bom": ("\ufeff" + H + "\n" + R + "\n", "result", None),
    "crlf": (H + "\r\n" + R + "\r\n", "result", None),
    "cr-only": (H + "\r" + R + "\r", "result", None),
    "mixed-endings": ("# c\r\n" + H + "\r" + R + "\n", "result", None),
    "no-final-newline": (H + "\n" + R, "result", None),
    "extra-field": (H + "\n" + R + ",1\n", "error", r"lifts\.csv:2: 31 fields, the header has 30"),
    "missing-field": (H + "\n" + R.rsplit(",", 1)[0] + "\n", "error", r"lifts\.csv:2: 29 fields"),
    "duplicate-column": (H + ",K\n" + R + ",1\n", "error", r"lifts\.csv:1: column 'K' appears twice"),
    "empty-header-field": (H + ",\n" + R + ",\n", "error", r"header field 31 is empty"),
    "unterminated-quote": (H + "\n" + R.replace(",paper 1", ',"paper 1', 1) + "\n", "error",
                           r"lifts\.csv:2: unterminated quoted field"),
    "quote-in-number": (H + "\n" + with_cell(R, "K", '3"0e7') + "\n", "error", r"lifts\.csv:2: a quote inside"),
    "quoted-number": (H + "\n" + with_cell(R, "L", '"71"') + "\n", "result", None),
    "quoted-field-with-comma": (H + "\n" + with_cell(R, "source", '"paper, 1"') + "\n", "result", None),
    "binary-garbage": (bytes(range(256)).decode("latin-1") * 4, "error", r"lifts\.csv:"),
    "nul-bytes": ("\x00" * 1000 + "\n", "error", r"lifts\.csv:1:"),
    "long-line-100k": (H + "\n# " + "x" * 100_000 + "\n" + R + "\n", "error",
                       r"lifts\.csv:2: the line is longer than the limit of 65536 bytes"),
    "long-comment-ok": (H + "\n# " + "x" * 60_000 + "\n" + R + "\n", "result", None),
    "many-rows": (H + "\n" + "".join(f"L{i}" + R[R.index(","):] + "\n" for i in range(5000)), "result", None),
    "spaces-around-cells": (H + "\n" + R.replace(",", " , ", 5) + "\n", "result", None),
    "comment-between-rows": (H + "\n# x\n" + R + "\n# y\n", "result", None),
    "header-not-first": (R + "\n" + H + "\n", "error", r"lifts\.csv:1: (missing required column|column .* twice)"),
    "ansi-in-header": (H.replace("K,", "K\x1b[0m,", 1) + "\n" + R + "\n", "error",
                       r"missing required column 'K'"),
}
for column in ["name"] + REQUIRED_POSITIVE + REQUIRED_NON_NEGATIVE:
    cells = H.split(",")
    i = cells.index(column)
    row = split_row(R)
    STRUCTURE[f"missing-column-{column}"] = (
        join(cells[:i] + cells[i + 1:]) + "\n" + join(row[:i] + row[i + 1:]) + "\n", "error",
        rf"lifts\.csv:1: missing required column '{column}'")
for label, (text, expect, field) in STRUCTURE.items():
    argv = BATCH if expect != "result" or label != "many-rows" else ["stability", "--lift", "L4999", "--a", "10",
                                                                     "--lifts", "{lifts}"]
    case(f"structure.{label}", argv, expect, field, lifts=text)
case("structure.dev-zero", ["batch", "--no-time", "--lifts", "/dev/zero"], "error",
     r"/dev/zero:1: the line is longer than the limit")
case("structure.dev-null", ["batch", "--no-time", "--lifts", "/dev/null"], "error", r"/dev/null: no header row")
case("structure.dev-full-as-input", ["batch", "--no-time", "--lifts", "/dev/full"], "error",
     r"/dev/full:1: the line is longer")

# ---- input and output plumbing ---------------------------------------------------------------------
VALID = H + "\n" + R + "\n"
case("io.lifts-empty-path", ["batch", "--no-time", "--lifts", ""], "error", r"the lifts file name is empty")
case("io.lifts-stdin", ["batch", "--no-time", "--format", "csv", "--lifts", "-"], "result", stdin=VALID)
case("io.lifts-stdin-empty", ["batch", "--no-time", "--lifts", "-"], "error", r"standard input: no header row",
     stdin="")
case("io.lifts-stdin-crlf-bom", ["stability", "--lift", "GouPitan2", "--a", "10", "--lifts", "-"], "result",
     stdin="\ufeff" + VALID.replace("\n", "\r\n"))
case("io.lifts-directory", ["batch", "--no-time", "--lifts", "{lifts}"], "error", r"it is a directory",
     io="lifts-dir")
case("io.lifts-missing", ["batch", "--no-time", "--lifts", "{lifts}"], "error", r"cannot open lifts file",
     io="lifts-missing")
case("io.lifts-fifo", ["batch", "--no-time", "--format", "csv", "--lifts", "{lifts}"], "result", lifts=VALID,
     io="lifts-fifo")
for command in (["batch", "--no-time", "--format", "csv"], ["stability", "--lift", "GouPitan2", "--a", "10"],
                ["sweep", "--lift", "GouPitan2", "--param", "K", "--from", "1e7", "--to", "5e7", "--steps", "3"]):
    case(f"io.stdout-dev-full.{command[0]}", command, "error", r"(write|output|No space)", io="stdout-dev-full",
         pending="outputs")
    case(f"io.stdout-closed.{command[0]}", command, "error", r"(write|output|Bad file)", io="stdout-closed",
         pending="outputs")

# ---- every numeric flag x out-of-range / huge / non-numeric ----------------------------------------
G = ["--lift", "GouPitan2"]
FLAGS = [
    # (command prefix, flag, out-of-range value, expectation for a huge value, pending for huge)
    (["stability"] + G, "--a", "-1", "1e300", "error-or-result", None),
    (["stability"] + G + ["--a", "10"], "--threads", "-1", "2147483647", "error-or-result", None),
    (["critical"] + G + ["--method", "time", "--integrator", "exact"], "--tolerance", "0", "1e300",
     "error-or-result", None),
    (["critical"] + G + ["--method", "time"], "--rtol", "-1", "1e300", "error-or-result", None),
    (["critical"] + G + ["--method", "time"], "--atol", "-1", "1e300", "error-or-result", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--a", "0", "1e300", "error-or-result", None),
    (["simulate"] + G + ["--a", "10"], "--t-end", "-5", "1e12", "error", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--dt", "0", "1e300", "error-or-result", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--rtol", "-1", "1e300", "error-or-result", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--atol", "-1", "1e300", "error-or-result", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--alpha0", "nan", "1e200", "error-or-result", None),
    (["simulate"] + G + ["--a", "10", "--t-end", "5"], "--y10", "inf", "1e308", "error-or-result", None),
    (["coeff-curve"] + G + ["--steps", "5"], "--a-min", "-1", "1e300", "error-or-result", None),
    (["coeff-curve"] + G + ["--steps", "5"], "--a-max", "-1", "1e300", "error-or-result", None),
    (["coeff-curve"] + G, "--steps", "1", "2000000000", "error", None),
    (["coeff-min"] + G, "--a-min", "-1", "1e300", "error-or-result", None),
    (["coeff-min"] + G, "--a-max", "-1", "1e300", "error-or-result", None),
    (["optimize-hd"] + G, "--H-min", "-1", "1e300", "error-or-result", None),
    (["optimize-hd"] + G, "--H-max", "-1", "1e300", "error-or-result", None),
    (["optimize-hd"] + G, "--d-min", "-1", "1e300", "error-or-result", None),
    (["optimize-hd"] + G, "--d-max", "-1", "1e300", "error-or-result", None),
    (["sweep"] + G + ["--param", "K", "--to", "5e7", "--steps", "3"], "--from", "6e7", "1e300", "error", None),
    (["sweep"] + G + ["--param", "K", "--from", "1e7", "--steps", "3"], "--to", "-1", "1e300", "rows", None),
    (["sweep"] + G + ["--param", "K", "--from", "1e7", "--to", "5e7"], "--steps", "1", "2147483647", "error", None),
    (["sweep"] + G + ["--param", "K", "--from", "1e7", "--to", "5e7", "--steps", "3"], "--threads", "-1",
     "2147483647", "error-or-result", None),
    (["root-locus"] + G + ["--to", "50", "--steps", "5"], "--from", "-1", "1e300", "error", None),
    (["root-locus"] + G + ["--from", "1", "--steps", "5"], "--to", "-1", "1e300", "error-or-result", None),
    (["root-locus"] + G + ["--from", "1", "--to", "50"], "--steps", "1", "2000000000", "error", None),
    (["pendulum", "brake", "--method", "adaptive", "--V", "1.05"], "--L", "-6", "1e300", "error-or-result", None),
    (["pendulum", "brake", "--method", "adaptive", "--L", "6"], "--V", "-1", "1e300", "error-or-result", None),
    (["pendulum", "brake", "--method", "optimal", "--L", "6", "--V", "1.05"], "--T", "-5", "1e12",
     "error-or-result", None),
    (["pendulum", "brake", "--method", "adaptive", "--L", "6", "--V", "1.05"], "--u-max", "-1", "1e300",
     "error-or-result", None),
    (["pendulum", "brake", "--method", "adaptive", "--L", "6", "--V", "1.05"], "--m1", "-1", "1e300",
     "error-or-result", None),
    (["pendulum", "brake", "--method", "adaptive", "--L", "6", "--V", "1.05"], "--m2", "-1", "1e300",
     "error-or-result", None),
    (["pendulum", "brake", "--method", "adaptive", "--L", "6", "--V", "1.05", "--format", "csv"], "--dt", "0",
     "1e300", "error-or-result", None),
    (["pendulum", "constants"], "--T-factor", "-1", "1e300", "error-or-result", None),
    (["pendulum", "robustness", "--L", "6", "--V", "1.05"], "--error-max", "1.5", "1e300", "error", None),
    (["pendulum", "robustness", "--L", "6", "--V", "1.05"], "--steps", "1", "100000000", "error", None),
    (["pendulum", "compare", "--V", "1.05"], "--L", "0", "1e300", "error-or-result", None),
    (["pendulum", "compare", "--L", "6", "--V", "1.05"], "--T", "-1", "1e12", "error-or-result", None),
]


def field_regex(flag):
    name = flag.lstrip("-")
    variants = {name, name.replace("-", "_")}
    return "(" + "|".join(rf"--{name}\b" for name in [name]) + "|" + "|".join(
        rf"\b{v}\b" for v in sorted(variants)) + ")"


for prefix, flag, bad, huge, huge_expect, huge_pending in FLAGS:
    key = "-".join(p for p in prefix if not p.startswith("-") and p not in ("GouPitan2",))[:40]
    base = f"flag.{key}.{flag.lstrip('-')}"
    huge_field = r"limit" if huge_expect == "error" and "steps" in flag or flag == "--t-end" else field_regex(flag)
    case(f"{base}.out-of-range", prefix + [flag, bad], "error", field_regex(flag), group="flag")
    case(f"{base}.huge", prefix + [flag, huge], huge_expect, huge_field if huge_expect == "error" else None,
         group="flag", pending=huge_pending)
    case(f"{base}.non-numeric", prefix + [flag, "abc"], "error", field_regex(flag), group="flag")
    if flag not in ("--steps", "--threads"):
        case(f"{base}.nan", prefix + [flag, "nan"], "error", field_regex(flag), group="flag",
             )
        case(f"{base}.inf", prefix + [flag, "inf"], "error", field_regex(flag), group="flag")

case("flag.sweep-K.from-negative-points", ["sweep"] + G + ["--param", "K", "--from", "-1e300", "--to", "5e7",
                                                            "--steps", "3", "--format", "csv"], "result")

# ---- the reproducers of the reliability issue ------------------------------------------------------
case("reproducer.batch-a0-1001", ["batch", "--format", "csv", "--lifts", "{lifts}"], "result",
     lifts=lifts_with("a0", "1001"))
for column in ["K", "C", "R", "Js", "h", "t1", "t2"]:
    case(f"reproducer.batch-{column}-1e308", ["batch", "--format", "csv", "--lifts", "{lifts}"], "rows",
         lifts=lifts_with(column, "1e308"))
case("reproducer.sweep-t2-1e300", ["sweep"] + G + ["--param", "t2", "--from", "1", "--to", "1e300", "--steps", "3",
                                                   "--format", "csv"], "result")
case("reproducer.simulate-dt-1e-300", ["simulate"] + G + ["--a", "10", "--dt", "1e-300"], "error",
     r"dt = 1e-300 s would give 5e\+302 output samples")
case("reproducer.critical-tolerance-3e-15", ["critical"] + G + ["--method", "time", "--integrator", "exact",
                                                                "--tolerance", "3e-15"], "error-or-result",
     pending="numfix")
# An overflowing run must say so and exit non-zero (today: 6 472 of 10 001 rows and exit 0).
case("reproducer.simulate-overflow-exact", ["simulate"] + G + ["--a", "1", "--undamped", "--integrator", "exact",
                                                               "--t-end", "1000", "--format", "csv"],
     "error", r"(overflow|non-finite|diverg)", pending="numfix")
case("reproducer.simulate-alpha0-1e200", ["simulate"] + G + ["--a", "10", "--alpha0", "1e200", "--t-end", "10",
                                                             "--format", "csv"],
     "error", r"(overflow|non-finite|diverg)", pending="numfix")

# ---- the second round: spec and length-profile readers, seeds, threads, --output, compare, messages -----
SPEC_HEADER = "parameter,distribution,p1,p2,p3,lower,upper\n"
ONE = SPEC_HEADER + "K,lognormal,3.0e7,0.05,,,\n"
UNCERTAINTY = ["uncertainty", "--lift", "GouPitan2", "--spec", "{spec}", "--samples", "20", "--seed", "1",
               "--format", "csv"]
SOBOL = ["sobol", "--lift", "GouPitan2", "--spec", "{spec}", "--samples", "20", "--seed", "1", "--bootstrap",
         "10", "--format", "csv"]
SPECS = {
    "valid": (ONE, "result", None),
    "bom": ("\ufeff" + ONE, "result", None),
    "crlf": (ONE.replace("\n", "\r\n"), "result", None),
    "cr-only": (ONE.replace("\n", "\r"), "result", None),
    "quoted-number": (SPEC_HEADER + 'K,lognormal,"3.0e7",0.05,,,\n', "result", None),
    "hex": (SPEC_HEADER + "K,lognormal,0x1p24,0.05,,,\n", "error", r"spec\.csv:2: column 'p1' \(field 3\): '0x1p24' is a hexadecimal"),
    "inf": (SPEC_HEADER + "K,lognormal,inf,0.05,,,\n", "error", r"spec\.csv:2: column 'p1' .*'inf' is not a finite"),
    "nan": (SPEC_HEADER + "K,normal,3e7,nan,,,\n", "error", r"spec\.csv:2: column 'p2' .*'nan' is not a finite"),
    "1e309": (SPEC_HEADER + "K,normal,1e309,1,,,\n", "error", r"spec\.csv:2: column 'p1' .*largest double"),
    "esc-in-distribution": (SPEC_HEADER + "K,gau\x1b[2Jss,1,2,,,\n", "error", r"unknown distribution 'gau\\x1B\[2Jss'"),
    "esc-in-parameter": (SPEC_HEADER + "K\x1b[31m,normal,1,2,,,\n", "error", r"'K\\x1B\[31m' is not a numeric column"),
    "nul-in-number": (SPEC_HEADER + "K,normal,3e7\x00,1,,,\n", "error", r"cannot parse '3e7\\x00'"),
    "uniform-below-valid-range": (SPEC_HEADER + "K,uniform,-5,-1,,,\n", "error",
                                  r"spec\.csv:2: column 'distribution' \(field 2\): uniform\(-5, -1\) has no probability "
                                  r"where K is valid \(> 0\)"),
    "long-line": (SPEC_HEADER + "# " + "x" * 70_000 + "\n" + "K,normal,3e7,1e6,,,\n", "error",
                  r"spec\.csv:2: the line is longer than the limit of 65536 bytes"),
    "too-large": (SPEC_HEADER + ("# " + "x" * 1000 + "\n") * 1100, "error", r"spec\.csv: the file is larger than the limit"),
    "header-only": (SPEC_HEADER, "error", r"spec\.csv: no parameter rows"),
    "empty": ("", "error", r"spec\.csv: no header row"),
    "binary-garbage": (bytes(range(256)).decode("latin-1") * 4, "error", r"spec\.csv:"),
}
for label, (text, expect, field) in SPECS.items():
    case(f"spec.{label}", UNCERTAINTY, expect, field, spec=text)
case("spec.sobol-hex", SOBOL, "error", r"hexadecimal", spec=SPECS["hex"][0])
RELIABILITY = ["reliability", "--lift", "GouPitan2", "--spec", "{spec}", "--method", "subset", "--samples", "20",
               "--seed", "1", "--n-required", "1.9", "--format", "csv"]
case("spec.reliability-hex", RELIABILITY, "error", r"hexadecimal", spec=SPECS["hex"][0])
case("spec.reliability-nul-in-number", RELIABILITY, "error", r"cannot parse '3e7\\x00'", spec=SPECS["nul-in-number"][0])
case("flag.reliability-method-esc", RELIABILITY[:6] + ["gau\x1b[2J"] + RELIABILITY[7:], "error",
     r"--method: gau\\x1B\[2J not in", spec=ONE)
case("flag.reliability-n-required-nan", RELIABILITY + ["--n-required", "nan"], "error", r"--n-required", spec=ONE)
case("flag.reliability-samples-huge", RELIABILITY[:8] + ["1e400"] + RELIABILITY[9:], "error", r"--samples", spec=ONE)
case("flag.reliability-design-pf-inf", ["reliability-design", "--lift", "GouPitan2", "--spec", "{spec}",
                                        "--vary", "a0", "--pf-target", "inf"], "error", r"--pf-target", spec=ONE)
HD_DESIGN = ["reliability-design", "--lift", "GouPitan2", "--spec", "{spec}", "--vary", "H,d", "--samples", "20"]
for label, extra, field in [("pf-one", ["--pf-target", "1"], r"pf-target must be in \(0, 0\.5\), got 1"),
                            ("h-min-nan", ["--pf-target", "1e-3", "--H-min", "nan"], r"--H-min"),
                            ("d-max-huge", ["--pf-target", "1e-3", "--d-max", "1e300"], r"K must be finite, got inf"),
                            ("d-max-stiff", ["--pf-target", "1e-3", "--d-max", "0.2"], r"Eq\. \(23\) has no real value"),
                            ("box-inverted", ["--pf-target", "1e-3", "--d-min", "0.09"],
                             r"the d range \[0\.09, 0\.08\] is empty or inverted"),
                            ("cost-esc", ["--pf-target", "1e-3", "--cost", "r\x1b[2J"], r"--cost: r\\x1B\[2J not in")]:
    case(f"flag.reliability-design-hd-{label}", HD_DESIGN + extra, "error", field, spec=ONE)
case("flag.reliability-design-vary-other", [a if a != "H,d" else "K" for a in HD_DESIGN] + ["--pf-target", "1e-3"],
     "error", r"--vary K: must be a0 or H,d", spec=ONE)

for label, path, field in [("dev-zero", "/dev/zero", r"/dev/zero:1: the line is longer than the limit"),
                           ("dev-full", "/dev/full", r"/dev/full:1: the line is longer than the limit"),
                           ("dev-null", "/dev/null", r"/dev/null: no header row"),
                           ("empty-path", "", r"the spec file name is empty"),
                           ("directory", "{tmp}", r"it is a directory"),
                           ("missing", "{tmp}/missing.csv", r"cannot open spec file"),
                           ("path-with-esc", "/nonexistent/a\x1b[2Jb.csv", r"a\\x1B\[2Jb\.csv")]:
    argv = [a if a != "{spec}" else path for a in UNCERTAINTY]
    case(f"spec.{label}", argv, "error", field)
    if label == "dev-zero":
        case("spec.sobol-dev-zero", [a if a != "{spec}" else path for a in SOBOL], "error", field)

BRAKE = ["pendulum", "brake", "--method", "adaptive", "--L", "7", "--V", "1.05", "--format", "csv",
         "--length-profile", "{profile}"]
PROFILE_OK = "t,L\n0,7\n20,6\n"
PROFILES = {
    "valid": (PROFILE_OK, "result", None),
    "bom-crlf": ("\ufeff" + PROFILE_OK.replace("\n", "\r\n"), "result", None),
    "cr-only": (PROFILE_OK.replace("\n", "\r"), "result", None),
    "quoted": ('t,L\n0,"7"\n20,6\n', "result", None),
    "starts-late": ("t,L\n100,7\n200,6\n", "error", r"--length-profile .*covers t = 100 \.\. 200 s, not the whole"),
    "ends-early": ("t,L\n0,7\n0.1,6.9\n", "error", r"covers t = 0 \.\. 0\.1 s, not the whole"),
    "hex": ("t,L\n0,0x1p3\n20,6\n", "error", r"profile\.csv:2: L: '0x1p3' is a hexadecimal"),
    "inf": ("t,L\n0,7\ninf,6\n", "error", r"profile\.csv:3: t: 'inf' is not a finite"),
    "esc": ("t,L\n0,7\x1b[31m\n20,6\n", "error", r"profile\.csv:2: L: cannot parse '7\\x1B\[31m'"),
    "long-line": ("t,L\n0," + "7" * 70_000 + "\n", "error", r"profile\.csv:2: the line is longer than the limit"),
    "three-fields": ("t,L\n0,7,1\n", "error", r"profile\.csv:2: expected two comma-separated fields"),
    "zero-length": ("t,L\n0,7\n20,0\n", "error", r"profile\.csv:3: L must be > 0"),
    "one-row": ("t,L\n0,7\n", "error", r"need at least 2 rows"),
}
for label, (text, expect, field) in PROFILES.items():
    case(f"profile.{label}", BRAKE, expect, field, profile=text)
case("profile.compare-starts-late", ["pendulum", "compare", "--L", "7", "--V", "1.05", "--length-profile",
                                     "{profile}"], "error", r"covers t = 100", profile=PROFILES["starts-late"][0])
for label, path, field in [("empty-path", "", r"--length-profile: the file name is empty"),
                           ("dev-zero", "/dev/zero", r"/dev/zero:1: the line is longer than the limit"),
                           ("directory", "{tmp}", r"it is a directory"),
                           ("missing", "{tmp}/missing.csv", r"cannot open the length profile")]:
    case(f"profile.{label}", [a if a != "{profile}" else path for a in BRAKE], "error", field)

SEED_FIELD = r"--seed.*must be an integer from 0 to 18446744073709551615, got "
for label, seed in [("minus-one", "-1"), ("two-to-64", "18446744073709551616"), ("twenty-nines", "9" * 20),
                    ("hex", "0x10"), ("fraction", "1.5"), ("text", "abc"), ("plus", "+5"), ("exponent", "1e3")]:
    argv = list(UNCERTAINTY)
    argv[argv.index("--seed") + 1] = seed
    case(f"seed.{label}", argv, "error", SEED_FIELD + re.escape(seed), spec=ONE)
for label, seed in [("zero", "0"), ("largest", "18446744073709551615")]:
    argv = list(UNCERTAINTY)
    argv[argv.index("--seed") + 1] = seed
    case(f"seed.{label}", argv, "result", spec=ONE)
argv = list(SOBOL)
argv[argv.index("--seed") + 1] = "-1"
case("seed.sobol-minus-one", argv, "error", SEED_FIELD + "-1", spec=ONE)

# Threads beyond the cores are capped (no abort under an address-space limit of 4 GiB, prlimit --as).
FOUR_GIB = 4 << 30
for label, argv in [("sweep", ["sweep", "--lift", "GouPitan2", "--param", "t2", "--from", "0.5", "--to", "10",
                               "--steps", "600", "--format", "csv"]),
                    ("root-locus", ["root-locus", "--lift", "GouPitan2", "--from", "1", "--to", "50", "--steps",
                                    "600", "--format", "csv"]),
                    ("coeff-curve", ["coeff-curve", "--lift", "GouPitan2", "--steps", "600", "--format", "csv"])]:
    case(f"threads.{label}-600-under-4GiB", argv + ["--threads", "600"], "result", rlimit_as=FOUR_GIB)

SWEEP = ["sweep", "--lift", "GouPitan2", "--param", "K", "--from", "1e7", "--to", "5e7", "--steps", "3",
         "--format", "csv"]
for label, argv in [("sweep", SWEEP), ("uncertainty", UNCERTAINTY), ("sobol", SOBOL), ("reliability", RELIABILITY)]:
    case(f"output.{label}-file", argv + ["--output", "{tmp}/out"], "result", io="output-file", spec=ONE)
    case(f"output.{label}-dev-full", argv + ["--output", "/dev/full"], "error",
         r"--output: cannot write '/dev/full': No space left on device", spec=ONE)
    case(f"output.{label}-missing-directory", argv + ["--output", "/nonexistent-dir/out.csv"], "error",
         r"--output: cannot write '/nonexistent-dir/out.csv': its directory does not exist", spec=ONE)
case("output.sweep-empty-path", SWEEP + ["--output", ""], "error", r"--output: the file name is empty")
case("output.sweep-directory", SWEEP + ["--output", "{tmp}"], "error", r"--output: cannot write .*it is a directory")
case("output.report-missing-directory", ["report", "--output", "/nonexistent-dir/r.md"], "error",
     r"--output: cannot write '/nonexistent-dir/r\.md'")
case("output.sweep-path-with-esc", SWEEP + ["--output", "/nonexistent-dir/a\x1bb"], "error", r"a\\x1Bb")

case("compare.u-max-below-default-T", ["pendulum", "compare", "--L", "7", "--V", "1.05", "--u-max", "0.3",
                                       "--format", "csv"], "result")
case("compare.nonlinear-not-converged", ["pendulum", "compare", "--L", "7", "--V", "1.05", "--u-max", "0.3",
                                         "--nonlinear", "--format", "csv"], "error-or-result")
case("compare.T-1e12", ["pendulum", "compare", "--L", "6", "--V", "1.05", "--T", "1e12"], "error-or-result")

# Messages say what is wrong in the user's terms, never the internal root-bracket text.
NO_INTERNAL = r"^(?!.*root bracket)"
for label, argv in [("V-1e-300", ["--L", "7", "--V", "1e-300"]), ("L-1e300", ["--L", "1e300", "--V", "1.05"]),
                    ("L-1e-300", ["--L", "1e-300", "--V", "1.05"])]:
    case(f"message.time-optimal-{label}", ["pendulum", "time-optimal"] + argv + ["--u-max", "0.3"],
         "error-or-result", NO_INTERNAL + r".*(--L|--V|L = |V = |V / u_max)")
case("message.unknown-lift-esc-in-sweep", ["sweep", "--lift", "A\x1b[2JB", "--param", "K", "--from", "1",
                                            "--to", "2", "--steps", "2"], "error", r"A\\x1B\[2JB")

ids = [c["id"] for c in cases]
assert len(ids) == len(set(ids)), "duplicate case id"
CASES = cases

if __name__ == "__main__":
    group = sys.argv[sys.argv.index("--group") + 1] if "--group" in sys.argv else None
    for c in CASES:
        if group is None or c["group"] == group:
            print(json.dumps(c, ensure_ascii=True, sort_keys=True))
