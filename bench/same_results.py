#!/usr/bin/env python3
"""Does an optimised build give the same answers? Run a set of decks with two LAMMPS binaries and
compare their monitor tables row for row, bit for bit.

    .venv/bin/python bench/same_results.py --old OLD/build/lmp [--new build/lmp]

An old binary: ``git worktree add OLD <rev>``, ``cmake -S OLD -B OLD/build -G Ninja
-DLAMMPS_SOURCE_DIR=<lammps>`` and ``ninja -C OLD/build lmp`` (its RUNPATH finds its own
liblammps). The decks cover the rock pair in 2D with the corrected and the standard gradient,
Monaghan and excess artificial stress, the hybrid rock + contact + water QYS step and the water
alone. Prints, per deck, 'identical' or the largest difference, and the ratio of loop times
new/old (one run each: a hint, not a benchmark; bench/qys_scaling.py measures speed). Exit
status 1 when any table differs.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402

B = launch.BENCH
Q = launch.QYS
CASES = [
    ("ucs homogeneous (Monaghan art. stress, corrected)", B, "ucs_homogeneous.in",
     {"dx": 0.00508, "t_end": 0.004}),
    ("plate (excess art. stress, corrected)", B, "oscillating_plate.in",
     {"dx": 0.004, "t_end": 0.05}),
    ("plate (standard gradient)", B, "oscillating_plate.in",
     {"dx": 0.004, "t_end": 0.05, "gradient": "standard"}),
    ("sliding block (rock + contact)", B, "sliding_block.in", {"dx": 0.02, "t_end": 0.05}),
    ("dam break (water)", B, "dam_break.in", {"dx": 0.0073, "t_end": 0.05}),
    ("qys_roof_45 (rock + contact + water)", Q, "qys_roof_45.in", {"dx": 2.0, "t_end": 0.05}),
]


def run(lmp: str, folder: Path, deck: str, vars_: dict, work: Path) -> tuple[io.Table, float]:
    work.mkdir(parents=True, exist_ok=True)
    launch.run(deck, folder, {"out": work / "o", **vars_}, log=work / "log", lmp=lmp).check()
    return io.read_dat(work / "o.dat"), sum(io.read_log(work / "log").loop_times)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", default=str(ROOT / "build" / "lmp"))
    a = ap.parse_args()
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, folder, deck, vars_) in enumerate(CASES):
            old, t_old = run(a.old, folder, deck, vars_, Path(tmp) / f"old{k}")
            new, t_new = run(a.new, folder, deck, vars_, Path(tmp) / f"new{k}")
            diff = max(float(np.max(np.abs(old[c] - new[c]))) if len(old[c]) else 0.0
                       for c in old.names)
            same = old.names == new.names and all(np.array_equal(old[c], new[c])
                                                   for c in old.names)
            bad += not same
            print(f"{label:52s} {'identical' if same else f'DIFFERS (max {diff:.3g})'}  "
                  f"loop time new/old {t_new / t_old:.3f}", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
