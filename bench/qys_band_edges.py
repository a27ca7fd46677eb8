#!/usr/bin/env python3
"""Band edges of the QYS windows (docs/qys.md, "Band edges"): for each dx_fine, the nearest
neighbour of every particle over the smaller of the two spacings, a few steps after creation,
and (--balanced) the share of the window's matrix in tension and its pressure spread at the end
of the in-situ phase with the strengths off (-var sfac 1 -var excavation none).

    .venv/bin/python bench/qys_band_edges.py [--spacings 0.5 0.4 0.35 0.25] [--balanced]
        [--decks DIR]
    .venv/bin/python bench/qys_band_edges.py --bedding qys_roof_90 [--spacings 0.35 0.25]

--bedding (2026-12-25) prints instead how the fine particles represent the 1 m bedding band
near the measuring point of each named scenario (its thickness and the offset of its centre
line from the deck's nominal one), a few steps after creation.

--decks runs the QYS decks of another checkout, e.g. those of commit 7af9276 (edges on
multiples of dx: `mkdir -p runs/old && git archive 7af9276 lammps-inputs | tar -x -C runs/old`,
then --decks runs/old/lammps-inputs/qys) for the "before" numbers of the docs; this checkout's decks (edges
on multiples of Lw, since 51abc2a) give the "after" ones. A benchmark: asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "bench"))
from cdsph import io  # noqa: E402
import qys_options  # noqa: E402
from qys_options import run  # noqa: E402


def spacing(f):
    return np.where(f["i_phase"] == 0, np.sqrt(f["mass"] / 1000.0), np.sqrt(f["mass"] / 2500.0))


# the measuring point of each side (qys_scene.inc: the middle of the 2 m between cave and tunnel)
POINT = {"roof": (35.0, 40.5), "bottom": (35.0, 29.5), "left": (29.0, 35.0), "right": (41.0, 35.0)}


def bedding(name, spacings, out, r=2.0, band_spacing=5.0, thick=1.0, centre=(35.0, 35.0)):
    """The bedding band as the fine particles represent it near the measuring point of `name`:
    the rock particles within r of the point, their offset from the nominal band's centre line
    (the deck's bands of `thick` every `band_spacing` at the dip through the domain centre),
    the bedding particles' extent across the band plus one spacing (the represented thickness,
    at dips of 0 and 90 deg) and the middle of that extent (the represented centre line's
    offset), per dx_fine."""
    side, dip = name.split("_")[1], float(name.split("_")[2])
    th = np.radians(dip)
    print(f"\n{name}: the bedding band within {r:g} m of the measuring point "
          f"{POINT[side]} (nominal thickness {thick:g} m, centre line offset 0)")
    print("| dx_fine (m) | bedding particles / rock particles | represented thickness (m) | "
          "represented centre offset (m) |")
    print("|---|---|---|---|")
    for d in spacings:
        o = out / f"bed_{name}_{d:g}"
        run(name, o, {"dx_fine": d, "t_balance": 0.0002, "t_end": 0.0001, "t_dump": 0.0001})
        f = io.read_dump(f"{o}.dump")[0]
        near = (np.hypot(f["x"] - POINT[side][0], f["y"] - POINT[side][1]) < r) & (f["i_phase"] == 1)
        bed = near & (f["type"] == 2)
        if not bed.any():
            print(f"| {d:g} | 0 / {near.sum()} | - | - |")
            continue
        off = -(f["x"] - centre[0]) * np.sin(th) + (f["y"] - centre[1]) * np.cos(th)
        off = off[bed] - band_spacing * np.round(off[bed] / band_spacing)
        # thickness: the extent of the centres across the band plus one lattice row, which is
        # the row's width only where the band runs along the lattice (dip 0 or 90 deg)
        thk = f"{np.ptp(off) + d:.3f}" if dip % 90 == 0 else f"- (centres {np.ptp(off):.3f} apart)"
        print(f"| {d:g} | {bed.sum()} / {near.sum()} | {thk} | "
              f"{0.5 * (off.max() + off.min()):+.3f} |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spacings", type=float, nargs="+", default=[0.5, 0.4, 0.35, 0.25])
    ap.add_argument("--balanced", action="store_true", help="also the balanced in-situ state")
    ap.add_argument("--decks", help="the lammps-inputs/qys folder to run (default this checkout's)")
    ap.add_argument("--bedding", nargs="+", metavar="NAME",
                    help="instead: the bedding band near the measuring point of these scenarios")
    a = ap.parse_args()
    out = ROOT / "runs" / "qys_band_edges" / ("other" if a.decks else "this")
    if a.decks:
        qys_options.QYS = Path(a.decks).resolve()
    if a.bedding:
        for name in a.bedding:
            bedding(name, a.spacings, out)
        return
    print("| dx_fine (m) | nearest / smaller spacing, min | particles below 0.75 | "
          "window matrix in tension | window matrix pressure 5-95% (MPa) |")
    print("|---|---|---|---|---|")
    for d in a.spacings:
        base = {"dx_fine": d, "sfac": 1, "excavation": "none"}
        run("qys_roof_0", out / f"nn_{d:g}", {**base, "t_balance": 0.0002, "t_end": 0.0001,
                                               "t_dump": 0.0001})
        f = io.read_dump(out / f"nn_{d:g}.dump")[0]
        s = spacing(f)
        dist, j = cKDTree(np.c_[f["x"], f["y"]]).query(np.c_[f["x"], f["y"]], k=2)
        r = dist[:, 1] / np.minimum(s, s[j[:, 1]])
        tens = spread = "-"
        if a.balanced:
            run("qys_roof_0", out / f"bal_{d:g}", {**base, "t_end": 0.001, "t_dump": 0.001})
            g = io.read_dump(out / f"bal_{d:g}.dump")[0]
            m = (g["i_phase"] == 1) & (g["type"] == 1)
            tens = f"{(g['sigma1'][m] > 0).mean():.1%}"
            lo, hi = np.quantile(g["pressure"][m] / 1e6, [0.05, 0.95])
            spread = f"{lo:.1f} to {hi:.1f}"
        print(f"| {d:g} | {r.min():.2f} | {(r < 0.75).sum()} | {tens} | {spread} |", flush=True)


if __name__ == "__main__":
    main()
