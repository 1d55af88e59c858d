#!/usr/bin/env python3
"""Runs the hostile-input suite (generate_cases.py) against the liftdyn program and checks every case:

  always   no signal, no sanitizer report, finished within --timeout seconds, no inf or nan in stdout,
           no raw control byte on stderr, no internal function or type name in a message;
  error    exit 2 or 3, nothing on stdout, one line on stderr that matches the case's `field`;
  result   exit 0 and output on stdout;
  rows     exit 0 with output, or exit 2/3 with every row printed (the reference row "ok");
  error-or-result   either error or result, or the whole output then exit 3 with one line on stderr
                    (a numerical failure reported after the result).

A case marked `pending` needs another change (named) for its expectation; its failure is reported as
XFAIL and does not fail the run. Usage: run_cases.py LIFTDYN [--group G] [--timeout S] [--jobs N].
"""
import concurrent.futures
import os
import re
import resource
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate_cases import CASES  # noqa: E402

NON_FINITE = re.compile(rb"(?<![A-Za-z_])-?(inf|infinity|nan)(?![A-Za-z_])", re.IGNORECASE)
CONTROL = re.compile(rb"[\x00-\x09\x0b-\x1f\x7f]")
INTERNAL = re.compile(rb"\b[a-z][a-z0-9]*(_[a-z0-9]+)+: |std::|vector::|LiftParameters |[A-Z][a-z]+Options: |"
                      rb"DivergenceRule: |Pendulum: ")
SANITIZER = re.compile(rb"AddressSanitizer|LeakSanitizer|runtime error:|UndefinedBehaviorSanitizer")


def run_case(program, case, timeout):
    with tempfile.TemporaryDirectory(prefix="liftdynhostile") as tmp:
        lifts = os.path.join(tmp, "lifts.csv")
        io = case["io"]
        writer = None
        if io == "lifts-dir":
            lifts = os.path.join(tmp, "lifts.d")
            os.mkdir(lifts)
        elif io == "lifts-missing":
            lifts = os.path.join(tmp, "missing.csv")
        elif io == "lifts-fifo":
            os.mkfifo(lifts)

            def feed():
                with open(lifts, "wb") as f:
                    f.write(case["lifts"].encode("utf-8"))
            writer = threading.Thread(target=feed, daemon=True)
            writer.start()
        elif case["lifts"] is not None:
            with open(lifts, "wb") as f:
                f.write(case["lifts"].encode("utf-8"))
        paths = {"{lifts}": lifts, "{tmp}": tmp}
        for kind in ("spec", "profile"):
            paths["{" + kind + "}"] = os.path.join(tmp, kind + ".csv")
            if case.get(kind) is not None:
                with open(paths["{" + kind + "}"], "wb") as f:
                    f.write(case[kind].encode("utf-8"))

        def expand(arg):
            for key, value in paths.items():
                arg = arg.replace(key, value)
            return arg
        argv = [program] + [expand(a) for a in case["argv"]]
        stdin = case["stdin"].encode("utf-8") if case["stdin"] is not None else None
        stdout_target = subprocess.PIPE
        preexec = None
        if io == "stdout-dev-full":
            stdout_target = open("/dev/full", "wb")
        elif io == "stdout-closed":
            stdout_target = None
            preexec = lambda: os.close(1)  # noqa: E731
        if case.get("rlimit_as"):
            limit = case["rlimit_as"]
            preexec = lambda: resource.setrlimit(resource.RLIMIT_AS, (limit, limit))  # noqa: E731
        start = time.monotonic()
        try:
            p = subprocess.run(argv, input=stdin, stdin=None if stdin is not None else subprocess.DEVNULL,
                               stdout=stdout_target, stderr=subprocess.PIPE, timeout=timeout, preexec_fn=preexec)
        except subprocess.TimeoutExpired:
            return [f"no result within {timeout} s (hang)"], time.monotonic() - start
        finally:
            if stdout_target not in (subprocess.PIPE, None):
                stdout_target.close()
        elapsed = time.monotonic() - start
        if writer is not None:
            writer.join(1)
        # The scratch directory's random name (letters, digits, '_') is no internal name of the program.
        problems = check(case, p.returncode, p.stdout or b"", p.stderr.replace(tmp.encode(), b"TMPDIR"))
        if io == "output-file" and p.returncode == 0:
            out_file = os.path.join(tmp, "out")
            if p.stdout:
                problems.append(f"{len(p.stdout)} bytes on stdout with --output")
            if not os.path.isfile(out_file) or os.path.getsize(out_file) == 0:
                problems.append("--output file missing or empty")
            if any(name.startswith("out.tmp") for name in os.listdir(tmp)):
                problems.append("temporary file left beside the --output file")
        return problems, elapsed


