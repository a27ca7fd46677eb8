"""Rock benchmarks of issue 3: the oscillating plate against thin-plate theory, the intact
(Weibull) UCS sample with its calibrated parameters, the servo mode of fix cdsph/load against
plane-strain elasticity, DPs dropping out of the kernel sums, and rank agreement after cracking."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import calibration, io, launch, rock

from conftest import BENCH, ROCK_BLOCK_2D, ROOT, SPH_2D, run_lmp

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"


# ---------------------------------------------------------------------------- oscillating plate

@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    d = tmp_path_factory.mktemp("plate")
    run_lmp(BENCH / "oscillating_plate.in", d, {"out": d / "plate", "dx": 0.002})
    return io.read_dat(d / "plate.dat")


def test_plate_period_is_thin_plate_theory(plate):
    """The deck at H/10 (dx 2 mm, vf = 0.01, 0.4 s = 1.6 periods; its default is H/20, see
    test_plate_within_3_percent). Thin-plate theory: 0.2541 s. Measured +5.8% at H/10 and +2.4% at
    H/20 with the excess artificial stress (bench/plate_convergence.py): the error halves or better
    per refinement, as the surface rows' missing neighbours (first order in dx/H) predict. 8% holds
    the H/10 value with room for timing noise of the zero crossings (0.3%) and would catch a return
    to Monaghan's form (+9.9%)."""
    T = plate.header_value("period")
    assert abs(T / rock.plate_theory() - 1) < 1e-4    # the deck prints the theory we test against
    o = rock.oscillation(plate["time"], plate["tip_y"])
    assert o.nperiods >= 1.0
    assert 0.0 < o.period / T - 1 < 0.08, o
    # a soft plate swings further: amplitude vf c0 / omega_SPH, so within 10% of the linear
    # theory's 23.06 mm at +6% period
    assert abs(o.amplitude / plate.header_value("vf*c0/omega") - 1) < 0.10, o


def test_excess_artificial_stress_removes_lattice_softening(plate, tmp_path):
    """Monaghan's f^n is 1 at the lattice spacing, so his artificial stress adds -eps*phi*sigma
    to the resolved tensile stress (phi = 0.504 for the cubic kernel at h = 1.2 dx,
    rock.artificial_stress_lattice_fraction): 15% softer in tension at eps 0.3, +4.3% on the period
    by the bimodular-beam formula (rock.bimodular_period_shift). The excess form max(f^n - 1, 0)
    removes that part; at H/10 the two differ by 4.1 points (+9.9% vs +5.8%). The bound is 70%
    of the prediction (2.9 points): more than the 0.3% crossing-time noise, and the surface rows
    also differ a little between the two forms."""
    phi = rock.artificial_stress_lattice_fraction(1.2, 4.0)
    assert abs(phi - 0.504) < 0.001
    predicted = rock.bimodular_period_shift(1.0 - 0.3 * phi)
    assert abs(predicted - 0.042) < 0.001
    run_lmp(BENCH / "oscillating_plate.in", tmp_path, {"out": tmp_path / "m", "dx": 0.002,
                                                      "t_end": 0.3, "art": 0.3,
                                                      "artform": "monaghan"})
    tab = io.read_dat(tmp_path / "m.dat")
    T = rock.plate_theory()
    err_monaghan = rock.oscillation(tab["time"], tab["tip_y"]).period / T - 1
    err_excess = rock.oscillation(plate["time"], plate["tip_y"]).period / T - 1
    assert err_monaghan - err_excess > 0.7 * predicted, (err_monaghan, err_excess, predicted)


