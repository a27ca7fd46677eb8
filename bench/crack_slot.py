#!/usr/bin/env python3
"""Water through a crack (issue 17, item 3): the flow through the slot of crack_slot.in against
the inviscid orifice estimate w sqrt(2 g head), per slot width and water-DP interaction.

    .venv/bin/python bench/crack_slot.py [--widths 0 0.5 1 2] [--case NAME=VARS ...] [--np 1]
                                         [--t-end 0.4] [--dx 0.01]

A case is a name and the deck's -var settings, comma-separated (``r075=r0 0.75,dp pressure``);
default cases: today's interaction (``default``). Prints a Markdown table: the passed volume at
t_end, the mean rate q (slope of the passed volume over 0.1 s ... t_end), the mean in-slot flux,
the orifice estimate and q / orifice. One run of about 3 s per row on one rank.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import fsi, launch  # noqa: E402

DECK = ROOT / "lammps-inputs" / "benchmarks" / "crack_slot.in"


def parse_case(text):
    name, _, spec = text.partition("=")
    vars_ = {}
    for item in filter(None, (s.strip() for s in spec.split(","))):
        key, _, val = item.partition(" ")
        vars_[key] = val.strip()
    return name, vars_


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--widths", type=float, nargs="+", default=[0.0, 0.5, 1.0, 2.0])
    ap.add_argument("--case", action="append", default=[])
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--t-end", type=float, default=0.4)
    ap.add_argument("--dx", type=float, default=0.01)
    a = ap.parse_args()
    cases = [parse_case(c) for c in a.case] or [("default", {})]
    print("| case | width (dx) | passed at t_end (m^2) | q (m^2/s) | q_slot (m^2/s) "
          "| orifice w sqrt(2 g head) (m^2/s) | q / orifice |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, vars_ in cases:
            for w in a.widths:
                work = Path(tmp) / f"{name}_{w}"
                tab = launch.run_deck(DECK, work, {"width": w, "t_end": a.t_end, "dx": a.dx,
                                                   "t_dump": 0, **vars_}, np_=a.np)
                f = fsi.slot_flow(tab)
                print(f"| {name} | {w:g} | {f.passed:.4g} | {f.q:.4g} | {f.q_slot:.4g} "
                      f"| {f.q_orifice:.4g} | {f.ratio:.3f} |", flush=True)


if __name__ == "__main__":
    main()