def check(case, code, out, err):
    problems = []
    if code < 0:
        problems.append(f"killed by signal {-code}")
    if SANITIZER.search(err):
        problems.append("sanitizer report")
    if m := NON_FINITE.search(out):
        problems.append(f"stdout contains {m.group(0).decode()!r}")
    if CONTROL.search(err):
        problems.append("raw control byte on stderr")
    if m := INTERNAL.search(err):
        problems.append(f"internal name in the message: {m.group(0).decode(errors='replace')!r}")
    lines = err.decode(errors="replace").strip().splitlines()

    def error_problems():
        p = []
        if code not in (2, 3):
            p.append(f"exit {code}, expected 2 or 3")
        if out:
            p.append(f"{len(out)} bytes on stdout with an error")
        if len(lines) != 1:
            p.append(f"{len(lines)} lines on stderr, expected one")
        if case["field"] and not re.search(case["field"], err.decode(errors="replace")):
            p.append(f"message does not match {case['field']!r}")
        return p

    def result_problems():
        p = []
        if code != 0:
            p.append(f"exit {code}, expected 0")
        if not out and case["io"] is None:
            p.append("nothing on stdout")
        return p

    expect = case["expect"]
    if expect == "error":
        problems += error_problems()
    elif expect == "result":
        problems += result_problems()
    elif expect == "error-or-result":
        # A third outcome: the whole output, then exit 3 with one line naming the numerical failure.
        e, r = error_problems(), result_problems()
        reported = code == 3 and out and len(lines) == 1
        if e and r and not reported:
            problems += [f"neither an error ({'; '.join(e)}) nor a result ({'; '.join(r)})"]
    elif expect == "rows":
        if code not in (0, 2, 3):
            problems.append(f"exit {code}, expected 0, 2 or 3")
        if code != 0 and len(lines) != 1:
            problems.append(f"{len(lines)} lines on stderr, expected one")
        if case["lifts"] is not None and "Reference" in case["lifts"]:
            if not re.search(rb"^Reference,.*\bok\b", out, re.M):
                problems.append("the reference row is missing or not ok")
        elif not out:
            problems.append("nothing on stdout")
    if problems:
        problems.append(f"exit {code}; stderr: {err.decode(errors='replace').strip()[:300]!r}")
    return problems


def main():
    args = sys.argv[1:]
    program = args[0]
    group = args[args.index("--group") + 1] if "--group" in args else None
    timeout = float(args[args.index("--timeout") + 1]) if "--timeout" in args else 20.0
    jobs = int(args[args.index("--jobs") + 1]) if "--jobs" in args else 2
    cases = [c for c in CASES if group is None or c["group"] == group]
    # --sanitized: the program is an ASan build, which reserves terabytes of shadow memory at start, so
    # under an address-space limit the runtime fails before the program runs: those cases are skipped
    # (the Release build runs them).
    skipped = [c for c in cases if "--sanitized" in args and c.get("rlimit_as")]
    cases = [c for c in cases if c not in skipped]
    failed, xfail, xpass = [], [], []
    slowest = (0.0, "")
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        results = pool.map(lambda c: (c, *run_case(program, c, timeout)), cases)
        for case, problems, elapsed in results:
            slowest = max(slowest, (elapsed, case["id"]))
            if problems and case["pending"]:
                xfail.append((case, problems))
            elif problems:
                failed.append((case, problems))
            elif case["pending"]:
                xpass.append(case)
    for case, problems in xfail:
        print(f"XFAIL {case['id']} (needs {case['pending']}): {'; '.join(problems)}")
    for case in xpass:
        print(f"XPASS {case['id']} (marked pending {case['pending']}: the mark can go)")
    for case, problems in failed:
        print(f"FAIL  {case['id']}: {'; '.join(problems)}")
    print(f"{len(cases)} cases{' in group ' + group if group else ''}: {len(cases) - len(failed) - len(xfail)} "
          f"passed, {len(failed)} failed, {len(xfail)} pending (XFAIL), {len(xpass)} XPASS, "
          f"{len(skipped)} skipped (address-space limits under ASan); slowest {slowest[1]} {slowest[0]:.2f} s")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
