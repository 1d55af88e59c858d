#!/usr/bin/env bash
# Builds the benchmarks (Release, build-bench/) and runs every bench/*_bench and the SciPy/NumPy
# side-by-side comparisons, printing medians. Not part of the test suite (timings are not tests).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DLIFTDYN_BUILD_BENCHMARKS=ON -DLIFTDYN_BUILD_TESTS=OFF >&2
cmake --build build-bench -j2 >&2
for b in build-bench/bench/*_bench; do
  echo "== $b"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
done
for script in bench/compare_*.py; do
  echo "== $script"
  /usr/bin/python3 "$script" build-bench
done
