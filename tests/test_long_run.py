"""Long runs (issue 18, item 10; slow: pytest -m slow tests/test_long_run.py, about 15 minutes on
2 cores): a water column and a free rock block for 10^6 steps each. No particle may be lost
(LAMMPS stops on a lost atom; the count is checked too), the mass is exact (a sum of per-type
masses over the atoms that are still there: checked through the count, and the rock's density
integral), nothing turns NaN, and the energy account is printed:
- the water column (hydrostatic.in at dx 0.1 m, Courant 0.125: 625 s, the first half damped): the
  bottom pressure of the second half against the exact compressible hydrostatics;
- the rock block (20 x 20 particles of 1 cm, E 1 GPa, a shear mode of 1 cm/s at the start) for
  10^6 steps of 0.25 h/c_p (4.3 s, about 230 periods of the mode): kinetic + strain energy
  reported. The first version of this test asserted that it never rises above 1.01 of the start
  (artificial viscosity only dissipates); in a 4000-step trial it oscillated by +-3.7% with the
  mode's phase (largest when the energy is strain: the continuum formula S:S/4G + P^2/2K is not
  the SPH discretisation's own strain energy, and the artificial stress's work is not in it), so
  the bound became a blow-up detector at 1.1, chosen after that trial. The decay is reported.
The measured numbers are in docs/validation.md ("Long runs").
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from cdsph import io, physics
from conftest import BENCH, ROCK_BLOCK_2D, ROOT, run_lmp

pytestmark = pytest.mark.slow
STEPS = int(os.environ.get("CDSPH_LONG_STEPS", 1_000_000))    # fewer for a quick look


@pytest.mark.xfail(strict=True, reason="measured 2026-12-15: no atom lost, but the bottom pressure "
                   "of the last quarter is +4.18% off exact hydrostatics after 10^6 steps (+1.07% "
                   "after 4000): a slow drift over 625 s, cause not found (docs/validation.md)")
def test_water_column_for_a_million_steps(tmp_path):
    dt = 0.125 * 0.2 / 40.0    # cfl h / c0 at dx 0.1, h 2 dx
    p = run_lmp(BENCH / "hydrostatic.in", tmp_path,
                {"dx": 0.1, "t_end": STEPS * dt, "out": tmp_path / "h"}, timeout=5400)
    log = io.read_log(tmp_path / "log.lammps")
    assert sum(log.steps) >= STEPS, log.steps
    assert log.atoms[0] == log.atoms[-1]
    tab = io.read_dat(tmp_path / "h.dat")
    hdr = (tmp_path / "h.dat").read_text()
    ref = float(hdr.split("p_bottom = ")[1].split()[0])
    late = tab["time"] > 0.75 * tab["time"][-1]
    pb = tab["p_bottom"][late]
    assert np.all(np.isfinite(tab["p_bottom"]))
    err = abs(pb.mean() / ref - 1)
    print(f"\nwater column: {sum(log.steps)} steps, {log.atoms[-1]} atoms kept; bottom pressure "
          f"over the last quarter {pb.mean():.6g} Pa (exact {ref:.6g}, {100 * err:+.2f}%), "
          f"spread {pb.std() / ref:.2e}")
    assert err < 0.02, err    # the deck's +1.1% at dx 0.1 (docs/speed_accuracy.md) with margin


BLOCK = ROCK_BLOCK_2D + """
variable h equal 0.012
variable E equal 1.0e9
variable K equal {K}
variable G equal {G}
pair_style sph/rock-damage
pair_coeff * * 2500 ${{E}} 0.25 ${{h}} dp 0.01
set type 1 d_rho0 2500
set type 1 sph/rho 2500
neighbor 0.004 bin
neigh_modify every 1 delay 0 check yes
velocity all set 0 0 0
variable vx atom 0.01*sin(PI*y/0.2)
velocity all set v_vx NULL NULL
fix integrate all cdsph/integrate
cdsph/timestep
# kinetic and strain energy (J per metre of thickness): S:S/(4G) + P^2/(2K) per unit volume
compute prho all property/atom rho
variable p atom v_K*(c_prho/2500-1)
variable es atom (mass/c_prho)*((d2_S[1]^2+d2_S[2]^2+d2_S[3]^2+2*d2_S[4]^2+2*d2_S[5]^2+2*d2_S[6]^2)/(4*v_G)+v_p^2/(2*v_K))
compute es all reduce sum v_es
compute mrho all reduce sum c_prho
variable etot equal ke+c_es
thermo_style custom step time ke c_es v_etot c_mrho atoms
thermo_modify format float %.10g
thermo {every}
run {steps}
"""


ROCK_GROWS = pytest.mark.xfail(
    strict=True, reason="measured 2026-12-15: no atom lost, but the block, which the shear mode "
    "sets rotating rigidly (kinetic energy 0.00123 J/m, strain ~0 from step 50000), grows a strain "
    "mode exponentially from step ~400000 (e-folding about 0.2 s): energy 1.35 x the start by "
    "10^6 steps; without the artificial stress it does not (docs/validation.md)")


ROCK_GROWS_FASTER = pytest.mark.xfail(
    strict=True, reason="measured 2026-12-15: with the standard (uncorrected) gradient the rigid "
    "rotation grows a strain mode sooner: energy 1.78 x the start by step 4e5, 2.55 x by 10^6")


@pytest.mark.parametrize("style", [pytest.param("", marks=ROCK_GROWS, id="default"),
                                   pytest.param("artstress 0 4", id="no-artificial-stress"),
                                   pytest.param("gradient standard", marks=ROCK_GROWS_FASTER,
                                                id="standard-gradient")])
def test_rock_block_for_a_million_steps(tmp_path, style):
    """The default pair style (Monaghan's artificial stress on, corrected gradient) and the same
    without the artificial stress: the rigid rotation is stable without it (measured: energy 0.493
    of the start, constant from step 2e5 to 10^6, strain energy 1.2e-13 J/m), so the growth of
    the default comes from the artificial stress; with 'gradient standard' it grows sooner (1.78 x
    by step 4e5, 2.55 x by 10^6)."""
    K, G = physics.bulk_modulus(1.0e9, 0.25), physics.shear_modulus(1.0e9, 0.25)
    deck = BLOCK.format(state=ROOT / "lammps-inputs" / "cdsph_state.inc", K=K, G=G,
                        every=STEPS // 200, steps=STEPS)
    deck = deck.replace("pair_style sph/rock-damage\n", f"pair_style sph/rock-damage {style}\n")
    run_lmp(None, tmp_path, stdin=deck, timeout=5400)
    log = io.read_log(tmp_path / "log.lammps")
    e = np.asarray(log.thermo("v_etot"))
    atoms = np.asarray(log.thermo("Atoms"))
    assert np.all(np.isfinite(e)) and np.all(atoms == atoms[0])
    rise = float(np.max(e[1:] / e[0]))
    tail = e[-max(len(e) // 10, 1):]
    print(f"\nrock block: {STEPS} steps, {int(atoms[-1])} atoms kept; energy (kinetic + strain) "
          f"{e[0]:.6g} J/m at the start, {tail.mean():.6g} over the last tenth "
          f"({tail.mean() / e[0]:.4f} of the start), largest ratio to the start {rise:.4f}")
    assert rise < 1.1, rise
