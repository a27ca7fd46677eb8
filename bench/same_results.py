#!/usr/bin/env python3
"""Does an optimised build give the same answers? Run a set of decks with two LAMMPS binaries and
compare their monitor tables row for row, bit for bit.

    .venv/bin/python bench/same_results.py --old OLD/build/lmp [--new build/lmp]
                                           [--old-decks OLD/lammps-inputs] [--all]

An old binary: ``git worktree add OLD <rev>``, ``cmake -S OLD -B OLD/build -G Ninja
-DLAMMPS_SOURCE_DIR=<lammps>`` and ``ninja -C OLD/build lmp`` (its RUNPATH finds its own
liblammps). The decks cover the rock pair in 2D with the corrected and the standard gradient,
Monaghan and excess artificial stress, the hybrid rock + contact + water QYS step and the water
alone; --all adds the intact UCS, the drop block, the hydrostatic column, the stock dam break,
the impulse wave, a hydraulic-fracturing deck, the QYS and Kirsch decks with their fine
windows (cdsph/bands) and a 3D rock block with cracks (bench/decks/rock_block_3d.in); --only
TEXT runs the cases whose label contains TEXT; --np N runs every case on N ranks. When the decks
changed with the code (as when cdsph/timestep replaced the decks' own time steps), --old-decks
runs the old binary on the decks of the old checkout (the bench's own 3D deck is the same for
both). Prints, per deck, 'identical' or the largest relative difference and its column, the time step of each (from the log) and the ratio of loop times new/old (one run each:
a hint, not a benchmark; bench/refactor_speed.py measures speed). Exit status 1 when any table
differs.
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
from cdsph import io, launch  # noqa: E402

CASES = [
    ("ucs homogeneous (Monaghan art. stress, corrected)", "benchmarks", "ucs_homogeneous.in",
     {"dx": 0.00508, "t_end": 0.004}),
    ("plate (excess art. stress, corrected)", "benchmarks", "oscillating_plate.in",
     {"dx": 0.004, "t_end": 0.05}),
    ("plate (standard gradient)", "benchmarks", "oscillating_plate.in",
     {"dx": 0.004, "t_end": 0.05, "gradient": "standard"}),
    ("sliding block (rock + contact)", "benchmarks", "sliding_block.in",
     {"dx": 0.02, "t_end": 0.05}),
    ("dam break (water)", "benchmarks", "dam_break.in", {"dx": 0.0073, "t_end": 0.05}),
    ("qys_roof_45 (rock + contact + water)", "qys", "qys_roof_45.in", {"dx": 2.0, "t_end": 0.05}),
]
MORE = [
    ("ucs intact (Weibull, smoothed stress)", "benchmarks", "ucs_intact.in",
     {"dx": 0.004, "t_end": 0.002}),
    ("plate h = 1.5 dx", "benchmarks", "oscillating_plate.in",
     {"dx": 0.004, "t_end": 0.05, "hfac": 1.5}),
    ("drop block (contact)", "benchmarks", "drop_block.in", {"t_end": 0.05}),
    ("hydrostatic column (water, walls)", "benchmarks", "hydrostatic.in",
     {"dx": 0.1, "t_end": 0.1}),
    ("dam break stock", "benchmarks", "dam_break_stock.in", {"dx": 0.0073, "t_end": 0.05}),
    ("impulse wave (rock + contact + water)", "benchmarks", "impulse_wave.in",
     {"dx": 0.015, "t_end": 0.02}),
    ("hydrofrac 60 (rock + contact + water, cracks)", "benchmarks", "hydrofrac_60.in",
     {"dx": 0.004, "t_end": 0.002}),
    ("qys_bottom_60 windows 0.7/1.4/2 m (bands)", "qys", "qys_bottom_60.in",
     {"dx": 2.0, "dx_fine": 0.7, "t_balance": 0.01, "t_end": 0.01}),
    ("qys_kirsch window 0.5/1 m (bands)", "qys", "qys_kirsch.in",
     {"dx": 1.0, "dx_fine": 0.5, "t_end": 0.01}),
]
# decks of bench/decks (the same for both builds: --old-decks does not apply)
BENCH_DECKS = ROOT / "bench" / "decks"
MORE_BENCH = [
    ("rock block 3D (corrected, art. stress, cracks)", None, "rock_block_3d.in",
     {"dx": 0.02, "t_end": 1.2e-3}),
]
_DT = re.compile(r"^\s*timestep\s+(\S+)", re.M)


def run(lmp: str, folder: Path, deck: str, vars_: dict, work: Path, np_: int = 1):
    """(monitor table, total loop time, the last time step the log sets) of one run."""
    work.mkdir(parents=True, exist_ok=True)
    launch.run(deck, folder, {"out": work / "o", **vars_}, log=work / "log", lmp=lmp,
               np_=np_).check()
    dts = _DT.findall((work / "log").read_text())
    return (io.read_dat(work / "o.dat"), sum(io.read_log(work / "log").loop_times),
            float(dts[-1]) if dts else float("nan"))


def difference(old: io.Table, new: io.Table) -> str:
    """'identical', or the largest difference relative to the column's largest magnitude. Columns
    the new table adds (a new monitor) are named, not compared: 'identical (+ new columns ...)'
    when the old ones are bit for bit the same."""
    common = [c for c in old.names if c in new.names]
    added = [c for c in new.names if c not in old.names]
    if len(common) < len(old.names) or any(len(old[c]) != len(new[c]) for c in common):
        return "DIFFERS (other columns or rows)"
    if all(np.array_equal(old[c], new[c]) for c in common):
        return "identical" + (f" (+ new columns {' '.join(added)})" if added else "")
    rel = {c: float(np.max(np.abs(old[c] - new[c])) / max(np.max(np.abs(old[c])), 1e-300))
           for c in common if len(old[c])}
    c = max(rel, key=rel.get)
    return f"DIFFERS (max {rel[c]:.2g} of |{c}|)"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", default=str(ROOT / "build" / "lmp"))
    ap.add_argument("--old-decks", default=str(launch.INPUTS),
                    help="lammps-inputs/ of the old checkout (default: this checkout's)")
    ap.add_argument("--all", action="store_true", help="also the decks of MORE")
    ap.add_argument("--only", metavar="TEXT", help="only the cases whose label contains TEXT")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of every run (default 1)")
    a = ap.parse_args()
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, sub, deck, vars_) in enumerate(
                CASES + (MORE + MORE_BENCH if a.all else [])):
            if a.only and a.only not in label:
                continue
            old_dir = BENCH_DECKS if sub is None else Path(a.old_decks) / sub
            new_dir = BENCH_DECKS if sub is None else launch.INPUTS / sub
            old, t_old, dt_old = run(a.old, old_dir, deck, vars_, Path(tmp) / f"old{k}", a.np)
            new, t_new, dt_new = run(a.new, new_dir, deck, vars_, Path(tmp) / f"new{k}", a.np)
            d = difference(old, new)
            bad += not d.startswith("identical")
            print(f"{label:48s} {d:34s} dt {dt_old:.15g} -> {dt_new:.15g} "
                  f"({dt_new / dt_old - 1:+.1e})  loop time new/old {t_new / t_old:.3f}",
                  flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
