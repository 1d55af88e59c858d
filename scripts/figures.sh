#!/usr/bin/env bash
# Paper 1's Figs. 3-9, the root locus in a and paper 2's Figs. 3-4 with the robustness curve and the
# uncertainty figures (docs/uncertainty.md): runs the liftdyn CLI into OUT/data/*.csv (the data behind
# the figures, which the test docs.figure_data_is_current compares), then draws OUT/*.png with the
# module's plot() methods (scripts/plot_figures.py, plot_crane.py, plot_crane_extensions.py,
# plot_uncertainty.py) and matplotlib.
# Usage: scripts/figures.sh [--data-only] [--out DIR] [--lift NAME] [--hd-lift NAME] [path/to/liftdyn]
#   --data-only    write the data files only (what the test docs.figure_data_is_current compares)
#   --out DIR      output directory (default docs/figures); data go to DIR/data
#   --lift NAME    the lift of every figure but Fig. 6 (default GouPitan2, the lift of paper 1's figures)
#   --hd-lift NAME the lift of Fig. 6, the (H, d) design (default ShuiKou)
#   liftdyn        the program (default: the first liftdyn under build*/)
# The Python interpreter is ${PYTHON:-python3} from the PATH; it must be the one the module was built for
# (the CMake build's -DPython_EXECUTABLE). The module is imported from the build of the program
# (<build>/python, beside <build>/apps/liftdyn/liftdyn) unless PYTHONPATH already finds one.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA_ONLY=0
OUT=docs/figures
LIFT=GouPitan2
HD_LIFT=ShuiKou
LIFTDYN=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --data-only) DATA_ONLY=1 ;;
    --out) OUT="$2"; shift ;;
    --lift) LIFT="$2"; shift ;;
    --hd-lift) HD_LIFT="$2"; shift ;;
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
PYTHON="${PYTHON:-python3}"
DATA="${OUT}/data"
NAME="${LIFT,,}"  # the lift in the data files' names
mkdir -p "${DATA}"

# Fig. 3: b12, b13, b14 against a in [0, 30] m (GouPitan2, SI units).
"${LIFTDYN}" coeff-curve --lift "${LIFT}" --a-min 0 --a-max 30 --steps 301 --format csv >"${DATA}/fig3_coefficients.csv"
"${LIFTDYN}" coeff-min --lift "${LIFT}" --format csv >"${DATA}/fig3_coefficient_minima.csv"

# Fig. 4: eta against t2 (Eq. 24) beside the engine's a_cr_static(t2) / a_cr_static(t2 -> 0).
"${LIFTDYN}" sweep --lift "${LIFT}" --param t2 --from 0 --to 10 --steps 101 --format csv >"${DATA}/fig4_eta_t2.csv"

# Fig. 5: xi against C for several t1 (Eq. 30) beside a_cr_static(t2 -> 0) / a''.
for t1 in 0.5 1 2 4; do
  "${LIFTDYN}" sweep --lift "${LIFT}" --param C --from 5e8 --to 5e9 --steps 91 --set "t1=${t1}" --format csv \
    >"${DATA}/fig5_xi_C_t1_${t1}.csv"
done

# Fig. 6: a against H for several d, and against d for several H (ShuiKou, K by Eq. 32, R = 33 d).
for d in 0.032 0.040 0.048 0.056 0.064 0.072 0.080; do
  "${LIFTDYN}" sweep --lift "${HD_LIFT}" --param H --from 120 --to 200 --steps 81 --set "d=${d}" --format csv \
    >"${DATA}/fig6_a_H_d_${d}.csv"
done
for H in 120 140 160 180 200; do
  "${LIFTDYN}" sweep --lift "${HD_LIFT}" --param d --from 0.032 --to 0.080 --steps 97 --set "H=${H}" --format csv \
    >"${DATA}/fig6_a_d_H_${H}.csv"
done
"${LIFTDYN}" optimize-hd --lift "${HD_LIFT}" --format json >"${DATA}/fig6_optimum.json"

# Fig. 7: a against C for several R, and against K for several R (GouPitan2).
for R in 1.5 2.0 2.5 3.0; do
  "${LIFTDYN}" sweep --lift "${LIFT}" --param C --from 5e8 --to 5e9 --steps 91 --set "R=${R}" --format csv \
    >"${DATA}/fig7a_a_C_R_${R}.csv"
  "${LIFTDYN}" sweep --lift "${LIFT}" --param K --from 1e7 --to 2e8 --steps 96 --set "R=${R}" --format csv \
    >"${DATA}/fig7b_a_K_R_${R}.csv"
done