@pytest.mark.slow
def test_plate_within_3_percent(tmp_path):
    """The deck's default H/20 (4080 particles, about 3.5 minutes on one core): issue 3's target,
    the period within 3% of thin-plate theory (measured +2.4%; Timoshenko's shear and rotary
    inertia alone add 0.7% for H/L = 0.1, so 3% leaves under 2 points for the SPH error)."""
    run_lmp(BENCH / "oscillating_plate.in", tmp_path, {"out": tmp_path / "p", "t_end": 0.3})
    tab = io.read_dat(tmp_path / "p.dat")
    o = rock.oscillation(tab["time"], tab["tip_y"])
    assert 0.0 < o.period / tab.header_value("period") - 1 < 0.03, o


def test_plate_stays_bounded(plate):
    """No tensile instability: with artificial stress the plate oscillates without blowing up;
    the swing does not grow (energy is not created)."""
    o = rock.oscillation(plate["time"], plate["tip_y"])
    assert o.decay <= 1.02, o


# ---------------------------------------------------------------------------- servo loading

SERVO = SPH_2D + """variable dx equal 0.002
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
region corner union 4 c1 c2 c3 c4 units box
group corner region corner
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
    = 1.237e-3 and eps_x = 0.171e-3 (compression positive). Measured: 9.94 and 5.02 MPa, eps_y
    -3.0%, eps_x 0.210e-3. Tolerances: stresses within 3% of target once stopped (tol 1% plus the
    stress waves left when a face stops); eps_y within 8% (a 20-particle sample with truncated
    kernels at its faces); eps_x, a difference of two nearly equal terms, within 5% of eps_y."""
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
    assert abs(-dxt[-1] / W - ex) < 0.05 * ey, (-dxt[-1] / W, ex)


# ---------------------------------------------------------------------------- intact UCS sample

@pytest.fixture(scope="module")
def intact(tmp_path_factory):
    d = tmp_path_factory.mktemp("intact")
    tabs = {}
    for n in (1, 2, 3):
        run_lmp(BENCH / "ucs_intact.in", d / f"np{n}", {"out": d / f"np{n}", "dt_out": 1e-6}, np=n)
        tabs[n] = io.read_dat(d / f"np{n}.dat")
    return tabs


def test_intact_sample_reproduces_paper(intact):
    """ucs_intact.in with its calibrated defaults (cdsph calibrate, docs/validation_rock.md) gives
    the paper's intact apparent modulus 6.12 GPa and UCS 17.6 MPa within 2% (issue 3's target;
    calibrated to 1%: +0.06% and -0.38% measured). Cracks appear before the peak, tensile ones
    outnumber shear ones in this brittle, frictionless-platen sample, and the sample loses its
    strength after the peak (no DP contact yet: issue 4)."""
    r = rock.stress_strain(intact[1])
    assert abs(r.modulus / 6.12e9 - 1) < 0.02, r
    assert abs(r.ucs / 17.6e6 - 1) < 0.02, r
    assert sum(r.cracks_at_peak) > 0
    assert r.cracks_tensile > r.cracks_shear
    assert r.post_peak_drop > 0.5
    for c in ("cracks_tensile", "cracks_shear"):
        assert np.all(np.diff(intact[1][c]) >= 0)


def test_intact_ranks_agree(intact):
    """1, 2 and 3 ranks: to round-off (1e-10 of the peak stress) before the first crack; after it,
    a threshold decision can flip on round-off and then cascade, so the stated tolerance there is
    0.5% on the UCS and 2% on the final crack counts (measured: stress within 6e-12 of the
    peak, identical crack counts)."""
    a = intact[1]
    cracks = a["cracks_tensile"] + a["cracks_shear"]
    k = int(np.argmax(cracks > 0))
    assert 10 < k < len(cracks) - 10
    peak = a["stress"].max()
    for n in (2, 3):
        b = intact[n]
        assert len(b["stress"]) == len(a["stress"])
        assert np.abs(a["stress"][:k] - b["stress"][:k]).max() < 1e-10 * peak, n
        assert abs(b["stress"].max() / peak - 1) < 0.005, n
        for c in ("cracks_tensile", "cracks_shear"):
            assert abs(b[c][-1] - a[c][-1]) <= 0.02 * max(a[c][-1], 1), (n, c)


