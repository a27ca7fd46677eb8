"""Rock benchmarks of issue 3: the oscillating plate against thin-plate theory, the intact
(Weibull) UCS sample with its calibrated parameters, the servo mode of fix cdsph/load against
plane-strain elasticity, DPs dropping out of the kernel sums, and rank agreement after cracking."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import io, rock

from conftest import BENCH, ROOT, run_lmp

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"


# ---------------------------------------------------------------------------- oscillating plate

@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    d = tmp_path_factory.mktemp("plate")
    run_lmp(BENCH / "oscillating_plate.in", d, {"out": d / "plate"})
    return io.read_dat(d / "plate.dat")


def test_plate_period_is_thin_plate_theory(plate):
    """Default deck (dx = H/10, vf = 0.01, 0.4 s): the period from the tip's zero crossings is within
    3% of thin-plate theory, 0.2541 s (issue 3's target). Thin-plate theory is itself low for
    H/L = 0.1: Timoshenko's shear and rotary-inertia corrections lengthen the period by about
    (kH)^2 (1 + E'/(kappa G)) / 24 = 0.7%, and the clamp is not perfectly rigid, so a correct
    run sits slightly above theory; the resolution study (docs/validation_rock.md) shows the value
    at this dx."""
    T = plate.header_value("period")
    assert abs(T / rock.plate_theory() - 1) < 1e-4    # the deck prints the theory we test against
    o = rock.oscillation(plate["time"], plate["tip_y"])
    assert o.nperiods >= 1.0
    assert abs(o.period / T - 1) < 0.03, o
    # the linear theory's amplitude vf c0 / omega = 23.06 mm; artificial viscosity may damp it a
    # little, nonlinearity and the clamp change it a little: within 15%
    assert abs(o.amplitude / plate.header_value("vf*c0/omega") - 1) < 0.15, o


def test_plate_stays_bounded(plate):
    """No tensile instability: with artificial stress the plate oscillates without blowing up;
    the swing does not grow (energy is not created)."""
    o = rock.oscillation(plate["time"], plate["tip_y"])
    assert o.decay <= 1.02, o


# ---------------------------------------------------------------------------- servo loading

SERVO = """
units si
dimension 2
atom_style sph
boundary f f p
atom_modify map array
newton on
variable dx equal 0.002
variable W equal 0.04
variable h equal 1.2*${{dx}}
variable pt equal 3*${{dx}}
region box block -0.02 0.07 -0.02 0.07 -0.5 0.5 units box
create_box 1 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region all block -${{pt}} $(v_W+v_pt) -${{pt}} $(v_W+v_pt) INF INF units box
create_atoms 1 region all
# corners removed: each platen is one side of the square
region c1 block INF 0 INF 0 INF INF units box
region c2 block ${{W}} INF INF 0 INF INF units box
region c3 block INF 0 ${{W}} INF INF INF units box
region c4 block ${{W}} INF ${{W}} INF INF INF units box
group corner region c1 c2 c3 c4
delete_atoms group corner
mass 1 $(2650*v_dx^2)
reset_atoms id sort yes
region bot block 0 ${{W}} INF 0 INF INF units box
region top block 0 ${{W}} ${{W}} INF INF INF units box
region lft block INF 0 0 ${{W}} INF INF units box
region rgt block ${{W}} INF 0 ${{W}} INF INF units box
group bot region bot
group top region top
group lft region lft
group rgt region rgt
neighbor $(0.3*v_h) bin
neigh_modify every 1 delay 0 check yes
include {state}
set type 1 i_phase 1
set type 1 sph/rho 2650
set type 1 d_rho0 2650
pair_style sph/rock-damage kernel cubic artstress 0.3 4
pair_coeff * * 2650 6.0e9 0.28 ${{h}} dp ${{dx}}
fix integrate all cdsph/integrate
fix lbot bot cdsph/load velocity 0 0 0 normal y - area ${{W}} tangential free
fix llft lft cdsph/load velocity 0 0 0 normal x - area ${{W}} tangential free
fix ltop top cdsph/load servo y + target 10e6 gain 0.5 vmax 0.5 area ${{W}} tol 0.01 hold 200 tangential free
fix lrgt rgt cdsph/load servo x + target 5e6 gain 0.25 vmax 0.5 area ${{W}} tol 0.01 hold 200 tangential free
variable dt equal 0.25*${{h}}/sqrt((6e9/(3*(1-0.56))+4/3*6e9/2.56)/2650)
timestep ${{dt}}
thermo_style custom step time f_ltop[1] f_ltop[2] f_ltop[3] f_lrgt[1] f_lrgt[2] f_lrgt[3] f_lbot f_llft
thermo 10
run 6000
"""


def test_servo_reaches_target_then_holds_and_stops(tmp_path):
    """Biaxial servo on a 40 x 40 mm plane-strain square (issue 3: 10 MPa vertical, 5 MPa lateral):
    both faces reach their target, stop for good, and the opposite fixed faces carry the same stress.
    The face travels are the plane-strain elastic strains: eps_y = ((1-nu^2) s_y - nu(1+nu) s_x)/E
    = 1.237e-3 and eps_x = 0.171e-3 (compression positive). Tolerances: stresses within 3% of target
    once stopped (tol 1% plus the stress waves left when a face stops); the vertical strain within
    8% (the kernel-truncated particles at the faces make a 2 mm sample softer: -5.3% in the UCS
    slope test); the small lateral strain, a difference of two nearly equal terms, within 25%."""
    (tmp_path / "in").write_text(SERVO.format(state=STATE))
    run_lmp(tmp_path / "in", tmp_path)
    th = io.read_log(tmp_path / "log.lammps").runs[-1]
    sy, dy, vy = th["f_ltop[1]"], th["f_ltop[2]"], th["f_ltop[3]"]
    sx, dxt, vx = th["f_lrgt[1]"], th["f_lrgt[2]"], th["f_lrgt[3]"]
    # stopped for good before the end, and the velocity stays zero afterwards
    for v in (vy, vx):
        k = np.nonzero(v != 0.0)[0]
        assert len(k) and k[-1] < len(v) - 100, "servo never stopped"
        assert np.all(v[k[-1] + 1:] == 0.0)
    last = slice(len(sy) - 100, None)
    assert abs(sy[last].mean() / 10e6 - 1) < 0.03, sy[last].mean()
    assert abs(sx[last].mean() / 5e6 - 1) < 0.03, sx[last].mean()
    # equilibrium: the fixed faces carry the same load
    assert abs(th["f_lbot"][last].mean() / sy[last].mean() - 1) < 0.03
    assert abs(th["f_llft"][last].mean() / sx[last].mean() - 1) < 0.03
    E, nu, W = 6.0e9, 0.28, 0.04
    ey = ((1 - nu ** 2) * 10e6 - nu * (1 + nu) * 5e6) / E
    ex = ((1 - nu ** 2) * 5e6 - nu * (1 + nu) * 10e6) / E
    assert abs(-dy[-1] / W / ey - 1) < 0.08, -dy[-1] / W / ey
    assert abs(-dxt[-1] / W / ex - 1) < 0.25, -dxt[-1] / W / ex
