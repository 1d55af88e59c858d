#!/usr/bin/env bash
# Paper 1's Figs. 3-7, the root locus in a and the uncertainty figures (docs/uncertainty.md): runs the liftdyn CLI into docs/figures/data/*.csv, then
# draws docs/figures/*.png with Debian's matplotlib (/usr/bin/python3, not a pyenv python).
# Usage: scripts/figures.sh [path/to/liftdyn]   (default: the first liftdyn under build*/)
set -euo pipefail
cd "$(dirname "$0")/.."
LIFTDYN="${1:-$(find build* -type f -name liftdyn -perm -u+x 2>/dev/null | head -n 1)}"
if [[ -z "${LIFTDYN}" || ! -x "${LIFTDYN}" ]]; then
  echo "figures.sh: no liftdyn executable found; build first or pass its path" >&2
  exit 2
fi
DATA=docs/figures/data
mkdir -p "${DATA}"

# Fig. 3: b12, b13, b14 against a in [0, 30] m (GouPitan2, SI units).
"${LIFTDYN}" coeff-curve --lift GouPitan2 --a-min 0 --a-max 30 --steps 301 --format csv >"${DATA}/fig3_coefficients.csv"
"${LIFTDYN}" coeff-min --lift GouPitan2 --format csv >"${DATA}/fig3_coefficient_minima.csv"

# Fig. 4: eta against t2 (Eq. 24) beside the engine's a_cr_static(t2) / a_cr_static(t2 -> 0).
"${LIFTDYN}" sweep --lift GouPitan2 --param t2 --from 0 --to 10 --steps 101 --format csv >"${DATA}/fig4_eta_t2.csv"

# Fig. 5: xi against C for several t1 (Eq. 30) beside a_cr_static(t2 -> 0) / a''.
for t1 in 0.5 1 2 4; do
  "${LIFTDYN}" sweep --lift GouPitan2 --param C --from 5e8 --to 5e9 --steps 91 --set "t1=${t1}" --format csv \
    >"${DATA}/fig5_xi_C_t1_${t1}.csv"
done

# Fig. 6: a against H for several d, and against d for several H (ShuiKou, K by Eq. 32, R = 33 d).
for d in 0.032 0.040 0.048 0.056 0.064 0.072 0.080; do
  "${LIFTDYN}" sweep --lift ShuiKou --param H --from 120 --to 200 --steps 81 --set "d=${d}" --format csv \
    >"${DATA}/fig6_a_H_d_${d}.csv"
done
for H in 120 140 160 180 200; do
  "${LIFTDYN}" sweep --lift ShuiKou --param d --from 0.032 --to 0.080 --steps 97 --set "H=${H}" --format csv \
    >"${DATA}/fig6_a_d_H_${H}.csv"
done
"${LIFTDYN}" optimize-hd --lift ShuiKou --format json >"${DATA}/fig6_optimum.json"

# Fig. 7: a against C for several R, and against K for several R (GouPitan2).
for R in 1.5 2.0 2.5 3.0; do
  "${LIFTDYN}" sweep --lift GouPitan2 --param C --from 5e8 --to 5e9 --steps 91 --set "R=${R}" --format csv \
    >"${DATA}/fig7a_a_C_R_${R}.csv"
  "${LIFTDYN}" sweep --lift GouPitan2 --param K --from 1e7 --to 2e8 --steps 96 --set "R=${R}" --format csv \
    >"${DATA}/fig7b_a_K_R_${R}.csv"
done

# Root locus in a (GouPitan2): the 14 eigenvalues for a in [5, 40] m.
"${LIFTDYN}" root-locus --lift GouPitan2 --from 5 --to 40 --steps 141 --format csv >"${DATA}/root_locus.csv"
"${LIFTDYN}" root-locus --lift GouPitan2 --from 5 --to 40 --steps 141 --format json >"${DATA}/root_locus.json"

/usr/bin/python3 scripts/plot_figures.py "${DATA}" docs/figures

# docs/uncertainty.md: tornado of elasticities, a_cr histogram, Sobol indices (GouPitan2).
SPEC=data/uncertainty_example.csv
N_REQUIRED=1.9
"${LIFTDYN}" sensitivity --lift GouPitan2 --format csv >"${DATA}/sensitivity_goupitan2.csv"
"${LIFTDYN}" uncertainty --lift GouPitan2 --spec "${SPEC}" --samples 1000000 --seed 1 --n-required "${N_REQUIRED}" \
  --format csv >"${DATA}/uncertainty_goupitan2.csv"
"${LIFTDYN}" sobol --lift GouPitan2 --spec "${SPEC}" --samples 100000 --seed 1 --format csv >"${DATA}/sobol_goupitan2.csv"
/usr/bin/python3 scripts/plot_uncertainty.py "${DATA}" docs/figures 36.2 "${N_REQUIRED}"
