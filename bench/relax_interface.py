"""What fix cdsph/relax buys at a band interface (issue 16): the spurious acceleration of the
water at rest in hydrostatic_bands.in, from LAMMPS's own forces.

hydrostatic_bands.in with -var t_end 0 (the set-up only: exact compressible hydrostatic density on
every particle, zero velocity) and -var relax N; after the deck, the forces of the last set-up
(pair sph/fluid-lj and fix gravity) are dumped: at equilibrium f/m = 0, so |f/m| / g of each water
particle is its spurious acceleration in g. Printed: the largest over the rows within 0.2 m of the
interface (y_band 0.6 m) and over the rows away from it, both between 6 dx above the floor and
4 dx_coarse below the surface (the rows of bench/multires_interface.py), for all columns and for
the columns away from the side walls (0.25 < x < 0.75 m), with the fix's own measure (the largest
h_i |sum_j V_j grad W_ij| over its group before and after).

    .venv/bin/python bench/relax_interface.py [--relax 0 300] [--np 1]
    .venv/bin/python bench/relax_interface.py --settled     # the 2 s runs instead (about 15 s)

--settled: the deck's full run (t_end 2 s) instead of its set-up; printed for the same rows (the
inner columns): the largest |f/m|/g at the end, the largest displacement from the t = 0 dump (in
fine spacings) and the largest speed at the end.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from cdsph import io, launch  # noqa: E402

G = 9.81
DX, DXC, Y_BAND, H = 1 / 30, 1 / 15, 0.6, 1.0
LINE = re.compile(r"max h_i \|sum_j V_j grad W_ij\| ([0-9.e+-]+) -> ([0-9.e+-]+), largest step "
                  r"([0-9.e+-]+) spacings, (\d+) neighbour rebuilds")


def setup_forces(work: Path, relax: int, np_: int, extra: dict | None = None):
    extra = extra or {}
    out = work / f"hb{relax}"
    deck = (f"include hydrostatic_bands.in\n"
            f"write_dump water custom {out}.f.dump id type x y fx fy mass "
            f"modify sort id format float %.17g\n")
    r = launch.run(None, launch.BENCH, {"t_end": 0, "relax": relax, "out": out, **extra},
                   np_=np_, stdin=deck, timeout=600, log=work / f"log.{relax}")
    r.check()
    frame = io.read_dump(Path(f"{out}.f.dump"))[-1]
    m = LINE.search(r.output + r.logtext)
    return frame, (m.groups() if m else None)


def settled(work: Path, relax: int, np_: int):
    out = work / f"st{relax}"
    deck = (f"include hydrostatic_bands.in\n"
            f"write_dump water custom {out}.f.dump id type x y fx fy vx vy mass "
            f"modify sort id format float %.17g\n")
    r = launch.run(None, launch.BENCH, {"relax": relax, "out": out, "t_dump": 2.0}, np_=np_,
                   stdin=deck, timeout=900, log=work / f"log.st{relax}")
    r.check()
    f = io.read_dump(Path(f"{out}.f.dump"))[-1]
    first = io.read_dump(Path(f"{out}.dump"))[0]
    order = np.argsort(first["id"])
    k = order[np.searchsorted(first["id"][order], f["id"])]
    x, y = f["x"], f["y"]
    near = (y > 6 * DX) & (y < H - 4 * DXC) & (np.abs(y - Y_BAND) <= 0.2) & (x > 0.25) & (x < 0.75)
    acc = np.hypot(f["fx"], f["fy"]) / f["mass"] / G
    moved = np.hypot(x - first["x"][k], y - first["y"][k]) / DX
    return acc[near].max(), moved[near].max(), np.hypot(f["vx"], f["vy"]).max()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--relax", type=int, nargs="+", default=[0, 300], help="iterations")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks")
    ap.add_argument("--settled", action="store_true", help="the full 2 s runs")
    a = ap.parse_args()
    if a.settled:
        print(f"{'relax':>5s} {'settled |f/m|/g':>16s} {'moved (dx)':>11s} {'max speed':>10s}")
        with tempfile.TemporaryDirectory() as tmp:
            for n in a.relax:
                acc, moved, speed = settled(Path(tmp), n, a.np)
                print(f"{n:5d} {acc:14.3f} g {moved:11.2f} {speed:8.3f} m/s")
        return 0
    print(f"{'relax':>5s} {'near, all x':>12s} {'near, inner x':>14s} {'away, all x':>12s} "
          f"{'away, inner x':>14s}   fix: max h|sum V gradW| before -> after, largest step, "
          f"rebuilds")
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.relax:
            f, fix = setup_forces(Path(tmp), n, a.np)
            acc = np.hypot(f["fx"], f["fy"]) / f["mass"] / G
            x, y = f["x"], f["y"]
            rows = (y > 6 * DX) & (y < H - 4 * DXC)
            near = rows & (np.abs(y - Y_BAND) <= 0.2)
            away = rows & ~near
            inner = (x > 0.25) & (x < 0.75)
            vals = [acc[s].max() for s in (near, near & inner, away, away & inner)]
            tail = "" if fix is None else f"   {fix[0]} -> {fix[1]}, {fix[2]}, {fix[3]}"
            print(f"{n:5d} {vals[0]:10.3f} g {vals[1]:12.3f} g {vals[2]:10.3f} g "
                  f"{vals[3]:12.3f} g{tail}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
