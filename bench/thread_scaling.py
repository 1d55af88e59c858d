#!/usr/bin/env python3
"""Thread scaling of every parallel path: bench/thread_scaling_bench on 1 and 2 threads, in one run.

For each benchmark the speed-up is the median wall time on 1 thread over the median on 2 threads, over
ROUNDS runs of the program (each runs every benchmark once on 1 and then on 2 threads, so the two
alternate). Beside them,
BM_IndependentArithmetic: a loop of independent arithmetic, one store per item and nothing shared,
the speed-up this machine gives at best (a shared or throttled VM gives less than 2x). Wall times are
only meaningful on an otherwise idle machine: the load average is printed before and after.
Run: /usr/bin/python3 bench/thread_scaling.py BUILD (a build with -DLIFTDYN_BUILD_BENCHMARKS=ON).
"""
import json
import os
import statistics
import subprocess
import sys

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
ROUNDS = int(os.environ.get("LIFTDYN_BENCH_ROUNDS", "5"))
TARGET = 1.8


def main():
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    times = {}
    for _ in range(ROUNDS):
        out = subprocess.run([f"{BUILD}/bench/thread_scaling_bench", "--benchmark_format=json"], check=True,
                             capture_output=True, text=True).stdout
        for b in json.loads(out)["benchmarks"]:
            name, threads = b["run_name"].split("/threads:")
            times.setdefault(name, {}).setdefault(int(threads.split("/")[0]), []).append(b["real_time"])
    print(f"load average after:  {os.getloadavg()[0]:.2f}")
    limit = None
    print(f"wall-time medians of {ROUNDS} rounds")
    print(f"{'benchmark':28} {'1 thread':>12} {'2 threads':>12} {'speed-up':>9}  target {TARGET}x")
    for name, by_threads in times.items():
        one, two = statistics.median(by_threads[1]), statistics.median(by_threads[2])
        ratio = one / two
        if name == "BM_IndependentArithmetic":
            limit = ratio
            verdict = "(the machine's limit)"
        else:
            verdict = "met" if ratio >= TARGET else "missed"
            if limit is not None:
                verdict += f", {ratio / limit:.0%} of the limit"
        print(f"{name:28} {one:10.1f}ms {two:10.1f}ms {ratio:8.2f}x  {verdict}")


if __name__ == "__main__":
    main()
