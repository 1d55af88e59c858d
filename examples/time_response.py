"""The pitch response of GouPitan2 just below and just above the critical distance a_cr of the
eigenvalue criterion (paper 1, Sec. 4: alpha0 = 0.24 deg, theta0 = 0.2 deg, 500 s), drawn with
matplotlib to a PNG: below a_cr the pitch angle alpha grows, above it decays.

    /usr/bin/python3 examples/time_response.py OUTPUT.png
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import liftdyn  # noqa: E402

output = sys.argv[1] if len(sys.argv) > 1 else "time_response.png"
p = liftdyn.bundled_lifts()["GouPitan2"]
a_cr = liftdyn.a_cr_eigen(p).a_cr
alpha = liftdyn.DOFS.index("alpha")
fig, ax = plt.subplots(figsize=(8, 4))
for a in (0.9995 * a_cr, 1.0005 * a_cr):  # 9 mm either side of a_cr
    r = liftdyn.simulate(p, a, t_end=500.0, dt=0.5, integrator="exact")
    assert r.status == "success", r.message
    ax.plot(r.t, np.degrees(r.q[:, alpha]), lw=0.8,
            label=f"a = {a:.4f} m ({'stable' if liftdyn.stable(p, a) else 'unstable'})")
ax.set_xlabel("t [s]")
ax.set_ylabel("alpha [deg]")
ax.set_title(f"GouPitan2, a_cr = {a_cr:.4f} m (max Re(lambda) = 0)")
ax.legend()
fig.tight_layout()
fig.savefig(output, dpi=100)
print(f"wrote {output}")
