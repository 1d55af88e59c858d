#!/usr/bin/env bash
# Paper 1's Figs. 3-9, the root locus in a and paper 2's Figs. 3-4 with the robustness curve and the
# uncertainty figures (docs/uncertainty.md): runs the
# liftdyn CLI into OUT/data/*.csv, then draws OUT/*.png (the crane extensions' figures by
# scripts/plot_crane_extensions.py, which runs the CLI itself, as scripts/plot_uncertainty.py does to count
# the histogram's tails) with Debian's matplotlib (/usr/bin/python3, not a pyenv python).
# Usage: scripts/figures.sh [--data-only] [--out DIR] [path/to/liftdyn]
#   --data-only  write the data files only (what the test docs.figure_data_is_current compares)
#   --out DIR    output directory (default docs/figures); data go to DIR/data
#   liftdyn      the program (default: the first liftdyn under build*/)
set -euo pipefail
cd "$(dirname "$0")/.."
DATA_ONLY=0
OUT=docs/figures
LIFTDYN=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --data-only) DATA_ONLY=1 ;;
    --out) OUT="$2"; shift ;;
    -*) echo "figures.sh: unknown option '$1'" >&2; exit 2 ;;
    *) LIFTDYN="$1" ;;
  esac
  shift
done
LIFTDYN="${LIFTDYN:-$(find build* -type f -name liftdyn -perm -u+x 2>/dev/null | head -n 1)}"
if [[ -z "${LIFTDYN}" || ! -x "${LIFTDYN}" ]]; then
  echo "figures.sh: no liftdyn executable found; build first or pass its path" >&2
  exit 2
fi
PYTHON=/usr/bin/python3
DATA="${OUT}/data"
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

# Figs. 8-9: 500 s responses of GouPitan2 from the paper's disturbance (Sec. 4), damped (Fig. 8) and
# undamped (Fig. 9), at the paper's a just below / at its critical distance and 1 cm (the paper's
# bisection step) below / above the engine's time-domain critical distance (rounded to 0.1 mm). The
# engine's cases, drawn on linear axes, are sampled every 0.25 s (about 17 points per 4.2 s period of
# the slow pitch-sloshing mode): at 1 s steps the sampled peaks of that oscillation beat with a period
# of about 100 s that the motion does not have. The paper's cases, drawn as |angle| on log axes, keep 1 s.
pub() { grep "^$1," data/published_values.csv | cut -d, -f2; }  # a number printed in the papers
distances="${DATA}/fig8_9_distances.csv"
echo "figure,case,a" >"${distances}"
for figure in 8 9; do
  if [[ ${figure} == 8 ]]; then flag=(); damping=damped; else flag=(--undamped); damping=undamped; fi
  paper_below=$(pub "p1.sec4.a_diverging_${damping}")
  paper_above=$(pub "p1.sec4.a_cr_${damping}")
  a_cr=$("${LIFTDYN}" critical --lift GouPitan2 --method time --integrator exact "${flag[@]}" --format json |
    "${PYTHON}" -c 'import json, sys; print("%.4f" % json.load(sys.stdin)["a_cr"])')
  engine_below=$("${PYTHON}" -c "print(f'{${a_cr} - 0.01:.4f}')")
  engine_above=$("${PYTHON}" -c "print(f'{${a_cr} + 0.01:.4f}')")
  echo "${figure},engine_critical,${a_cr}" >>"${distances}"
  for case in paper_below paper_above engine_below engine_above; do
    a="${!case}"
    if [[ ${case} == engine_* ]]; then dt=0.25; else dt=1; fi
    echo "${figure},${case},${a}" >>"${distances}"
    "${LIFTDYN}" simulate --lift GouPitan2 --a "${a}" --t-end 500 --dt "${dt}" --integrator exact "${flag[@]}" \
      --format csv >"${DATA}/fig${figure}_${case}.csv"
  done
done

# Root locus in a (GouPitan2): the 14 eigenvalues for a in [5, 40] m.
"${LIFTDYN}" root-locus --lift GouPitan2 --from 5 --to 40 --steps 141 --format csv >"${DATA}/root_locus.csv"
"${LIFTDYN}" root-locus --lift GouPitan2 --from 5 --to 40 --steps 141 --format json >"${DATA}/root_locus.json"

# Paper 2, Figs. 3-4 (L = 7 m, three speeds): adaptive / digital damping and the optimal control at the
# same T; the residual sway of every method against an error in the rope length.
L=7
Tn=$("${PYTHON}" -c "import math; print(repr(2 * math.pi * math.sqrt(${L} / 9.80665)))")
T075=$("${PYTHON}" -c "print(repr(0.75 * ${Tn}))")
for V in 0.8333333333333334 1.05 1.3333333333333333; do
  for run in "fig3 adaptive ${Tn}" "fig3 optimal ${Tn}" "fig4 digital ${T075}" "fig4 optimal ${T075}"; do
    read -r figure method T <<<"${run}"
    "${LIFTDYN}" pendulum brake --method "${method}" --L "${L}" --V "${V}" --T "${T}" --dt 0.02 --format csv \
      >"${DATA}/crane_${figure}_${method}_V${V:0:4}.csv"
  done
done
"${LIFTDYN}" pendulum robustness --L "${L}" --V 1.05 --T "${Tn}" --steps 81 --format csv \
  >"${DATA}/crane_robustness.csv"

# docs/uncertainty.md: tornado of elasticities, a_cr histogram, Sobol indices (GouPitan2).
SPEC=data/uncertainty_example.csv
N_REQUIRED=1.9
SEED=1
"${LIFTDYN}" sensitivity --lift GouPitan2 --format csv >"${DATA}/sensitivity_goupitan2.csv"
# The CSV has two blocks (statistics, then the histogram after a blank line): one file each.
"${LIFTDYN}" uncertainty --lift GouPitan2 --spec "${SPEC}" --samples 1000000 --seed "${SEED}" --n-required "${N_REQUIRED}" \
  --format csv >"${DATA}/uncertainty_goupitan2.both"
awk -v stats="${DATA}/uncertainty_goupitan2.csv" -v bins="${DATA}/uncertainty_histogram_goupitan2.csv" \
  '/^$/ { second = 1; next } { print > (second ? bins : stats) }' "${DATA}/uncertainty_goupitan2.both"
rm "${DATA}/uncertainty_goupitan2.both"
"${LIFTDYN}" sobol --lift GouPitan2 --spec "${SPEC}" --samples 100000 --seed "${SEED}" --format csv >"${DATA}/sobol_goupitan2.csv"

[[ ${DATA_ONLY} == 1 ]] && exit 0
"${PYTHON}" scripts/plot_figures.py "${DATA}" "${OUT}"
"${PYTHON}" scripts/plot_crane.py "${DATA}" "${OUT}"
"${PYTHON}" scripts/plot_uncertainty.py "${DATA}" "${OUT}" 36.2 "${N_REQUIRED}" "${LIFTDYN}" "${SPEC}" "${SEED}"
"${PYTHON}" scripts/plot_crane_extensions.py "${LIFTDYN}" "${OUT}"
