"""Energy made when rock particles become DPs (issue 15, the flawed samples' account), and its two
sources, each with the option that removes it (docs/validation_rock.md, "Energy made at DP
creation"):

1. ``fix cdsph/integrate rock halfstep`` (the default, as fix sph) gives the force call a stress
   half a step behind the positions; a lagging restoring force feeds the fast modes at the rate
   omega^2 dt/2, which a sudden release (a DP's switch) excites. ``rock leapfrog`` advances rho
   and S a whole step inside the force call from the half-step velocity (Wilkins).
2. ``pair sph/dp-contact`` (the paper's Eq. 10) measures the overlap from the lattice distance d0:
   a DP made where its neighbours are closer than d0 starts with a spring force k_n (d0 - d) that
   its broken particle did not carry, and is shot out (4 m/s in the dry flawed sample, measured
   with a dump). ``start unloaded`` starts each contact at the distance of its first touch.

Tolerances: the conserved cases are measured at 0.05% (patch) and 0.3% (flawed sample) of the
energy they hold or the work done (0.31% for the sample), their bounds 0.5% and 1% (the issue's
2% balance with a margin); the cases that make energy are asserted beyond 5% and 20% of it (measured 10.5% and
2,800%), so that each test also shows that the mechanism is there without its option. All the
bounds were set after these measurements: the conserved cases' at 10x (patch) and 3x (sample) the
measured error, the others at a half (patch) and below a hundredth (sample) of the measured gain.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from cdsph import io
from conftest import BENCH, ROOT, assert_lammps_error, error_box, run_lmp

_spec = importlib.util.spec_from_file_location("dp_patch_energy",
                                               ROOT / "bench" / "dp_patch_energy.py")
PATCH = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(PATCH)
STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"


def patch_gain(tmp_path, case, update, steps=3000):
    """The total energy's gain over its start in bench/dp_patch_energy.py's periodic block."""
    patch, contact = PATCH.CASES[case]
    deck = PATCH.DECK.format(state=STATE, patch=patch, contact=contact, safety=1, rock="",
                             integ=f"rock {update}", steps=steps)
    d = tmp_path / f"{case}-{update}"
    run_lmp(None, d, stdin=deck)
    e = io.read_log(d / "log.lammps").thermo("v_etot")
    return (e[-1] - e[0]) / e[0]


@pytest.mark.parametrize("case", ["dp", "ip"])
def test_leapfrog_keeps_the_energy_of_a_sudden_release(tmp_path, case):
    """16 particles of a pre-stressed periodic block (-10 / -3.3 MPa) made DPs (or unloaded IPs)
    at t = 0, 3000 steps with no external work: with the leapfrog update the total energy
    (kinetic, strain, springs, viscous dissipation minus the artificial stress's work) stays
    within 0.5% of its 1,795 J/m (measured -0.05% / +0.03%); with the half step it grows (DPs:
    +10.5%, bench/dp_patch_energy.py; asserted > 5%; the IP release +2.3%, asserted > 1%)."""
    lf = patch_gain(tmp_path, case, "leapfrog")
    hs = patch_gain(tmp_path, case, "halfstep")
    assert abs(lf) < 0.005, lf
    assert hs > (0.05 if case == "dp" else 0.01), hs


CONTACT_BLOCK = """
units si
dimension 2
atom_style sph
boundary p p p
atom_modify map array
newton on
region box block $(-5*{a}) $(5*{a}) $(-5*{a}) $(5*{a}) -0.5 0.5 units box
create_box 1 box
lattice sq {a} origin 0.5 0.5 0.0
create_atoms 1 box
mass 1 0.25
include {state}
set type 1 i_phase 1
set type 1 d_rho0 2500
set type 1 sph/rho 2500
region one sphere $(0.5*{a}) $(0.5*{a}) 0 {half} units box
group one region one
set group one i_phase 2
pair_style hybrid/overlay sph/rock-damage sph/dp-contact start {start}
pair_coeff * * sph/rock-damage 2500 1.0e9 0.25 0.012 dp 0.01
pair_coeff * * sph/dp-contact 2.5e8 2.5e8 0.7 0.01
fix integrate all cdsph/integrate
compute ct all pair sph/dp-contact
thermo_style custom step c_ct
thermo_modify format float %.15g
run {steps}
"""


@pytest.mark.parametrize("start", ["overlap", "unloaded"])
def test_contact_start(tmp_path, start):
    """A DP in a lattice squeezed to a = 0.995 d0 (d0 = dx = 1 cm, k_n = 2.5e8 N/m): with the
    paper's overlap its four contacts start with 4 x k_n (d0 - a)^2 / 2 = 1.25 J/m of spring
    energy at once (closed form, to 1e-9); with 'start unloaded' they start with none, and
    after 10 steps at rest (uniform stress: no motion) still hold none (1e-12 J/m)."""
    a = 0.995 * 0.01
    for steps in ((0,) if start == "overlap" else (0, 10)):
        d = tmp_path / f"{start}{steps}"
        run_lmp(None, d, stdin=CONTACT_BLOCK.format(a=a, state=STATE, half=0.4 * a, start=start,
                                                    steps=steps))
        e = io.read_log(d / "log.lammps").thermo("c_ct")[-1]
        if start == "overlap":
            expect = 4 * 0.5 * 2.5e8 * (0.01 - a) ** 2
            assert abs(e / expect - 1) < 1e-9, (e, expect)
        else:
            assert abs(e) < 1e-12, e


def flawed(tmp_path, name, extra, np_=1):
    d = tmp_path / name
    run_lmp(BENCH / "hydrofrac_intact.in", d,
            {"fracture": "softening", "flaw": "dry", "out": d / "o", **extra}, np=np_)
    return io.read_dat(d / "o.dat")


def test_flawed_sample_keeps_its_energy_account(tmp_path):
    """The dry double-flaw sample in mode softening (hydrofrac_intact.in -var fracture softening
    -var flaw dry, dx 2 mm, 2 ms: cracks from the flaw tips, about 320 broken particles, many
    of them DPs) with the deck's defaults for softening (leapfrog, unloaded contacts): the
    platens' work equals the strain, kinetic, fracture, viscous, plastic and contact terms
    within 1% of the work at every row (measured at most 0.31%). With the paper's contact start
    and the half step the DPs run away (residual -21,300 J/m against 761 J/m of work at 2 ms;
    asserted beyond 20% of the work)."""
    new = flawed(tmp_path, "new", {})
    work = new["work"]
    late = work > 0.2 * work[-1]
    assert np.all(np.abs(new["energy_residual"][late]) < 0.01 * work[late]), \
        np.abs(new["energy_residual"][late] / work[late]).max()
    assert new["broken"][-1] > 100 and new["contact_normal_energy"].max() > 0    # DPs in contact
    old = flawed(tmp_path, "old", {"rock_update": "halfstep", "contact_start": "overlap"})
    assert old["energy_residual"][-1] < -0.2 * old["work"][-1]


RATTLE = CONTACT_BLOCK.replace("fix integrate all cdsph/integrate\n",
                               "fix integrate all cdsph/integrate rock leapfrog\n"
                               "velocity one set 3.0 1.0 0 units box\n")
DUMP = ("write_dump all custom {d}/end.dump id x y vx vy d2_S[1] d2_S[2] modify sort id format "
        "float %.17g\n")
RESUME = """
units si
dimension 2
atom_style sph
atom_modify map array
read_restart {d}/mid.restart
include {state}
pair_coeff * * sph/rock-damage 2500 1.0e9 0.25 0.012 dp 0.01
pair_coeff * * sph/dp-contact 2.5e8 2.5e8 0.7 0.01
fix integrate all cdsph/integrate rock leapfrog
run 300
"""


def test_leapfrog_and_unloaded_contacts_same_on_ranks_and_across_restart(tmp_path):
    """The squeezed block (a = 0.995 d0) of test_contact_start with its DP thrown at 3.2 m/s
    into its neighbours (contacts that start at d_1 = a, then compress and open), 600 steps of
    the leapfrog: on 3 ranks and split at step 300 by write_restart / read_restart (d_1 is the
    contact history's fourth value, in the restart file) the final state agrees with one rank
    in one run to 1e-12 of each field's scale (measured: see the assertion message). Losing d_1
    at the restart would restart each contact at its current distance: the DP's contacts
    differ by their compression, 1e-4 of d0 and more (by hand: 3.2 m/s over a few steps)."""
    base = RATTLE.format(a=0.995 * 0.01, state=STATE, half=0.4 * 0.995 * 0.01,
                         start="unloaded", steps=600)
    one = base.replace("run 600\n", "run 600\n" + DUMP.format(d=tmp_path / "one"))
    three = base.replace("run 600\n", "run 600\n" + DUMP.format(d=tmp_path / "three"))
    mid = base.replace("run 600\n", f"run 300\nwrite_restart {tmp_path}/mid.restart\n")
    resume = RESUME.format(d=tmp_path, state=STATE) + DUMP.format(d=tmp_path / "res")
    run_lmp(None, tmp_path / "one", stdin=one)
    run_lmp(None, tmp_path / "three", stdin=three, np=3)
    run_lmp(None, tmp_path / "mid", stdin=mid)
    p = run_lmp(None, tmp_path / "res", stdin=resume)
    assert "start unloaded" in p.stdout or "start unloaded" in (tmp_path / "res" / "log.lammps").read_text()
    a = io.read_dump(tmp_path / "one" / "end.dump")[-1]
    moved = np.hypot(a["vx"], a["vy"]).max()
    assert moved > 0.5    # the DP's throw went into the block
    for other in ("three", "res"):
        o = io.read_dump(tmp_path / other / "end.dump")[-1]
        for col in ("x", "y", "vx", "vy", "d2_S[1]", "d2_S[2]"):
            scale = max(np.abs(a[col]).max(), 1e-30)
            diff = np.abs(a[col] - o[col]).max() / scale
            assert diff < 1e-12, (other, col, diff)


def test_bad_start_change_after_a_run(tmp_path):
    """The contact history's size is fixed when its fix exists: switching 'start' on the same
    pair style between runs is refused with a message naming the command and what to do."""
    deck = (error_box(2) + "fix state all property/atom i_phase ghost yes\n"
            "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01\n"
            "create_atoms 1 single 0.5 0.5 0\nmass * 1\nset type 1 i_phase 2\nrun 0\n"
            "pair_style sph/dp-contact start unloaded\nrun 0")
    assert_lammps_error(tmp_path, deck, "Pair style sph/dp-contact start: cannot change from "
                        "'overlap' to 'unloaded' after a run")


def test_bad_neighbors_change_after_a_run(tmp_path):
    """The contact history belongs to the list it was kept on (issue 16's contact list): switching
    'neighbors' on the same pair style between runs is refused as 'start' is."""
    deck = (error_box(2) + "fix state all property/atom i_phase ghost yes\n"
            "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01\n"
            "create_atoms 1 single 0.5 0.5 0\nmass * 1\nset type 1 i_phase 2\nrun 0\n"
            "pair_style sph/dp-contact neighbors all\nrun 0")
    assert_lammps_error(tmp_path, deck, "Pair style sph/dp-contact neighbors: cannot change from "
                        "'contact' to 'all' after a run")


def test_contact_list_warns_about_late_builds(tmp_path):
    """The contact list holds the pairs within d0 + skin at a build, so it is complete only while
    LAMMPS rebuilds before an atom has moved half the skin: with neigh_modify every 2 the style
    warns, naming the settings and the two remedies; with LAMMPS' defaults it does not."""
    base = (error_box(2) + "fix state all property/atom i_phase ghost yes\n"
            "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01\n"
            "create_atoms 1 single 0.5 0.5 0\nmass * 1\nset type 1 i_phase 2\n")
    quiet = run_lmp(None, tmp_path / "quiet", stdin=base + "run 0\n")
    loud = run_lmp(None, tmp_path / "loud", stdin=base + "neigh_modify every 2\nrun 0\n")
    msg = ("Pair style sph/dp-contact neighbors contact: with neigh_modify every 2 delay 0 check "
           "yes atoms may move")
    assert msg not in quiet.stdout
    assert msg in loud.stdout.replace("\n", " ")
