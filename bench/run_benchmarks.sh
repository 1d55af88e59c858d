#!/usr/bin/env bash
# Builds the benchmarks and the Python module (Release, build-bench/) and runs every bench/*_bench and
# the SciPy/NumPy and Python side-by-side comparisons, printing medians. Not part of the test suite
# (timings are not tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DLIFTDYN_BUILD_BENCHMARKS=ON -DLIFTDYN_BUILD_TESTS=OFF \
  -DLIFTDYN_PYTHON=ON -DPython_EXECUTABLE=/usr/bin/python3 >&2
cmake --build build-bench -j2 >&2
for b in build-bench/bench/*_bench; do
  echo "== $b"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
done
for script in bench/compare_*.py bench/scipy_*.py bench/python_overhead.py bench/python_many_designs.py \
  bench/thread_scaling.py bench/openturns_*.py; do
  echo "== $script"
  /usr/bin/python3 "$script" build-bench
done
echo "== liftdyn batch (seven lifts, every column), wall time of 11 runs"
/usr/bin/python3 - <<'PY'
import statistics, subprocess, time
for extra in ([], ["--integrator", "rk45"]):
    times = []
    for _ in range(11):
        start = time.perf_counter()
        subprocess.run(["build-bench/apps/liftdyn/liftdyn", "batch", "--format", "csv", *extra], check=True,
                       stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    print(f"batch {' '.join(extra) or '(default: exact propagator)'}: median {statistics.median(times) * 1e3:.1f} ms")
PY
