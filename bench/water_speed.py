#!/usr/bin/env python3
"""Water speed: sph/fluid-lj against stock sph/taitwater on the dam break, same particles.

    .venv/bin/python bench/water_speed.py [--water 40000] [--steps 300] [--ranks 1 2]
    .venv/bin/python bench/water_speed.py --water 4000 12600 40000     # cost growth, memory

Runs dam_break.in and dam_break_stock.in at the dx that gives about --water water particles
(walls come on top), for --steps steps from rest, on each rank count, and prints particle-steps
per second (atoms x steps / LAMMPS loop time, best of --repeat interleaved runs) and the ratio
ours/stock. With several --water counts it also prints, per method and rank count, the slope of
log(cost per step) against log(N) (1 = linear), the memory per particle (slope of LAMMPS's
per-rank memory report x ranks against N; the intercept is the fixed part) and the 2-rank
speed-up at each size. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402

_MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes")


def run(deck, np_, vars_, work):
    log = work / f"log.{deck}.{np_}"
    launch.run(deck, launch.BENCH, vars_, log=log, np_=np_, lmp=str(ROOT / "build" / "lmp")).check()
    mem = [float(m) for m in _MEM.findall(log.read_text())]
    return io.read_log(log), (mem[-1] * 2 ** 20 * np_ if mem else float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--water", type=int, nargs="+", default=[40000])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each, interleaved; the fastest counts (the machine is shared)")
    args = ap.parse_args()
    a = 0.146
    c0 = 10 * math.sqrt(2 * 9.81 * 2 * a)
    res = {}
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for nw in args.water:
            dx = a / math.sqrt(nw / 2)
            dt = 0.125 * 2.0 * dx / c0    # the decks: Courant number 0.125 on h = 2 dx
            t_end = args.steps * dt
            print(f"dam break, {nw} water particles, dx = {dx:.6g} m, {args.steps} steps")
            print(f"{'ranks':>5} {'atoms':>7} {'ours (p-steps/s)':>17} {'stock (p-steps/s)':>18} "
                  f"{'ours/stock':>10}", flush=True)
            for n in args.ranks:
                rates = {"ours": (0.0, 0, 0.0, 0), "stock": (0.0, 0, 0.0, 0)}
                for _ in range(args.repeat):
                    for name, deck in [("ours", "dam_break.in"), ("stock", "dam_break_stock.in")]:
                        lg, mem = run(deck, n, {"dx": dx, "t_end": t_end, "out": work / name}, work)
                        r = lg.particle_steps_per_second()
                        if r > rates[name][0]:
                            rates[name] = (r, lg.atoms[-1], mem, lg.steps[-1])
                for name in rates:
                    res[nw, n, name] = rates[name]
                print(f"{n:>5} {rates['ours'][1]:>7} {rates['ours'][0]:>17.4g} "
                      f"{rates['stock'][0]:>18.4g} {rates['ours'][0] / rates['stock'][0]:>10.3f}",
                      flush=True)
    if len(args.water) < 2:
        return
    import numpy as np

    for n in args.ranks:
        for name in ("ours", "stock"):
            pts = sorted((res[w, n, name][1], res[w, n, name][1] / res[w, n, name][0])
                         for w in args.water)        # (atoms, seconds per step)
            slope = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)[0]
            mem = np.polyfit([res[w, n, name][1] for w in args.water],
                             [res[w, n, name][2] for w in args.water], 1)
            print(f"{name:5s} {n} rank(s): cost per step ~ N^{slope:.3f} over N = "
                  f"{pts[0][0]}..{pts[-1][0]} ({pts[-1][0] / pts[0][0]:.1f}x); memory "
                  f"{mem[0]:.0f} bytes per particle + {mem[1] / 2 ** 20:.1f} MiB fixed")
    if 1 in args.ranks and 2 in args.ranks:
        for w in args.water:
            print(f"{w} water: 2 ranks / 1 rank: ours "
                  f"{res[w, 2, 'ours'][0] / res[w, 1, 'ours'][0]:.2f}, stock "
                  f"{res[w, 2, 'stock'][0] / res[w, 1, 'stock'][0]:.2f}")

if __name__ == "__main__":
    main()
