#!/usr/bin/env python3
"""What a paper-resolution QYS run costs on this machine: measured rate, projected wall time.

    .venv/bin/python bench/qys_paper_resolution.py [--deck qys_roof_45] [--dx 0.2] [--np 2]
        [--steps 200] [--t-insitu 0.30] [--t-end 2.0]

The paper's QYS model has 0.2 m spacing (122,500 particles over 70 x 70 m) and runs 40,000 steps
of 5e-5 s (2 s); the issue's target is that run, or its stable equivalent, within 30 minutes on
2 cores. This bench runs the deck at --dx on --np ranks for a short in-situ phase and --steps
excavation steps (cracking under way; bench/qys_scaling.run), takes particle-steps per second
from LAMMPS's loop time, and projects the whole scenario: the in-situ phase (the servos stop
after 0.23-0.30 s at dx = 1 m: --t-insitu) plus --t-end of excavation, at the deck's time step
min(0.25 h/c_p, 0.2 sqrt(m/(2 k_n))) (h = 1.2 dx; the sph/rock-damage limit and the contact
spring's; both are 2.5e-5 s at 0.2 m, half the paper's 5e-5 s, which is Courant 0.5). Prints the measured rate, the number of steps, and the projected wall time
against the 30-minute target. Measures (one short run); asserts nothing.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("qys_scaling", ROOT / "bench" / "qys_scaling.py")
qys_scaling = importlib.util.module_from_spec(spec)
spec.loader.exec_module(qys_scaling)
CP = qys_scaling.CP      # matrix P-wave speed (m/s): the deck's time step uses it


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--deck", default="qys_roof_45")
    ap.add_argument("--dx", type=float, default=0.2)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--t-insitu", type=float, default=0.30)
    ap.add_argument("--t-end", type=float, default=2.0)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        r = qys_scaling.run(a.deck, a.dx, a.steps, a.np, Path(tmp))
    m, kn = 2500.0 * a.dx ** 2, 0.25 * 12.0e9          # qys_scene.inc: rho_r dx^2, kfac E1
    dt = min(0.25 * 1.2 * a.dx / CP, 0.2 * (0.5 * m / kn) ** 0.5)
    steps = (a.t_insitu + a.t_end) / dt
    wall = r["atoms"] * steps / r["rate"]
    paper = r["atoms"] * 40000 / r["rate"]
    print(f"{a.deck} at dx {a.dx} m on {a.np} rank(s): {r['atoms']} particles, "
          f"{r['rate']:.3g} particle-steps/s measured over {r['steps']} excavation steps, "
          f"{r['bytes']:.0f} bytes/particle")
    print(f"time step {dt:.3g} s (the deck's): {steps:.0f} steps for "
          f"{a.t_insitu} s in-situ + {a.t_end} s -> projected {wall:.0f} s = {wall / 60:.1f} min "
          f"(target 30 min: ratio {wall / 1800:.2f})")
    print(f"the paper's 40,000 steps at this rate: {paper:.0f} s = {paper / 60:.1f} min "
          f"(paper: 4,000 steps in 35-45 min on one core)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
