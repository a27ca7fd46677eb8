#!/usr/bin/env python3
"""Water speed: sph/fluid-lj against stock sph/taitwater on the dam break, same particles.

    .venv/bin/python bench/water_speed.py [--water 40000] [--steps 300] [--ranks 1 2]

Runs dam_break.in and dam_break_stock.in at the dx that gives about --water water particles
(walls come on top), for --steps steps from rest, on each rank count, and prints particle-steps
per second (atoms x steps / LAMMPS loop time, best of --repeat interleaved runs) and the ratio
ours/stock. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io  # noqa: E402

DECKS = ROOT / "lammps-inputs" / "benchmarks"


def run(deck, np_, vars_, work):
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    log = work / f"log.{deck}.{np_}"
    cmd = [str(ROOT / "build" / "lmp"), "-in", deck, "-log", str(log), "-screen", "none"]
    for k, v in vars_.items():
        cmd += ["-var", k, str(v)]
    if np_ > 1:
        cmd = [shutil.which("mpirun"), "--oversubscribe", "-np", str(np_)] + cmd
    subprocess.run(cmd, cwd=DECKS, env=env, check=True)
    return io.read_log(log)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--water", type=int, default=40000)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each, interleaved; the fastest counts (the machine is shared)")
    args = ap.parse_args()
    a = 0.146
    dx = a / math.sqrt(args.water / 2)
    c0 = 10 * math.sqrt(2 * 9.81 * 2 * a)
    dt = 0.125 * 2.0 * dx / c0    # the decks: Courant number 0.125 on h = 2 dx
    t_end = args.steps * dt
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        print(f"dam break, dx = {dx:.6g} m, {args.steps} steps")
        print(f"{'ranks':>5} {'atoms':>7} {'ours (p-steps/s)':>17} {'stock (p-steps/s)':>18} {'ours/stock':>10}")
        for n in args.ranks:
            rates = {"ours": (0.0, 0), "stock": (0.0, 0)}
            for _ in range(args.repeat):
                for name, deck in [("ours", "dam_break.in"), ("stock", "dam_break_stock.in")]:
                    lg = run(deck, n, {"dx": dx, "t_end": t_end, "out": work / name}, work)
                    r = lg.particle_steps_per_second()
                    if r > rates[name][0]:
                        rates[name] = (r, lg.atoms[-1])
            print(f"{n:>5} {rates['ours'][1]:>7} {rates['ours'][0]:>17.4g} {rates['stock'][0]:>18.4g} "
                  f"{rates['ours'][0] / rates['stock'][0]:>10.3f}")


if __name__ == "__main__":
    main()
