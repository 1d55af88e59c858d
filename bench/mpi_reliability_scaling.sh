#!/usr/bin/env bash
# MPI parallel efficiency of `liftdyn reliability --method subset --criterion eigen` (docs/scaling.md):
# 1 rank and 2 ranks, one thread each, back to back, `rounds` times. Prints the wall time and every
# rank's CPU time (user + sys, from /usr/bin/time): on a loaded machine the wall time measures the load,
# and the CPU-based efficiency T1_cpu / (2 max(rank cpu at 2 ranks)) is the one to read.
# Usage: bench/mpi_reliability_scaling.sh [path/to/liftdyn] [samples a level] [rounds]
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN="${1:-$(find build* -type f -name liftdyn -perm -u+x 2>/dev/null | head -n 1)}"
SAMPLES="${2:-200000}"
ROUNDS="${3:-5}"
args=(reliability --lift GouPitan2 --spec data/uncertainty_example.csv --n-required 1.85 --method subset
      --samples "${SAMPLES}" --seed 4 --criterion eigen --threads 1 --format json)
for round in $(seq "${ROUNDS}"); do
  echo "round ${round}: $(uptime | sed 's/.*load/load/')"
  for np in 1 2; do
    mpirun --allow-run-as-root --oversubscribe -np "${np}" /usr/bin/time -f "${np} ranks: rank cpu %U + %S s, wall %e s" \
      "${LIFTDYN}" "${args[@]}" >/dev/null
  done
done
