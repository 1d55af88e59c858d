#!/usr/bin/env bash
# The figures of docs/uncertainty.md: runs `liftdyn sensitivity`, `uncertainty` and `sobol` for GouPitan2
# into docs/figures/data/*.csv and draws docs/figures/{tornado,uncertainty_histogram,sobol}_goupitan2.png.
# Usage: scripts/uncertainty_figures.sh [path/to/liftdyn]   (default: the first liftdyn under build*/)
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN="${1:-$(find build* -type f -name liftdyn -perm -u+x 2>/dev/null | head -n 1)}"
if [[ -z "${LIFTDYN}" || ! -x "${LIFTDYN}" ]]; then
  echo "uncertainty_figures.sh: no liftdyn executable found; build first or pass its path" >&2
  exit 2
fi
DATA=docs/figures/data
SPEC=data/uncertainty_example.csv
N_REQUIRED=1.9
mkdir -p "${DATA}"
"${LIFTDYN}" sensitivity --lift GouPitan2 --format csv >"${DATA}/sensitivity_goupitan2.csv"
"${LIFTDYN}" uncertainty --lift GouPitan2 --spec "${SPEC}" --samples 1000000 --seed 1 --n-required "${N_REQUIRED}" \
  --format csv >"${DATA}/uncertainty_goupitan2.csv"
"${LIFTDYN}" sobol --lift GouPitan2 --spec "${SPEC}" --samples 100000 --seed 1 --format csv >"${DATA}/sobol_goupitan2.csv"
/usr/bin/python3 scripts/plot_uncertainty.py "${DATA}" docs/figures 36.2 "${N_REQUIRED}"
