#!/usr/bin/env python3
"""Speed of a new build against an old one, interleaved in one call: the full CDSPH step of a QYS
scenario (rock, contact, water) and the water alone, beside the stock fluid.

    .venv/bin/python bench/refactor_speed.py --old OLD/build/lmp [--old-decks OLD/lammps-inputs]
                                             [--rounds 5] [--np 1] [--paired]

The old binary runs the decks of --old-decks (a checkout of the old revision: `git worktree add
OLD <rev>`; needed when the decks changed with the code, as with cdsph/timestep), the new one
this checkout's. Runs alternate old, new, new, old, ... so that drifts of the machine's speed
cancel; each scene's loop time (the timed run, from the log) gives, per round, the ratio
t_old / t_new (> 1: the new build is faster). With --paired the old and the new run of a round
start together, one per core (--np 1 on a machine with two or more cores): both meet the same
load of the machine at the same time, which on a shared VM whose speed drifts by 30% from one
minute to the next is the steadier comparison. Prints the median and the range over the rounds,
and for the water the rate of ours against stock pair sph/taitwater (new build, same particles).
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import statistics
from concurrent.futures import ThreadPoolExecutor
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402

# (label, folder under lammps-inputs, deck, variables): each a few seconds on one core
SCENES = [
    ("QYS bottom 60, dx 1 m (full step)", "qys", "qys_bottom_60.in",
     {"dx": 1.0, "t_balance": 0.005, "t_end": 0.15, "t_dump": 10.0}),
    ("dam break, dx a/40 (water)", "benchmarks", "dam_break.in", {"dx": 0.00365, "t_end": 0.15}),
]
STOCK = ("dam break stock, dx a/40", "benchmarks", "dam_break_stock.in",
         {"dx": 0.00365, "t_end": 0.15})


def loop_time(lmp: str, decks: Path, scene, work: Path, np_: int) -> tuple[float, float]:
    """(loop time of the last run, particle-steps) of one scene."""
    _, sub, deck, vars_ = scene
    work.mkdir(parents=True, exist_ok=True)
    log = work / "log"
    launch.run(deck, decks / sub, {**vars_, "out": work / "o"}, log=log, np_=np_,
               lmp=lmp).check()
    lg = io.read_log(log)
    return lg.loop_times[-1], lg.atoms[-1] * lg.steps[-1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True, help="the old lmp binary")
    ap.add_argument("--old-decks", default=str(launch.INPUTS),
                    help="lammps-inputs/ of the old checkout (default: this checkout's)")
    ap.add_argument("--new", default=str(ROOT / "build" / "lmp"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--paired", action="store_true", help="old and new at the same time")
    a = ap.parse_args()
    builds = {"old": (a.old, Path(a.old_decks)), "new": (a.new, launch.INPUTS)}
    ratios: dict = {s[0]: [] for s in SCENES}
    stock: list = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.rounds):
            order = ["old", "new"] if r % 2 == 0 else ["new", "old"]
            for scene in SCENES:
                t, n = {}, {}
                if a.paired:
                    with ThreadPoolExecutor(2) as pool:
                        jobs = {b: pool.submit(loop_time, *builds[b], scene, Path(tmp) / f"{b}{r}",
                                               a.np) for b in order}
                    for b in order:
                        t[b], n[b] = jobs[b].result()
                else:
                    for b in order:
                        lmp, decks = builds[b]
                        t[b], n[b] = loop_time(lmp, decks, scene, Path(tmp) / f"{b}{r}", a.np)
                ratios[scene[0]].append(t["old"] / t["new"])
                print(f"round {r + 1}: {scene[0]:38s} old {t['old']:7.2f} s  new {t['new']:7.2f} s"
                      f"  old/new {t['old'] / t['new']:.3f}", flush=True)
                if scene is SCENES[1]:
                    ts, ns = loop_time(a.new, launch.INPUTS, STOCK, Path(tmp) / f"s{r}", a.np)
                    stock.append((n["new"] / t["new"]) / (ns / ts))
    print(f"\nspeed new/old (t_old/t_new), median [min, max] of {a.rounds} interleaved rounds, "
          f"{a.np} rank(s):")
    for k, v in ratios.items():
        print(f"  {k:38s} {statistics.median(v):.3f}  [{min(v):.3f}, {max(v):.3f}]")
    print(f"  {'water, ours/stock per particle-step':38s} {statistics.median(stock):.3f}  "
          f"[{min(stock):.3f}, {max(stock):.3f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