# Figs. 8-9: 500 s responses of the lift from the paper's disturbance (Sec. 4), damped (Fig. 8) and
# undamped (Fig. 9), at the paper's a just below / at its critical distance (for GouPitan2, the lift of
# the paper's; for another lift its a_cr -/+ 10 cm) and 1 cm (the paper's bisection step) below / above
# the engine's time-domain critical distance (rounded to 0.1 mm). The
# engine's cases, drawn on linear axes, are sampled every 0.25 s (about 17 points per 4.2 s period of
# the slow pitch-sloshing mode): at 1 s steps the sampled peaks of that oscillation beat with a period
# of about 100 s that the motion does not have. The paper's cases, drawn as |angle| on log axes, keep 1 s.
pub() { grep "^$1," data/published_values.csv | cut -d, -f2; }  # a number printed in the papers
distances="${DATA}/fig8_9_distances.csv"
echo "figure,case,a" >"${distances}"
for figure in 8 9; do
  if [[ ${figure} == 8 ]]; then flag=(); damping=damped; else flag=(--undamped); damping=undamped; fi
  a_cr=$("${LIFTDYN}" critical --lift "${LIFT}" --method time --integrator exact "${flag[@]}" --format json |
    "${PYTHON}" -c 'import json, sys; print("%.4f" % json.load(sys.stdin)["a_cr"])')
  engine_below=$("${PYTHON}" -c "print(f'{${a_cr} - 0.01:.4f}')")
  engine_above=$("${PYTHON}" -c "print(f'{${a_cr} + 0.01:.4f}')")
  if [[ ${LIFT,,} == goupitan2 ]]; then
    paper_below=$(pub "p1.sec4.a_diverging_${damping}")
    paper_above=$(pub "p1.sec4.a_cr_${damping}")
  else
    paper_below=$("${PYTHON}" -c "print(f'{${a_cr} - 0.1:.4f}')")
    paper_above=$("${PYTHON}" -c "print(f'{${a_cr} + 0.1:.4f}')")
  fi
  echo "${figure},engine_critical,${a_cr}" >>"${distances}"
  for case in paper_below paper_above engine_below engine_above; do
    a="${!case}"
    if [[ ${case} == engine_* ]]; then dt=0.25; else dt=1; fi
    echo "${figure},${case},${a}" >>"${distances}"
    "${LIFTDYN}" simulate --lift "${LIFT}" --a "${a}" --t-end 500 --dt "${dt}" --integrator exact "${flag[@]}" \
      --format csv >"${DATA}/fig${figure}_${case}.csv"
  done
done

# Root locus in a (GouPitan2): the 14 eigenvalues for a in [5, 40] m.
"${LIFTDYN}" root-locus --lift "${LIFT}" --from 5 --to 40 --steps 141 --format csv >"${DATA}/root_locus.csv"
"${LIFTDYN}" root-locus --lift "${LIFT}" --from 5 --to 40 --steps 141 --format json >"${DATA}/root_locus.json"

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
"${LIFTDYN}" sensitivity --lift "${LIFT}" --format csv >"${DATA}/sensitivity_${NAME}.csv"
# The CSV has two blocks (statistics, then the histogram after a blank line): one file each.
"${LIFTDYN}" uncertainty --lift "${LIFT}" --spec "${SPEC}" --samples 1000000 --seed "${SEED}" --n-required "${N_REQUIRED}" \
  --format csv >"${DATA}/uncertainty_${NAME}.both"
awk -v stats="${DATA}/uncertainty_${NAME}.csv" -v bins="${DATA}/uncertainty_histogram_${NAME}.csv" \
  '/^$/ { second = 1; next } { print > (second ? bins : stats) }' "${DATA}/uncertainty_${NAME}.both"
rm "${DATA}/uncertainty_${NAME}.both"
"${LIFTDYN}" sobol --lift "${LIFT}" --spec "${SPEC}" --samples 100000 --seed "${SEED}" --format csv >"${DATA}/sobol_${NAME}.csv"

[[ ${DATA_ONLY} == 1 ]] && exit 0
BUILD="$(cd "$(dirname "${LIFTDYN}")/../.." && pwd)"
export PYTHONPATH="${BUILD}/python${PYTHONPATH:+:${PYTHONPATH}}"
"${PYTHON}" -c 'import liftdyn' 2>/dev/null || {
  echo "figures.sh: ${PYTHON} cannot import the liftdyn module of ${BUILD}/python (build it with -DLIFTDYN_PYTHON=ON for this interpreter, or set PYTHON)" >&2
  exit 2
}
"${PYTHON}" scripts/plot_figures.py "${OUT}" --lift "${LIFT}" --hd-lift "${HD_LIFT}"
"${PYTHON}" scripts/plot_crane.py "${OUT}"
"${PYTHON}" scripts/plot_uncertainty.py "${OUT}" --lift "${LIFT}" --spec "${SPEC}" --seed "${SEED}" \
  --samples 1000000 --sobol-samples 100000 --n-required "${N_REQUIRED}"
"${PYTHON}" scripts/plot_crane_extensions.py "${OUT}"
