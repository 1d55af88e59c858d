#!/usr/bin/env python3
"""Writes data/ship_lifts.csv: the seven lifts of paper 1 (Cheng, Shi et al. 2018), Table 1.

Paper 1 publishes a full parameter set for the second step of GouPitan only (Sec. 3.1); for the
other six it publishes a0, a_cr, a', a'' and n (Table 1). Every other cell is derived here from a
published value by a stated equation, or assumed (and data/README.md says why). Standard library
only; run `python3 data/derive_ship_lifts.py > data/ship_lifts.csv`.
"""
import math

G = 9.80665      # standard gravity [m/s^2]
RHO = 1000.0     # fresh water [kg/m^3]
ZETA = 0.02      # modal damping ratio of the damping defaults [-]
E_ROPE = 4.91e10 # rope modulus of Eq. (32), paper 1 Sec. 3.4 [Pa]
N_ROPES = 48     # number of chamber ropes of Eq. (32), paper 1 Sec. 3.4 [-]

# Paper 1, Table 1: a0, a_cr, a', a'', n.
TABLE1 = [
    ("GouPitan2", 36.2, 18.73, 18.09, 17.83, 1.93),
    ("GaoBazhou", 26.0, 5.77, 5.57, 5.49, 4.51),
    ("PengShui", 36.0, 13.41, 12.95, 12.76, 2.68),
    ("ShuiKou", 75.0, 31.02, 29.96, 29.52, 2.42),
    ("TingZikou", 60.05, 37.43, 36.15, 35.63, 1.60),
    ("GeHeyan1", 23.6, 5.36, 5.18, 5.08, 4.4),
    ("GeHeyan2", 24.0, 5.40, 5.22, 5.14, 3.2),
]

# Paper 1, Sec. 3.1: the published parameters of the second step of GouPitan.
GOUPITAN = dict(L=71.0, h=2.5, m1=1.075e6, m2=1.075e6, J1=1.05e7, J2=1.05e7, J3=9.2e8, Js=5.97e8,
                Cs=4.77e9, K=3.0e7, C=1.5e9, t1=2.0, t2=4.0, H=113.0)


def hoist_radius_from_eq23(a_prime, a_dprime, K, C, t1):
    """Eq. (23) with Eq. (29): a'/a'' = 1/sqrt(1 - K R^2 / ((1 + t1) C)), solved for R."""
    return math.sqrt((1.0 - (a_dprime / a_prime) ** 2) * (1.0 + t1) * C / K)


def damping(p):
    """gamma = 2 zeta sqrt(k m) of the three motions the gammas act on, at a = a0."""
    k_phi = p["K"] * p["R"] ** 2 * (1.0 + p["t2"]) + (1.0 + p["t1"]) * p["C"]
    gamma1 = 2.0 * ZETA * math.sqrt(k_phi * (p["J1"] + p["J2"]))
    k_pitch = 0.5 * p["K"] * p["a0"] ** 2
    gamma2 = 2.0 * ZETA * math.sqrt(k_pitch * (p["J3"] + 2.0 * p["Js"]))
    gamma3 = 2.0 * ZETA * math.sqrt(2.0 * p["K"] * p["m1"])
    return gamma1, gamma2, gamma3


def rope_diameter_from_eq32(K, H):
    """Eq. (32) K = E pi (d/2)^2 N / H solved for d."""
    return math.sqrt(4.0 * K * H / (E_ROPE * math.pi * N_ROPES))


def rows():
    for name, a0, a_cr, a_prime, a_dprime, n in TABLE1:
        p = dict(GOUPITAN)
        p.update(name=name, a0=a0, B="", H="", d="", N="", E="")
        if name == "GouPitan2":
            p["H"] = GOUPITAN["H"]
            p["B"] = 12.0 * p["Cs"] / (RHO * G * p["L"] ** 3)  # Eq. (9) corrected: Cs = rho g B L^3 / 12
            source = "paper 1 Sec. 3.1 (R from Eq. 23 and a'; B from Eq. 9; gammas assumed)"
        elif name == "ShuiKou":
            p.update(L=124.0, h=2.5, B=12.0, H=59.0)  # public: chamber 124 m x 12 m x 2.5 m, lift 59 m
            p["Cs"] = RHO * G * p["B"] * p["L"] ** 3 / 12.0  # Eq. (9) corrected
            p["Js"] = RHO * p["B"] * p["h"] * p["L"] ** 3 / 24.0  # Eq. (8)
            p["J3"] = GOUPITAN["J3"] * (p["L"] / GOUPITAN["L"]) ** 2  # pitch inertia ~ L^2 at equal mass
            p["K"] = 2.0 * p["Cs"] / a_dprime ** 2  # Eq. (29) with the published a''
            source = "paper 1 Table 1 + public chamber size; K from Eq. 29, R from Eq. 23; rest GouPitan2"
        else:
            p["K"] = 2.0 * p["Cs"] / a_dprime ** 2  # Eq. (29) with the published a''
            source = "paper 1 Table 1; K from Eq. 29, R from Eq. 23; rest assumed = GouPitan2"
        p["R"] = hoist_radius_from_eq23(a_prime, a_dprime, p["K"], p["C"], p["t1"])
        if p["H"] != "":
            p["d"] = rope_diameter_from_eq32(p["K"], p["H"])
            p["N"], p["E"] = N_ROPES, E_ROPE
        p["gamma1"], p["gamma2"], p["gamma3"] = damping(p)
        p.update(pub_a0=a0, pub_a_cr=a_cr, pub_a_prime=a_prime, pub_a_dprime=a_dprime, pub_n=n, source=source)
        yield p


COLUMNS = ["name", "a0", "L", "h", "m1", "m2", "J1", "J2", "J3", "Js", "Cs", "K", "C", "R", "t1", "t2",
           "gamma1", "gamma2", "gamma3", "H", "B", "d", "N", "E", "pub_a0", "pub_a_cr", "pub_a_prime",
           "pub_a_dprime", "pub_n", "source"]


def cell(value):
    if isinstance(value, str):
        return '"' + value + '"' if "," in value else value
    return repr(float(value)) if not float(value).is_integer() or abs(value) >= 1e6 else str(int(value))


if __name__ == "__main__":
    print("# The seven lifts of paper 1 (Cheng, Shi et al. 2018), Table 1. SI units.")
    print("# Written by data/derive_ship_lifts.py; data/README.md gives the provenance of every cell.")
    print(",".join(COLUMNS))
    for p in rows():
        print(",".join(cell(p[c]) for c in COLUMNS))
