#!/usr/bin/env python3
"""Cost of the full CDSPH step (rock, contact, water) on a QYS deck: growth with the particle count
and 1 against 2 ranks.

    .venv/bin/python bench/qys_scaling.py [--deck qys_roof_45] [--dx 2.0 1.0 0.6 0.45] [--steps 400]
                                          [--np 1 2] [--repeat 2] [--phase excavation|insitu]

Each run does a short in-situ phase (t_balance = 20 steps) and then --steps excavation steps
(strengths on, tunnel excavated, cracking under way); the excavation run's Loop time gives the
particle-steps per second (best of --repeat). --phase insitu times --steps steps of the in-situ
phase instead (strengths off, no cracks: the cost of the step itself, without the cracking that
grows with the resolution). Prints, per dx and rank count: particles, steps,
loop time, particle-steps/s, the memory LAMMPS reports per rank (bytes per particle), then the
slope of log(cost per step) against log(N) (1 = linear), the memory per particle (slope of the
reported total against N, without the fixed part), the rate at the fewest particles over the rate at
the most, and the 2-rank speed-up at each dx. The runs are interleaved (each dx and rank count in
turn, --repeat rounds); after each run 'info memory' gives rank 0's heap in use and peak resident
set, x ranks / particles (exact on 1 rank).
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

CP = physics.p_wave_speed(12.0e9, 0.25, 2500.0)    # qys_scene.inc's matrix: 2400 m/s
_MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes")
# 'info memory' after the run (rank 0): the heap in use (mallinfo) and the peak resident set
_HEAP = re.compile(r"Total dynamically allocated memory: (\S+) Mbyte")
_RSS = re.compile(r"Maximum resident set size: (\S+) Mbyte")


def run(deck: str, dx: float, steps: int, np_: int, work: Path, insitu: bool = False) -> dict:
    """One run of ``deck`` (build/lmp, or $CDSPH_LMP: another build); ``insitu``: time the
    in-situ phase (strengths off, no cracks) instead of the excavation."""
    dt = 0.25 * 1.2 * dx / CP              # the deck's time step (matrix Courant limit)
    log = work / f"log.{dx}.{np_}"
    balance, end = ((steps + 0.5) * dt, 0.5 * dt) if insitu else (20.5 * dt, steps * dt)
    # the deck from stdin, then 'info memory' (the deck does not quit at its end)
    launch.run(None, launch.QYS, {"dx": dx, "t_balance": balance, "t_end": end,
                                  "out": work / "o", "t_dump": 2 * steps * dt},
               log=log, np_=np_, stdin=f"include {deck}.in\ninfo memory out log\n").check()
    lg = io.read_log(log)
    text = log.read_text()
    mem = [float(m) for m in _MEM.findall(text)]
    heap, rss = _HEAP.findall(text), _RSS.findall(text)
    k = 0 if insitu else -1
    n, s, t = lg.atoms[k], lg.steps[k], lg.loop_times[k]
    mib = 2 ** 20
    return {"atoms": n, "steps": s, "loop": t, "rate": n * s / t,
            "bytes": mem[-1] * mib * np_ / n if mem else float("nan"),
            "heap": float(heap[-1]) * mib * np_ / n if heap else float("nan"),
            "rss": float(rss[-1]) * mib * np_ / n if rss else float("nan")}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--deck", default="qys_roof_45")
    ap.add_argument("--dx", type=float, nargs="+", default=[2.0, 1.0, 0.6, 0.45])
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--np", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--phase", choices=("excavation", "insitu"), default="excavation",
                    help="which run of the deck to time: the excavation (cracking under way) or "
                    "the in-situ phase (strengths off)")
    a = ap.parse_args()
    res: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        # interleaved: every spacing and rank count in turn, --repeat rounds, the fastest kept
        for rnd in range(a.repeat):
            for dx in a.dx:
                for n in a.np:
                    r = run(a.deck, dx, a.steps, n, Path(tmp), a.phase == "insitu")
                    best = res.get((dx, n))
                    res[dx, n] = r if best is None or r["rate"] > best["rate"] else best
                    print(f"round {rnd + 1}: {a.deck} dx {dx} m, {n} rank(s): {r['atoms']} "
                          f"particles, {r['steps']} steps in {r['loop']:.2f} s: {r['rate']:.3g} "
                          f"particle-steps/s; bytes/particle: LAMMPS report {r['bytes']:.0f}, "
                          f"heap {r['heap']:.0f}, peak RSS {r['rss']:.0f} (rank 0's x ranks)",
                          flush=True)
        for (dx, n), b in sorted(res.items()):
            print(f"best: dx {dx} m, {n} rank(s): {b['atoms']} particles, {b['rate']:.3g} "
                  f"particle-steps/s, {b['bytes']:.0f} bytes/particle (LAMMPS report)")
    for n in a.np:
        pts = sorted((res[dx, n]["atoms"], res[dx, n]["loop"] / res[dx, n]["steps"]) for dx in a.dx)
        if len(pts) >= 2:
            x, y = np.log([p[0] for p in pts]), np.log([p[1] for p in pts])
            slope = np.polyfit(x, y, 1)[0]
            print(f"{n} rank(s): cost per step ~ N^{slope:.3f} over N = {pts[0][0]}..{pts[-1][0]} "
                  f"({pts[-1][0] / pts[0][0]:.1f}x)")
            # memory: the report includes a fixed part per rank; the slope is the cost per particle
            mem = sorted((res[dx, n]["atoms"], res[dx, n]["bytes"] * res[dx, n]["atoms"])
                         for dx in a.dx)
            marg = np.polyfit([m[0] for m in mem], [m[1] for m in mem], 1)
            print(f"{n} rank(s): memory {marg[0]:.0f} bytes per particle + {marg[1] / 2 ** 20:.1f} "
                  f"MiB fixed (linear fit of LAMMPS's per-rank report x ranks)")
    if len(a.dx) >= 2:
        lo, hi = min(a.dx, key=lambda d: res[d, a.np[0]]["atoms"]), \
            max(a.dx, key=lambda d: res[d, a.np[0]]["atoms"])
        for n in a.np:
            print(f"{n} rank(s): rate at {res[lo, n]['atoms']} / rate at {res[hi, n]['atoms']} "
                  f"particles = {res[lo, n]['rate'] / res[hi, n]['rate']:.3f}")
    if 1 in a.np and 2 in a.np:
        for dx in a.dx:
            print(f"dx {dx}: 2 ranks / 1 rank speed-up {res[dx, 2]['rate'] / res[dx, 1]['rate']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
