#!/usr/bin/env python3
"""Speed of a new build against an old one, interleaved in one call: the full CDSPH step of a QYS
scenario (rock, contact, water) and the water alone, beside the stock fluid.

    .venv/bin/python bench/refactor_speed.py --old OLD/build/lmp [--old-decks OLD/lammps-inputs]
                                             [--rounds 5] [--np 1] [--paired]
    .venv/bin/python bench/refactor_speed.py --old OLD/build/lmp --old-decks ... --instructions

The old binary runs the decks of --old-decks (a checkout of the old revision: `git worktree add
OLD <rev>`; needed when the decks changed with the code, as with cdsph/timestep), the new one
this checkout's. Runs alternate old, new, new, old, ... so that drifts of the machine's speed
cancel; each scene's loop time (the timed run, from the log) gives, per round, the ratio
t_old / t_new (> 1: the new build is faster); the median of these and the ratio of each
build's fastest run are printed. With --paired the old and the new run of a round
start together, one per core (--np 1 on a machine with two or more cores): both meet the same
load of the machine at the same time, which on a shared VM whose speed drifts by 30% from one
minute to the next is the steadier comparison. Prints the median and the range over the rounds,
and for the water the rate of ours against stock pair sph/taitwater (new build, same particles).
With --instructions each build runs the QYS scene once under valgrind's callgrind (no timing:
the number of instructions executed, which the machine's load does not change) and the script
prints the total and the instructions of the CDSPH styles' functions, old and new. Measures;
asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import shutil
import statistics
import subprocess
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


def instructions(lmp: str, decks: Path, scene, work: Path) -> dict:
    """Instructions (callgrind Ir) of one run of ``scene``: 'total' and per CDSPH function."""
    _, sub, deck, vars_ = scene
    work.mkdir(parents=True, exist_ok=True)
    out = work / "callgrind.out"
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]
    cmd += launch.command(deck, {**vars_, "out": work / "o"}, log=work / "log", lmp=lmp)
    subprocess.run(cmd, cwd=decks / sub, env=launch.mpi_env(), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    text = subprocess.run(["callgrind_annotate", str(out)], capture_output=True, text=True).stdout
    res = {"total": int(re.search(r"^summary: (\d+)", out.read_text(), re.M).group(1))}
    for m in re.finditer(r"^\s*([\d,]+) \([^)]*\)\s+\S*?:(?:\w+ )?"
                         r"(LAMMPS_NS::(?:PairSPH|FixCDSPH)\w*::\w+(?:<[^>]*>)?)", text, re.M):
        res[m.group(2)] = res.get(m.group(2), 0) + int(m.group(1).replace(",", ""))
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True, help="the old lmp binary")
    ap.add_argument("--old-decks", default=str(launch.INPUTS),
                    help="lammps-inputs/ of the old checkout (default: this checkout's)")
    ap.add_argument("--new", default=str(ROOT / "build" / "lmp"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--paired", action="store_true", help="old and new at the same time")
    ap.add_argument("--instructions", action="store_true",
                    help="count instructions with valgrind instead of timing")
    a = ap.parse_args()
    builds = {"old": (a.old, Path(a.old_decks)), "new": (a.new, launch.INPUTS)}
    if a.instructions:
        if not shutil.which("valgrind"):
            sys.exit("--instructions needs valgrind (apt-get install valgrind)")
        scene = (SCENES[0][0], SCENES[0][1], SCENES[0][2],
                 {**SCENES[0][3], "dx": 2.0, "t_end": 0.05})
        with tempfile.TemporaryDirectory() as tmp:
            ir = {b: instructions(*builds[b], scene, Path(tmp) / b) for b in builds}
        print(f"instructions executed, {scene[0]} at dx 2 m, 0.05 s (callgrind):")
        print(f"  {'total':60s} old {ir['old']['total']:.4g}  new {ir['new']['total']:.4g}  "
              f"new/old {ir['new']['total'] / ir['old']['total']:.3f}")
        for b in builds:
            for k, v in sorted(ir[b].items(), key=lambda kv: -kv[1]):
                if k != "total" and v > 0.005 * ir[b]["total"]:
                    print(f"  {b}: {k[:70]:70s} {v:.4g}")
        return 0
    ratios: dict = {s[0]: [] for s in SCENES}
    times: dict = {(s[0], b): [] for s in SCENES for b in builds}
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
                for b in builds:
                    times[(scene[0], b)].append(t[b])
                print(f"round {r + 1}: {scene[0]:38s} old {t['old']:7.2f} s  new {t['new']:7.2f} s"
                      f"  old/new {t['old'] / t['new']:.3f}", flush=True)
                if scene is SCENES[1]:
                    ts, ns = loop_time(a.new, launch.INPUTS, STOCK, Path(tmp) / f"s{r}", a.np)
                    stock.append((n["new"] / t["new"]) / (ns / ts))
    print(f"\nspeed new/old (t_old/t_new), median [min, max] of {a.rounds} interleaved rounds, "
          f"{a.np} rank(s):")
    for k, v in ratios.items():
        print(f"  {k:38s} {statistics.median(v):.3f}  [{min(v):.3f}, {max(v):.3f}]")
    print("speed new/old from the fastest run of each build (best of the rounds: the least "
          "disturbed):")
    for k in ratios:
        print(f"  {k:38s} {min(times[(k, 'old')]) / min(times[(k, 'new')]):.3f}")
    print(f"  {'water, ours/stock per particle-step':38s} {statistics.median(stock):.3f}  "
          f"[{min(stock):.3f}, {max(stock):.3f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
