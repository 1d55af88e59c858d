#!/usr/bin/env python3
"""`liftdyn lifts check` keeps its memory proportional and small on a large lifts file
(docs/reliability.md): the bundled lifts repeated under new names to ROWS rows, checked in each
format, the program's peak resident set per row below the bound. Usage: lifts_check_memory.py CLI DATA_DIR
"""
import os
import subprocess
import sys
import tempfile

ROWS = 100_000
# Peak RSS per row [bytes]: 3.3-5.1 kB measured with 40-byte output values (csv, table, json); 6.5-8.3 kB
# before (144-byte values). The bound is between the two.
BOUND_PER_ROW = 5_600


def main() -> int:
    cli, data_dir = sys.argv[1], sys.argv[2]
    with open(os.path.join(data_dir, "ship_lifts.csv"), encoding="utf-8") as f:
        lines = [line for line in f.read().splitlines() if line and not line.startswith("#")]
    header, rows = lines[0], [line.split(",", 1)[1] for line in lines[1:]]
    failures = 0
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "lifts.csv")
        with open(path, "w", encoding="utf-8") as f:
            f.write(header + "\n")
            for i in range(ROWS):
                f.write(f"L{i:06d},{rows[i % len(rows)]}\n")
        for fmt in ("csv", "table", "json"):
            # A child of its own, so RUSAGE_CHILDREN is this run's peak alone.
            code = ("import resource, subprocess, sys\n"
                    f"r = subprocess.run([{cli!r}, 'lifts', 'check', {path!r}, '--format', {fmt!r}],"
                    " stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)\n"
                    "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n")
            out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
            returncode, peak_kb = (int(v) for v in out.split())
            per_row = peak_kb * 1024 / ROWS
            ok = returncode == 0 and per_row < BOUND_PER_ROW
            failures += not ok
            print(f"lifts check --format {fmt}: exit {returncode}, peak {peak_kb / 1024:.0f} MB, "
                  f"{per_row:.0f} B per row (bound {BOUND_PER_ROW}): {'ok' if ok else 'FAILED'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
