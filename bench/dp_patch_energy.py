#!/usr/bin/env python3
"""Energy made when rock particles become DPs (issue 15: the flawed samples' account): a
periodic 20 x 20 block of rock (dx 1 cm, E 1 GPa, nu 0.25) set to a uniform compression
(sigma_xx = -10 MPa, sigma_yy = -3.33 MPa) in which a 4 x 4 patch at the centre is, at t = 0,

  dp     made DPs (pair sph/dp-contact, k_n = k_s = E/4, mu 0.7; at the lattice spacing d0 = dx,
         so every contact starts without overlap or force)
  dp-mu0 the same with frictionless contacts (k_s = 0, mu = 0)
  ip     left IPs but unloaded (rho = rho0, S = 0): the same release without DPs

and the block, free of any external work, runs 3000 steps of the deck's time step (as long with --safety).
Printed: the total of kinetic energy,
pair energy (rock strain energy and contact springs), the artificial viscosity's dissipation
minus the artificial stress's work (compute pair sph/rock-damage) and the contact's losses and
shear energy (compute pair sph/dp-contact), at the start and the end. With a consistent account
the total stays at its start; what it gains is energy the scheme makes.

    .venv/bin/python bench/dp_patch_energy.py [--safety 1 0.5 0.25]   # about 10 s per safety

--safety S runs each case with cdsph/timestep safety S for 3000 / S steps (the same time).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402

DECK = """
units si
dimension 2
atom_style sph
boundary p p p
atom_modify map array
newton on
region box block -0.1 0.1 -0.1 0.1 -0.5 0.5 units box
create_box 1 box
lattice sq 0.01 origin 0.5 0.5 0.0
create_atoms 1 box
mass 1 0.25
reset_atoms id sort yes
include {state}
set type 1 i_phase 1
variable K equal 1.0e9/(3*(1-2*0.25))
set type 1 d_rho0 2500
set type 1 sph/rho $(2500*(1+6.6667e6/v_K))
set type 1 d2_S[1] -3.3333e6
set type 1 d2_S[2] 3.3333e6
set type 1 d_wfac 1.0
region patch block -0.02 0.02 -0.02 0.02 INF INF units box
group patch region patch
{patch}
pair_style hybrid/overlay sph/rock-damage kernel cubic artstress 0.3 4 {rock} sph/dp-contact
pair_coeff * * sph/rock-damage 2500 1.0e9 0.25 0.012 dp 0.01
pair_coeff * * sph/dp-contact {contact} 0.01
fix integrate all cdsph/integrate {integ}
compute visc all pair sph/rock-damage
compute ct all pair sph/dp-contact
compute pr all pe pair
variable etot equal ke+c_pr+c_visc[1]-c_visc[2]+c_ct[1]+c_ct[2]+c_ct[3]
thermo_style custom step ke c_pr c_visc[1] c_ct v_etot
thermo_modify format float %.8g
thermo 500
cdsph/timestep safety {safety}
run {steps}
"""

CASES = {
    "dp": ("set group patch i_phase 2", "2.5e8 2.5e8 0.7"),
    "dp-mu0": ("set group patch i_phase 2", "2.5e8 0 0"),
    "ip": ("set group patch sph/rho 2500\nset group patch d2_S[1] 0\nset group patch d2_S[2] 0",
           "2.5e8 2.5e8 0.7"),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--safety", type=float, nargs="+", default=[1.0])
    ap.add_argument("--rock", default="", help="extra pair_style sph/rock-damage keywords, "
                    "e.g. 'gradient standard' or 'artstress 0 4'")
    ap.add_argument("--rock-update", default="halfstep", choices=["halfstep", "leapfrog"],
                    help="fix cdsph/integrate rock: how the rock's rho and S are advanced")
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    a = ap.parse_args()
    state = ROOT / "lammps-inputs" / "cdsph_state.inc"
    print("case    safety  total at 0   at the end   gain (J/m)  gain/start  viscous  "
          "normal springs (at the end)")
    with tempfile.TemporaryDirectory() as tmp:
        for safety in a.safety:
            for name in a.cases:
                patch, contact = CASES[name]
                log = Path(tmp) / f"log.{name}.{safety:g}"
                deck = DECK.format(state=state, patch=patch, contact=contact, safety=safety, rock=a.rock,
                                   integ=f"rock {a.rock_update}",
                                   steps=round(3000 / safety))
                launch.run(None, tmp, log=log, stdin=deck).check()
                lg = io.read_log(log)
                e = lg.thermo("v_etot")
                print(f"{name:7s} {safety:6g} {e[0]:11.2f} {e[-1]:12.2f} {e[-1] - e[0]:11.2f} "
                      f"{(e[-1] - e[0]) / e[0]:+10.1%} {lg.thermo('c_visc[1]')[-1]:8.2f} "
                      f"{lg.thermo('c_ct')[-1]:12.2f}", flush=True)


if __name__ == "__main__":
    main()