def test_calibrate_reaches_targets(tmp_path):
    """cdsph calibrate on the intact sample at its default dx = 2 mm, from Table 1 (E 6 GPa,
    c 50 MPa, sigma_t 23 MPa): it converges to the targets within its 1% tolerance (2 runs
    measured), and a fresh run of the deck with the reported parameters reproduces them
    within 2% (issue 3's target). Without the platen ramp (-var ramp 0) the UCS jumps by 5-8%
    between nearby strengths (the crack cascade moves to the next stress-wave crest) and no
    strength reaches 2%; then the calibration reports its best run as not converged."""
    cal = calibration.calibrate(BENCH / "ucs_intact.in", 6.12e9, 17.6e6, tmp_path, max_iter=10)
    assert cal.converged, cal.history
    assert cal.c < 50e6 / 3    # the Table 1 strengths are far too high for the paper's response
    assert abs(cal.sigt / cal.c - 23.0 / 50.0) < 1e-9    # one strength factor for both
    tab = launch.run_deck(BENCH / "ucs_intact.in", tmp_path / "check",
                        {"E": cal.E, "c": cal.c, "sigt": cal.sigt, "dt_out": 1e-6})
    r = rock.stress_strain(tab)
    assert abs(r.modulus / 6.12e9 - 1) < 0.02 and abs(r.ucs / 17.6e6 - 1) < 0.02, r


# ---------------------------------------------------------------------------- DPs drop out

DROP = ROCK_BLOCK_2D + """
set type 1 sph/rho 2500
set type 1 d_rho0 2500
velocity all create 1.0e20 4928459 mom yes rot no dist gaussian loop geom
variable rr atom 2500*(1.0+0.001*sin(37*x+11*y))
set type 1 sph/rho v_rr
variable sx atom 1e6*sin(13*x)*cos(7*y)
set type 1 d2_S[1] v_sx
set type 1 d2_S[4] v_sx
{mod}
pair_style sph/rock-damage kernel cubic artstress 0.3 4 gradient {grad}
pair_coeff * * 2500 1e9 0.25 0.024 dp 0.01
fix integrate all cdsph/integrate
run 0
write_dump all custom {out} id fx fy d2_dS[1] d2_dS[4] modify sort id format float %.16g
"""


@pytest.mark.parametrize("grad", ["standard", "corrected"])
def test_dp_never_contributes_kernel_terms(tmp_path, grad):
    """A DP (phase 2) in a stressed, moving block: every other particle's force and stress rate
    equal those of the same block with that particle deleted (psi = 0 to all its kernel
    neighbours, Eqs. 7-8), to round-off; and the DP itself gets no rock force."""
    outs = {}
    for name, mod in [("dp", "set atom 221 i_phase 2"), ("ip", ""),
                      ("del", "group gone id 221\ndelete_atoms group gone compress no")]:
        d = tmp_path / name
        d.mkdir()
        (d / "in").write_text(DROP.format(state=STATE, mod=mod, grad=grad, out=d / "o.dump"))
        run_lmp(d / "in", d)
        outs[name] = io.read_dump(d / "o.dump")[-1]
    a, b = outs["dp"], outs["del"]
    keep = a["id"] != 221
    assert np.array_equal(a["id"][keep], b["id"])
    k = a["id"] == 221
    assert np.all(a["fx"][k] == 0) and np.all(a["fy"][k] == 0)
    for c in ("fx", "fy", "d2_dS[1]", "d2_dS[4]"):
        scale = np.abs(b[c]).max()
        assert scale > 0
        assert np.abs(a[c][keep] - b[c]).max() < 1e-10 * scale, c
        # and as an intact particle it does change its neighbours (the test can fail)
        assert np.abs(outs["ip"][c][keep] - b[c]).max() > 1e-4 * scale, c
