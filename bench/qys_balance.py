#!/usr/bin/env python3
"""Ranks and load balance of a multi-resolution QYS run (issue 16, "beyond two cores"): one rank,
two ranks on LAMMPS' regular processor grid, and two ranks with `-var loadbalance shift`
(qys_scene.inc: `balance 1.05 shift xy 20 1.05` before the first run), interleaved, in one call.

    .venv/bin/python bench/qys_balance.py [--deck qys_left_0] [--dx 0.8] [--dx-fine 0.2]
                                          [--steps 200] [--repeat 2]

Each run does --steps steps of the in-situ phase and --steps of the excavation; prints LAMMPS'
imbalance factor before and after the balance (max particles per rank over the mean), the loop
time of each phase and, per configuration, the median speed-up over one rank (loop time of one
rank / loop time) over --repeat interleaved rounds. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

CP = physics.p_wave_speed(12.0e9, 0.25, 2500.0)    # qys_scene.inc's matrix
_IMB = re.compile(r"initial/final imbalance factor\s*=\s*(\S+)\s+(\S+)")

CONFIGS = (("1 rank", 1, "none"), ("2 ranks, grid", 2, "none"), ("2 ranks, shift", 2, "shift"))


def run(work: Path, name: str, a, np_: int, lb: str):
    dt = 0.25 * 1.2 * a.dx_fine / CP          # the finest band's time step
    log = work / f"log.{name}"
    launch.run(f"{a.deck}.in", launch.QYS,
               {"dx": a.dx, "dx_fine": a.dx_fine, "loadbalance": lb,
                "t_balance": (a.steps + 0.5) * dt, "t_end": a.steps * dt, "out": work / name,
                "t_dump": 4 * a.steps * dt}, log=log, np_=np_).check()
    lg = io.read_log(log)
    imb = _IMB.search(log.read_text())
    return lg.loop_times[0], lg.loop_times[-1], (imb.groups() if imb else None), lg.atoms[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--deck", default="qys_left_0")
    ap.add_argument("--dx", type=float, default=0.8)
    ap.add_argument("--dx-fine", type=float, default=0.2)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args()
    times = {c[0]: [] for c in CONFIGS}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeat):
            for name, np_, lb in CONFIGS:
                t = run(Path(tmp), f"{r}_{np_}_{lb}", a, np_, lb)
                times[name].append(t)
                imb = f"imbalance {t[2][0]} -> {t[2][1]}" if t[2] else ""
                print(f"round {r + 1} {name:15s} {t[3]} particles  in-situ {t[0]:7.2f} s  "
                      f"excavation {t[1]:7.2f} s  {imb}", flush=True)
    one = times["1 rank"]
    for name, _, _ in CONFIGS[1:]:
        for k, phase in ((0, "in-situ"), (1, "excavation")):
            s = [o[k] / t[k] for o, t in zip(one, times[name])]
            print(f"{a.deck} dx {a.dx:g} / {a.dx_fine:g} m, {name:15s} {phase:10s} speed-up "
                  f"{statistics.median(s):.2f} (range {min(s):.2f}-{max(s):.2f})")


if __name__ == "__main__":
    main()
