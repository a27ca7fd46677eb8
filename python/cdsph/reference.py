"""Published and analytic references for the water benchmarks, and Kirsch's opening."""

from __future__ import annotations

import numpy as np

from . import physics

G = 9.81

# Surge front of an a x 2a column, Z = x/a against T = t sqrt(2 g / a).
# Koshizuka & Oka (1996), Nucl. Sci. Eng. 123, 421-434 (a = 0.146 m, the geometry of
# lammps-inputs/benchmarks/dam_break.in), and Martin & Moyce (1952), Phil. Trans. R. Soc. A 244,
# 312-324, Fig. 3, n^2 = 2, a = 2.25 in; as digitised in PySPH (pysph/examples/db_exp_data.py).
KOSHIZUKA_OKA_1996 = np.array(
    [[0.0, 1.000], [0.381, 1.111], [0.769, 1.252], [1.153, 1.505], [1.537, 1.892],
     [1.935, 2.241], [2.323, 2.615], [2.719, 3.003], [3.096, 3.624]])
MARTIN_MOYCE_1952 = np.array(
    [[0.832, 1.217], [1.219, 1.474], [1.997, 2.292], [2.547, 2.995], [3.345, 4.134],
     [4.034, 4.944]])


def ritter_front_speed(h0: float, g: float = G) -> float:
    """Shallow-water (Ritter) front speed 2 sqrt(g h0): an upper bound for the surge."""
    return 2.0 * np.sqrt(g * h0)


def hydrostatic_pressure(depth, rho0: float, c0: float, g: float = G):
    """Exact hydrostatic pressure of a Tait fluid at depth d below the free surface:
    dP/dd = rho g, rho = rho0 (1 + P/B)^(1/7)  =>  P = B ((1 + 6 k d / 7)^(7/6) - 1), k = rho0 g / B.
    Equals g times the mass above per unit area; rho0 g d to 0.3% for c0 = 40 m/s, H = 1 m."""
    B = physics.tait_B(rho0, c0)
    k = rho0 * g / B
    d = np.clip(np.asarray(depth, dtype=float), 0.0, None)
    return B * ((1.0 + 6.0 * k * d / 7.0) ** (7.0 / 6.0) - 1.0)


def kirsch_xy(x, y, centre=35.0, a=5.0, sv=10e6, sh=5e6):
    """Kirsch's sigma_xx and sigma_yy (compression positive) at (x, y): far field sh horizontal,
    sv vertical, a circular opening of radius a."""
    r = np.hypot(x - centre, y - centre)
    th = np.arctan2(y - centre, x - centre)
    q2, q4 = (a / r) ** 2, (a / r) ** 4
    m, d = 0.5 * (sh + sv), 0.5 * (sh - sv)
    srr = m * (1 - q2) + d * (1 - 4 * q2 + 3 * q4) * np.cos(2 * th)
    stt = m * (1 + q2) - d * (1 + 3 * q4) * np.cos(2 * th)
    srt = -d * (1 + 2 * q2 - 3 * q4) * np.sin(2 * th)
    c, s = np.cos(th), np.sin(th)
    return (srr * c * c + stt * s * s - 2 * srt * s * c,
            srr * s * s + stt * c * c + 2 * srt * s * c)
