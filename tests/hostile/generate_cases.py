#!/usr/bin/env python3
"""The hostile-input suite of docs/reliability.md: CASES, the list that tests/hostile/run_cases.py runs
under ctest (`generate_cases.py [--group G]` prints it as JSON lines). Each case:

  id       unique name, "<group>.<detail>"
  group    structure | column | name | flag | io | reproducer
  argv     the program's arguments; "{lifts}" stands for the case's lifts file
  lifts    text of the lifts file written for the case (or null)
  stdin    text on standard input (or null: /dev/null)
  io       special plumbing: "stdout-dev-full", "stdout-closed", "lifts-fifo", "lifts-dir",
           "lifts-missing" (or null)
  expect   the class: "error" (exit 2 or 3, empty stdout, one line on stderr matching `field`),
           "result" (exit 0, complete stdout), "rows" (exit 0 with every row ok, or exit 2/3 with
           every row printed, the bad one with its status, the reference row ok),
           "error-or-result" (either of the first two: work the program may do or refuse)
  field    regex the error line must match (names the field, value or line), or null
  pending  helper whose fix the expectation needs beyond this branch (or null)
"""
import json
import os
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


def case(id, argv, expect, field=None, lifts=None, stdin=None, io=None, pending=None, group=None):
    cases.append({"id": id, "group": group or id.split(".")[0], "argv": argv, "lifts": lifts, "stdin": stdin,
                  "io": io, "expect": expect, "field": field, "pending": pending})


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

ids = [c["id"] for c in cases]
assert len(ids) == len(set(ids)), "duplicate case id"
CASES = cases

if __name__ == "__main__":
    group = sys.argv[sys.argv.index("--group") + 1] if "--group" in sys.argv else None
    for c in CASES:
        if group is None or c["group"] == group:
            print(json.dumps(c, ensure_ascii=True, sort_keys=True))
