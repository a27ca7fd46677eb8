"""Why a water column across two resolution bands is not hydrostatic at the interface (issue 16).

A one-particle-per-row experiment outside LAMMPS: a column periodic in x, spacing dx below
y_band and 2 dx above, exact compressible hydrostatic density on every particle, and the
momentum sum of pair sph/fluid-lj at rest (Wendland C2, h = 2 dx per band,
-sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W_ij with the mixing rule named). In equilibrium it
equals +g upward; the printed error is max |a_y - g| / g over the rows near the interface and
over the rows away from it (there: the discretisation error of the start itself).

Rules: `mean` (h_ij = (h_i + h_j)/2, what `pair_modify mix arithmetic` gives), `max`
(h_ij = max) and `kavg` (the mean of the two kernels' gradients). Starts: the two lattices as
built, and the same after moving the particles of the interface rows to zero sum_j V_j grad W_ij
(particle relaxation, 300 steps of x -= 0.1 h^2 sum_j V_j grad W_ij, the outer rows held).

    .venv/bin/python bench/multires_interface.py        # about 20 s
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from cdsph import physics  # noqa: E402

RHO0, C0, G = 1000.0, 40.0, 9.81
B = C0 ** 2 * RHO0 / 7
K = RHO0 * G / B


def dwendland(r, h):
    """dW/dr of the 2D Wendland C2 kernel (support 2h; cdsph.physics, as the pair styles)."""
    return physics.kernel_derivative("wendland", r, h, 2)


def column(dx, y_band, height, width):
    rows = [(x, y, dx) for y in np.arange(dx / 2, y_band, dx) for x in np.arange(dx / 2, width, dx)]
    c = 2 * dx
    rows += [(x, y, c) for y in np.arange(y_band + c / 2, height, c)
             for x in np.arange(c / 2, width, c)]
    return np.array(rows).T


def pair_gradients(x, y, h, width, rule):
    ddx = x[:, None] - x[None, :]
    ddx -= width * np.round(ddx / width)
    ddy = y[:, None] - y[None, :]
    r = np.hypot(ddx, ddy)
    np.fill_diagonal(r, 1.0e30)    # a particle is not its own neighbour (W = 0 beyond 2h)
    hi, hj = np.broadcast_arrays(h[:, None], h[None, :])
    if rule == "mean":
        dw = dwendland(r, 0.5 * (hi + hj))
    elif rule == "max":
        dw = dwendland(r, np.maximum(hi, hj))
    else:
        dw = 0.5 * (dwendland(r, hi) + dwendland(r, hj))
    return dw * ddx / r, dw * ddy / r


def relax(x, y, s, h, width, height, steps=300):
    held = (y < 4 * s.min()) | (y > height - 4 * s.max())
    vol = s * s
    for _ in range(steps):
        gx, gy = pair_gradients(x, y, h, width, "mean")
        x = np.where(held, x, x - 0.1 * h ** 2 * (vol[None, :] * gx).sum(1)) % width
        y = np.where(held, y, y - 0.1 * h ** 2 * (vol[None, :] * gy).sum(1))
    return x, y


def error(x, y, s, h, width, height, y_band, rule):
    rho = RHO0 * (1 + 6 * K * (height - y) / 7) ** (1 / 6)
    p = B * ((rho / RHO0) ** 7 - 1)
    m = RHO0 * s * s
    _, gy = pair_gradients(x, y, h, width, rule)
    f = m[None, :] * (p[:, None] / rho[:, None] ** 2 + p[None, :] / rho[None, :] ** 2)
    err = np.abs(-(f * gy).sum(1) - G) / G
    inner = (y > 3 * 2 * s.min()) & (y < height - 4 * s.max())
    near = inner & (np.abs(y - y_band) <= 0.2)
    return err[near].max(), err[inner & ~near].max()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=1 / 30, help="fine spacing (m)")
    ap.add_argument("--y-band", type=float, default=0.6, help="interface height (m)")
    a = ap.parse_args()
    height = width = 1.0
    x, y, s = column(a.dx, a.y_band, height, width)
    h = 2.0 * s
    xr, yr = relax(x, y, s, h, width, height)
    print(f"{len(x)} particles, dx {a.dx:.4g} m below {a.y_band} m, {2 * a.dx:.4g} m above; "
          f"relaxation moved particles by up to {np.max(np.hypot(xr - x, yr - y) / s):.2f} spacings")
    print(f"{'start':10s} {'rule':5s} {'near the interface':>20s} {'away from it':>14s}")
    for name, (px, py) in (("lattice", (x, y)), ("relaxed", (xr, yr))):
        for rule in ("mean", "max", "kavg"):
            near, away = error(px, py, s, h, width, height, a.y_band, rule)
            print(f"{name:10s} {rule:5s} {near:18.3f} g {away:12.4f} g")


if __name__ == "__main__":
    main()
