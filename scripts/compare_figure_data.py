#!/usr/bin/python3
"""Compares the data behind the figures (docs/figures/data) with a fresh run of scripts/figures.sh.

Usage: /usr/bin/python3 scripts/compare_figure_data.py COMMITTED_DIR GENERATED_DIR

Both directories must hold the same files. CSV files are compared by column name on the columns the
figures use (COLUMNS below; other columns may come and go), JSON files on the keys the figures use. Two
numbers agree when |x - y| <= RTOL * max(|x|, |y|) + ATOL * (largest |value| of the column): 1e-7
relative is three digits looser than the ten significant digits the program writes, so a change of
number format passes and a change of a result in the seventh digit fails; the absolute term lets values
at rounding level (a residual sway of 1e-17 rad beside a peak of 1e-2 rad) differ. Empty cells (values
that do not exist) must be empty in both; text cells must be equal. Exit 0 when everything agrees, 1
with one line per difference otherwise.
"""
import csv
import fnmatch
import json
import math
import sys
from pathlib import Path

RTOL = 1e-7
ATOL = 1e-10

COLUMNS = {
    "fig3_coefficients.csv": ["a", "b12", "b13", "b14"],
    "fig3_coefficient_minima.csv": ["i", "min", "argmin"],
    "fig4_eta_t2.csv": ["t2", "a_cr_eq18", "a_prime_eq23", "eta_eq24", "eta_static"],
    "fig5_xi_C_t1_*.csv": ["C", "xi_eq30", "xi_static"],
    "fig6_a_H_d_*.csv": ["H", "a_cr_eq18", "a_cr_static"],
    "fig6_a_d_H_*.csv": ["d", "a_cr_eq18", "a_cr_static"],
    "fig7a_a_C_R_*.csv": ["C", "a_cr_eq18", "a_cr_static", "a_dprime_eq29"],
    "fig7b_a_K_R_*.csv": ["K", "a_cr_eq18", "a_cr_static", "a_dprime_eq29"],
    "fig8_9_distances.csv": ["figure", "case", "a"],
    "fig[89]_*.csv": ["t", "alpha", "theta"],
    "root_locus.csv": ["a", "branch", "re", "im", "crosses"],
    "crane_fig[34]_*.csv": ["t", "psi", "psi_dot", "v", "u"],
    "crane_robustness.csv": ["length_error", "adaptive", "digital", "optimal", "zv", "zvd", "ei"],
    "sensitivity_goupitan2.csv": ["parameter", "elasticity_static", "elasticity_eq18", "d_sigma"],
    "uncertainty_goupitan2.csv": ["statistic", "value", "ci95_lower", "ci95_upper", "count", "status"],
    "uncertainty_histogram_goupitan2.csv": ["bin_lower", "bin_upper", "count"],
    "sobol_goupitan2.csv": ["parameter", "S1", "S1_ci95_lower", "ST", "ST_ci95_upper"],
}
# Key paths and, where the values themselves do not give it, the scale of the absolute term: the
# eigenvalue at a crossing of Re = 0 has a real part at rounding level, judged against 1 1/s.
JSON_KEYS = {
    "fig6_optimum.json": [("H", None), ("d", None), ("a_min", None), ("exact.H", None), ("exact.d", None),
                          ("exact.a_min", None)],
    "root_locus.json": [("crossings.*.a", None), ("crossings.*.branch", None), ("crossings.*.re", 1.0), ("crossings.*.im", 1.0)],
}


def spec(name, table):
    for pattern, value in table.items():
        if fnmatch.fnmatch(name, pattern):
            return value
    return None


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def agree(x, y, scale):
    return abs(x - y) <= RTOL * max(abs(x), abs(y)) + ATOL * scale


def compare_values(where, old, new, scale, problems):
    if old == new:
        return
    x, y = number(old), number(new)
    if x is None or y is None or not agree(x, y, scale):
        problems.append(f"{where}: committed {old!r}, generated {new!r}")


def compare_csv(name, old_path, new_path, problems):
    columns = spec(name, COLUMNS)
    if columns is None:
        problems.append(f"{name}: no columns listed for it in compare_figure_data.py")
        return
    with open(old_path, newline="") as f:
        old = list(csv.DictReader(f))
    with open(new_path, newline="") as f:
        new = list(csv.DictReader(f))
    if len(old) != len(new):
        problems.append(f"{name}: committed {len(old)} rows, generated {len(new)}")
        return
    for column in columns:
        for rows, label in ((old, "committed"), (new, "generated")):
            if rows and column not in rows[0]:
                problems.append(f"{name}: the {label} file has no column '{column}'")
                return
        magnitudes = [abs(v) for r in old + new if (v := number(r[column])) is not None]
        scale = max(magnitudes, default=0.0)
        for k, (a, b) in enumerate(zip(old, new)):
            compare_values(f"{name}: row {k + 1}, column {column}", a[column], b[column], scale, problems)


def values_at(document, path):
    """The values at a dotted key path; '*' runs over the items of a list."""
    items = [document]
    for part in path.split("."):
        items = [x for item in items for x in (item if part == "*" else [item.get(part)])]
    flat = []
    for item in items:
        flat.extend(item if isinstance(item, list) else [item])
    return flat


def compare_json(name, old_path, new_path, problems):
    keys = spec(name, JSON_KEYS)
    if keys is None:
        problems.append(f"{name}: no keys listed for it in compare_figure_data.py")
        return
    old, new = json.loads(old_path.read_text()), json.loads(new_path.read_text())
    for key, key_scale in keys:
        a, b = values_at(old, key), values_at(new, key)
        if len(a) != len(b):
            problems.append(f"{name}: {key}: committed {len(a)} values, generated {len(b)}")
            continue
        scale = key_scale or max((abs(v) for v in a + b if isinstance(v, (int, float))), default=0.0)
        for x, y in zip(a, b):
            compare_values(f"{name}: {key}", json.dumps(x), json.dumps(y), scale, problems)


def main():
    committed, generated = Path(sys.argv[1]), Path(sys.argv[2])
    old_files = {p.name for p in committed.iterdir() if p.is_file()}
    new_files = {p.name for p in generated.iterdir() if p.is_file()}
    problems = [f"{n}: committed but not generated" for n in sorted(old_files - new_files)]
    problems += [f"{n}: generated but not committed" for n in sorted(new_files - old_files)]
    for name in sorted(old_files & new_files):
        compare = compare_json if name.endswith(".json") else compare_csv
        compare(name, committed / name, generated / name, problems)
    for p in problems:
        print(p)
    checked = len(old_files & new_files)
    print(f"compare_figure_data: {checked} files, {len(problems)} differences "
          f"(rtol {RTOL:g}, atol {ATOL:g} x column scale)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
