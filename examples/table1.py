"""Paper 1, Table 1 from Python: the seven bundled lifts, their published critical distance and
safety factor beside Eq. (18) as printed and the engine's criteria (det S(a) = 0, max Re = 0).

    PYTHONPATH=build/python /usr/bin/python3 examples/table1.py     (or any venv with liftdyn)
"""

import liftdyn

columns = ["lift", "a0 [m]", "pub a_cr", "Eq.(18)", "det S=0", "max Re=0", "pub n", "n eigen", "stable at a0"]
rows = []
for record in liftdyn.bundled_lift_records():
    p, pub = record.parameters, record.published
    eigen = liftdyn.a_cr_eigen(p)
    rows.append([p.name, f"{p.a0:g}", f"{pub.get('a_cr', float('nan')):.2f}", f"{liftdyn.a_cr_eq18(p):.3f}",
                 f"{liftdyn.a_cr_static(p).a_cr:.3f}", f"{eigen.a_cr:.3f}", f"{pub.get('n', float('nan')):.2f}",
                 f"{liftdyn.safety_factor(p.a0, eigen.a_cr):.3f}", "yes" if liftdyn.stable(p, p.a0) else "no"])
widths = [max(len(str(r[i])) for r in [columns] + rows) for i in range(len(columns))]
for r in [columns] + rows:
    print("  ".join(str(c).rjust(w) for c, w in zip(r, widths)))
