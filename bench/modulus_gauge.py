#!/usr/bin/env python3
"""Where the UCS sample's apparent modulus depends on the spacing (issue 15's "modulus within 2%
at dx 4, 2, 1 mm", missed at 4 mm): the platens' strain against a gauge inside the sample.

Elastic runs of ucs_homogeneous.in (strengths 1e12 Pa: nothing cracks) to 1.2 ms, a dump every
0.3 ms. Between the frames at 0.6 and 1.2 ms (axial stress about 10 to 25 MPa) three moduli:
  E_app    the platens' stress over the platens' strain (top platen displacement / H, the decks'
           strain column): what the UCS table's modulus measures
  E_gauge  the same stress over the strain between the particle rows at H/4 and 3H/4 (mean y)
  edge     the mean axial stress (sigma2) of the two outer columns over that of all columns,
           in the middle half of the height: whether the free sides carry their share
E/(1 - nu^2) is the plane-strain modulus of the input. Secants between two frames of a dynamic
test (0.5 m/s loading), so a few tenths of a percent of wave noise.

    .venv/bin/python bench/modulus_gauge.py [--dx 0.004 0.002 0.001] [--keep DIR]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

H = 0.1524
DECK = launch.BENCH / "ucs_homogeneous.in"
E, NU = 6.0e9, 0.28          # ucs_scene.inc's defaults (ucs_homogeneous.in does not override them)


def moduli(work: Path, dx: float):
    vars_ = {"dx": dx, "c": 1e12, "sigt": 1e12, "t_end": 1.2e-3, "t_dump": 3.0e-4,
             "dt_out": 1e-5}
    tab = launch.run_deck(DECK, work, vars_)
    frames = io.read_dump(work / "run.dump")
    f0 = frames[0]
    o0 = np.argsort(f0["id"])
    x0, y0 = f0["x"][o0], f0["y"][o0]
    sample, top = (y0 > 0) & (y0 < H), y0 > H
    lo = sample & (np.abs(y0 - 0.25 * H) < 0.5 * dx)
    hi = sample & (np.abs(y0 - 0.75 * H) < 0.5 * dx)
    mid = sample & (np.abs(y0 - 0.5 * H) < 0.25 * H)
    gauge0 = y0[hi].mean() - y0[lo].mean()
    cols = np.unique(np.round(x0[mid] / dx, 3))
    pts = []
    for f in (frames[2], frames[4]):
        o = np.argsort(f["id"])
        y = f["y"][o]
        e_platen = -(y[top] - y0[top]).mean() / H
        e_gauge = -((y[hi].mean() - y[lo].mean()) - gauge0) / gauge0
        stress = np.interp(e_platen, tab["strain"], tab["stress"])
        s2 = f["sigma2"][o]
        prof = np.array([s2[mid & (np.abs(x0 / dx - c) < 1e-3)].mean() for c in cols])
        pts.append((e_platen, e_gauge, stress, prof))
    (p1, g1, s1, _), (p2, g2, s2_, prof) = pts
    return (s2_ - s1) / (p2 - p1), (s2_ - s1) / (g2 - g1), prof[[0, -1]].mean() / prof.mean(), len(cols)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, nargs="+", default=[0.004, 0.002, 0.001])
    ap.add_argument("--keep", help="folder for the runs (default: a temporary one)")
    a = ap.parse_args()
    base = Path(a.keep) if a.keep else Path(tempfile.mkdtemp(prefix="modulus_gauge_"))
    print(f"E/(1-nu^2) = {physics.plane_strain_modulus(E, NU) / 1e9:.4f} GPa")
    print("dx (m)   columns  E_app (GPa)  E_gauge (GPa)  E_app/E_gauge  edge columns' stress / mean")
    for dx in a.dx:
        app, gauge, edge, ncol = moduli(base / f"dx{dx:g}", dx)
        print(f"{dx:<8g} {ncol:7d}  {app / 1e9:11.4f}  {gauge / 1e9:13.4f}  {app / gauge:13.4f}  {edge:.3f}")


if __name__ == "__main__":
    main()
