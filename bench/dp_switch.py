#!/usr/bin/env python3
"""The DPs of the dry double-flaw sample (hydrofrac_intact.in -var fracture softening -var flaw
dry, dx 2 mm) under the two update options of docs/validation_rock.md, "Energy made at DP
creation":

  account  the energy account at 2 ms (residual, platens' work, the largest |residual| / work
           once the work exceeds a fifth of its final value, broken particles) for rock_update
           halfstep|leapfrog x contact_start overlap|unloaded, and leapfrog + overlap with
           frictionless contacts (-var mu_rock 0 -var mu_bed 0); about 10 s per run
  track    the first DPs of the frictionless leapfrog + overlap run, followed in a dump every 5
           steps from step 900 to 1900: per atom and output step its phase, damage, speed,
           force, contacts (neighbours closer than dx) and the nearest neighbour's distance / dx,
           from 100 steps before its switch to 40 after (the kick a squeezed contact gives)

    .venv/bin/python bench/dp_switch.py [account] [track]

Measures; asserts nothing.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402

DECK = launch.BENCH / "hydrofrac_intact.in"
BASE = {"fracture": "softening", "flaw": "dry"}
DX = 0.002
COMBOS = [("halfstep", "overlap", {}), ("leapfrog", "overlap", {}),
          ("leapfrog", "unloaded", {}), ("halfstep", "unloaded", {}),
          ("leapfrog", "overlap", {"mu_rock": 0, "mu_bed": 0})]


def account(tmp):
    print("| rock_update | contact_start | friction | residual at 2 ms (J/m) | work (J/m) | "
          "largest abs(residual) / work | broken |")
    print("|---|---|---|---|---|---|---|")
    for upd, start, extra in COMBOS:
        d = Path(tmp) / f"{upd}_{start}_{len(extra)}"
        d.mkdir()
        launch.run(DECK, launch.BENCH, {**BASE, "rock_update": upd, "contact_start": start,
                                        "out": d / "o", **extra}, log=d / "log").check()
        t = io.read_dat(d / "o.dat")
        w, r = t["work"], t["energy_residual"]
        late = w > 0.2 * w[-1]
        print(f"| {upd} | {start} | {'none' if extra else 'deck'} | {r[-1]:.1f} | {w[-1]:.1f} | "
              f"{np.abs(r[late] / w[late]).max():.2%} | {int(t['broken'][-1])} |", flush=True)


def track(tmp):
    d = Path(tmp) / "track"
    d.mkdir()
    deck = DECK.read_text().replace(
        "include         ucs_output.inc",
        'variable skipme equal "step < 900 || step > 1900"\n'
        f"dump dd all custom 5 {d}/fine.dump id x y vx vy fx fy i_phase d_dmg\n"
        "dump_modify dd skip v_skipme sort id\n"
        "include         ucs_output.inc", 1)
    (launch.BENCH / "_dp_switch.in").write_text(deck)
    try:
        launch.run(launch.BENCH / "_dp_switch.in", launch.BENCH,
                   {**BASE, "rock_update": "leapfrog", "contact_start": "overlap", "mu_rock": 0,
                    "mu_bed": 0, "t_end": 0.00065, "out": d / "o"}, log=d / "log").check()
    finally:
        (launch.BENCH / "_dp_switch.in").unlink()
    frames = io.read_dump(d / "fine.dump")
    steps = [f.step for f in frames]
    first = {}
    for s, f in zip(steps, frames):
        for t in f["id"][f["i_phase"] == 2].astype(int):
            first.setdefault(int(t), s)
    for tag in sorted(first, key=first.get)[:3]:
        print(f"atom {tag}: a DP from step {first[tag]}")
        for s, f in zip(steps, frames):
            if s < first[tag] - 100 or s > first[tag] + 40 or (s - first[tag]) % 10:
                continue
            k = int(np.nonzero(f["id"] == tag)[0][0])
            r = np.hypot(f["x"] - f["x"][k], f["y"] - f["y"][k])
            r[k] = np.inf
            print(f"  step {s}: phase {int(f['i_phase'][k])} D {f['d_dmg'][k]:.2f} "
                  f"|v| {np.hypot(f['vx'][k], f['vy'][k]):.3f} m/s "
                  f"|f| {np.hypot(f['fx'][k], f['fy'][k]):.3g} N/m "
                  f"contacts {int((r < DX).sum())} nearest {r.min() / DX:.4f} dx")


def main():
    what = sys.argv[1:] or ["account", "track"]
    with tempfile.TemporaryDirectory() as tmp:
        if "account" in what:
            account(tmp)
        if "track" in what:
            track(tmp)


if __name__ == "__main__":
    main()
