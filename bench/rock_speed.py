#!/usr/bin/env python3
"""Rock pair cost: pair sph/rock-damage against the stock sph/taitwater pair, same particles.

    .venv/bin/python bench/rock_speed.py [--dx 0.001] [--steps 300] [--repeat 3]

One square block of particles on the same lattice, the same neighbour list (support 2.4 dx, skin
0.3 h) and the same number of steps, run twice per repeat, interleaved: once as rock
(sph/rock-damage, cubic kernel, h = 1.2 dx, artificial stress on, with fix cdsph/integrate) and
once as stock water (sph/taitwater with h = 2.4 dx, its cutoff, and fix sph). The block is
compressed from the top at 0.5 m/s so both pairs do real work. Prints the Pair time per
particle-step of each (best of --repeat, from the LAMMPS timing breakdown) and their ratio, for
the rock pair's two gradient modes. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import launch, physics  # noqa: E402

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"
CP = round(physics.p_wave_speed(6.0e9, 0.28, 2650.0))    # the rock's P-wave speed: 1701 m/s

COMMON = """
units si
dimension 2
atom_style sph
boundary f f p
atom_modify map array
newton on
region box block -0.01 0.11 -0.01 0.11 -0.5 0.5 units box
create_box 1 box
lattice sq {dx} origin 0.5 0.5 0.0
region blk block 0 0.1 0 0.1 INF INF units box
create_atoms 1 region blk
mass 1 $(2650*{dx}^2)
reset_atoms id sort yes
region top block INF INF $(0.1-3*{dx}) INF INF INF units box
group top region top
neighbor $(0.3*1.2*{dx}) bin
neigh_modify every 1 delay 0 check yes
velocity top set 0 -0.5 0
"""

ROCK = COMMON + """
include {state}
set type 1 i_phase 1
set type 1 sph/rho 2650
set type 1 d_rho0 2650
pair_style sph/rock-damage kernel cubic artstress 0.3 4 gradient {grad}
pair_coeff * * 2650 6e9 0.28 $(1.2*{dx}) dp {dx}
fix integrate all cdsph/integrate
timestep $(0.25*1.2*{dx}/{cp})
run {steps}
"""

STOCK = COMMON + """
set type 1 sph/rho 2650
pair_style sph/taitwater
pair_coeff * * 2650 {cp} 1.0 $(2.4*{dx})
fix integrate all sph
timestep $(0.25*1.2*{dx}/{cp})
run {steps}
"""


def pair_time(log: Path) -> tuple[float, int, int]:
    text = log.read_text()
    pair = float(re.findall(r"^Pair\s*\|\s*([0-9.eE+-]+)", text, re.M)[-1])
    m = re.findall(r"Loop time of [0-9.eE+-]+ on \d+ procs for (\d+) steps with (\d+) atoms", text)[-1]
    return pair, int(m[0]), int(m[1])


def run(text: str, work: Path, name: str) -> float:
    deck = work / f"{name}.in"
    deck.write_text(text)
    log = work / f"log.{name}"
    launch.run(deck, work, log=log, lmp=str(ROOT / "build" / "lmp")).check()
    pair, steps, atoms = pair_time(log)
    return pair / (steps * atoms)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=0.001, help="spacing: 0.1/dx squared particles")
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        best: dict[str, float] = {}
        for _ in range(a.repeat):
            for name, text in [
                ("stock", STOCK.format(dx=a.dx, steps=a.steps, cp=CP)),
                ("rock_corrected", ROCK.format(dx=a.dx, steps=a.steps, cp=CP, state=STATE,
                                               grad="corrected")),
                ("rock_standard", ROCK.format(dx=a.dx, steps=a.steps, cp=CP, state=STATE,
                                              grad="standard")),
            ]:
                t = run(text, work, name)
                best[name] = min(best.get(name, t), t)
        n = round(0.1 / a.dx) ** 2
        print(f"rock pair cost, {n} particles, {a.steps} steps, 1 rank, best of {a.repeat}:")
        for name in ("stock", "rock_standard", "rock_corrected"):
            print(f"  {name:15s} Pair {1e9 * best[name]:8.1f} ns per particle-step"
                  + ("" if name == "stock" else f"   ratio to stock sph/taitwater {best[name] / best['stock']:.2f}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
