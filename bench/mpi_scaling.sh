#!/usr/bin/env bash
# MPI parallel efficiency of `liftdyn uncertainty` (docs/scaling.md): wall time of 2e7 static samples
# with 1 rank and with 2 ranks, one thread each, measured back to back in one run (the ratio is what
# counts on a shared machine). Usage: bench/mpi_scaling.sh [path/to/liftdyn] [samples]
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN="${1:-$(find build* -type f -name liftdyn -perm -u+x 2>/dev/null | head -n 1)}"
SAMPLES="${2:-20000000}"
run() {
  local np=$1 start end
  start=$(date +%s.%N)
  mpirun --allow-run-as-root --oversubscribe -np "${np}" "${LIFTDYN}" uncertainty --lift GouPitan2 \
    --spec data/uncertainty_example.csv --samples "${SAMPLES}" --seed 1 --threads 1 --format json >/dev/null
  end=$(date +%s.%N)
  echo "${end} - ${start}" | bc -l
}
t1=$(run 1)
t2=$(run 2)
echo "samples ${SAMPLES}: 1 rank ${t1} s, 2 ranks ${t2} s, speed-up $(echo "${t1} / ${t2}" | bc -l), efficiency $(echo "${t1} / (2 * ${t2})" | bc -l)"
