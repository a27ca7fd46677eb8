#!/usr/bin/env python3
"""The QYS scene with the two options that keep the energy where rock particles become DPs
(docs/validation_rock.md, "Energy made at DP creation"): -var rock_update halfstep|leapfrog
(fix cdsph/integrate rock) and -var contact_start overlap|unloaded (pair sph/dp-contact start).
The decks' defaults (halfstep, overlap) are the paper's scheme and that of docs/qys.md's numbers;
this measures how much of the barrier's fast cracking belongs to them.

    .venv/bin/python bench/qys_schemes.py [--deck qys_bottom_60] [--dx 1] [--t-end 0.1]
        [--combos halfstep:overlap leapfrog:overlap leapfrog:unloaded halfstep:unloaded]

Per run (one rank, under nice, outputs under runs/qys_schemes/): the cracked particles
(cracks_tensile + cracks_shear of <out>.dat) at 2, 5, 10, 20, 50 and 100 ms after the
excavation (the .dat's time), the DPs within the probe radius at the end (n_dp) and the probe's
sigma_v at the end (compression positive).
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "bench"))
from qys_options import run  # noqa: E402  (nice lmp -in <deck>.in -var out ...; the .dat)

TIMES = (0.002, 0.005, 0.01, 0.02, 0.05, 0.1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--deck", default="qys_bottom_60")
    ap.add_argument("--dx", type=float, default=1.0)
    ap.add_argument("--t-end", type=float, default=0.1)
    ap.add_argument("--combos", nargs="+", default=["halfstep:overlap", "leapfrog:overlap",
                                                     "leapfrog:unloaded", "halfstep:unloaded"])
    a = ap.parse_args()
    times = [t for t in TIMES if t <= a.t_end + 1e-9]
    print(f"{a.deck} at dx {a.dx} m, t_end {a.t_end} s: cracked particles at t (ms) after the "
          "excavation")
    print("| rock_update | contact_start | " + " | ".join(f"{t * 1e3:g}" for t in times) +
          " | DPs at the probe at the end (n_dp) | probe sigma_v at the end (MPa) |")
    print("|---" * (len(times) + 4) + "|")
    outdir = ROOT / "runs" / "qys_schemes"
    for combo in a.combos:
        upd, start = combo.split(":")
        tab = run(a.deck, outdir / f"{a.deck}_{a.dx:g}_{upd}_{start}",
                  {"dx": a.dx, "t_end": a.t_end, "rock_update": upd, "contact_start": start})
        t = tab["time"]
        cracks = tab["cracks_tensile"] + tab["cracks_shear"]
        row = [int(cracks[int(np.argmin(abs(t - x)))]) for x in times]
        print(f"| {upd} | {start} | " + " | ".join(str(c) for c in row) +
              f" | {int(tab['n_dp'][-1])} | {tab['sigma_v'][-1] / 1e6:.3f} |", flush=True)


if __name__ == "__main__":
    main()
