#!/usr/bin/env python3
"""Oscillating plate: period against thin-plate theory at several resolutions and gradient modes.

    .venv/bin/python bench/plate_convergence.py [--dx 0.004 0.002 0.001] [--t-end 0.3]
        [--gradient corrected standard] [--figure docs/figures/plate.png]

Runs lammps-inputs/benchmarks/oscillating_plate.in (default vf = 0.01) for each dx and gradient
mode, prints the period from the tip's zero crossings and its error against thin-plate theory
(0.2541 s), and plots the tip curves. H/20 (dx = 0.001) takes about 6 minutes on one core.
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import launch, plots, rock  # noqa: E402

DECK = launch.BENCH / "oscillating_plate.in"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, nargs="+", default=[0.004, 0.002, 0.001])
    ap.add_argument("--t-end", type=float, default=0.3)
    ap.add_argument("--gradient", nargs="+", default=["corrected"])
    ap.add_argument("--figure", default=None)
    a = ap.parse_args(argv)
    tabs, labels = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for g in a.gradient:
            for dx in a.dx:
                tab = launch.run_deck(DECK, Path(tmp) / f"{g}_{dx}", {"dx": dx, "t_end": a.t_end,
                                                                      "gradient": g})
                o = rock.oscillation(tab["time"], tab["tip_y"])
                T = tab.header_value("period")
                print(f"gradient {g:9s} dx {dx:g} (H/{round(0.02 / dx)}): period {o.period:.4f} s "
                      f"over {o.nperiods:.1f} periods, {100 * (o.period / T - 1):+.1f}% of theory "
                      f"{T:.4f} s; tip amplitude {1e3 * o.amplitude:.1f} mm")
                tabs.append(tab)
                labels.append(f"{g}, H/{round(0.02 / dx)}")
        if a.figure:
            print("wrote", plots.plate(tabs, a.figure, labels=labels, period=rock.plate_theory()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
