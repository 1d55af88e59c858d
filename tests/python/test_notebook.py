"""examples/design_review.ipynb runs and prints the engine's numbers: executed by nbclient (Debian's
python3-nbclient with python3-ipykernel; skipped when they are not installed) and as a plain script of its
code cells (the same code in one namespace, matplotlib without a display)."""

import contextlib
import io
import json
import os

import pytest

import liftdyn
from liftdyn import crane

NOTEBOOK = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "design_review.ipynb")


def run_with_nbclient():
    nbclient = pytest.importorskip("nbclient")
    nbformat = pytest.importorskip("nbformat")
    pytest.importorskip("ipykernel")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # The kernel starts in examples/ and imports the module under test, wherever the suite found it.
    package_parent = os.path.dirname(os.path.dirname(liftdyn.__file__))
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [package_parent, saved]))
    try:
        nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": os.path.dirname(NOTEBOOK)}}).execute()
    finally:
        if saved is None:
            del os.environ["PYTHONPATH"]
        else:
            os.environ["PYTHONPATH"] = saved
    return "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.outputs
                   if o.get("output_type") == "stream")


def run_as_script():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    with open(NOTEBOOK) as f:
        cells = [c for c in json.load(f)["cells"] if c["cell_type"] == "code"]
    out = io.StringIO()
    namespace = {}
    with contextlib.redirect_stdout(out):
        for cell in cells:
            exec(compile("".join(cell["source"]), NOTEBOOK, "exec"), namespace)
    import matplotlib.pyplot as plt
    plt.close("all")
    return out.getvalue()


@pytest.mark.parametrize("run", [run_with_nbclient, run_as_script], ids=["nbclient", "script"])
def test_the_notebook_prints_the_engine_s_numbers(run, data_dir):
    printed = run()
    p = liftdyn.read_lifts(f"{data_dir}/ship_lifts.csv")["GouPitan2"]
    assert "lifts: 7, warnings: 0" in printed
    for method in ("eq18", "static", "eigen", "time"):
        c = liftdyn.critical(p, method, integrator="exact")
        assert f"a_cr {method} = {c.a_cr:.6g} m (found)" in printed
    assert f"a_cr eigen = {18.0224:.6g} m" in printed  # docs/python.md's number
    assert "verdict at a0: stable" in printed
    s = liftdyn.stability(p, p.a0)
    assert f"verdict at a0: {s.verdict}, n = {p.a0 / liftdyn.a_cr_eigen(p).a_cr:.4g}" in printed
    wn, zeta, _ = s.damp()
    assert f"lowest mode: wn = {wn[0]:.4g} rad/s, zeta = {zeta[0]:.3g}" in printed
    for c in liftdyn.root_locus(p, 10, 40, 61).crossings:
        assert f"crossing at a = {c.a:.6g} m" in printed
    u = liftdyn.uncertainty(p, f"{data_dir}/uncertainty_example.csv", samples=2000, seed=1, n_required=1.9)
    assert f"P(n < 1.9) = {u.p_below_required['value']:.4g}" in printed
    assert 0 < u.p_below_required["value"] < 1
    assert f"mean a_cr = {u.mean_a_cr['value']:.6g} m" in printed
    m = crane.plan("brake", "optimal", L=7.0, V=1.05, T=5.3)
    assert f"optimal brake: cost = {m.summary().cost:.6g}, psi_max = {m.summary().psi_max:.6g} rad" in printed
    assert f"time-optimal T_min = {crane.time_optimal(7.0, 1.05, 0.3).T_min:.6g} s" in printed
    e = liftdyn.sensitivity(p).elasticities()
    top = max(e, key=lambda k: abs(e[k]))
    assert f"largest elasticity: {top} {e[top]:.4g}" in printed
