"""Issue 4: pair sph/dp-contact. A block sliding on a 60 degree plate against Coulomb's law, the
stick case, a DP particle's rebound against the linear spring-dashpot, momentum in a two-body
collision, 1/2/3 ranks with the block crossing subdomains, restart with the shear history, and
the error messages."""

from __future__ import annotations

import re

import numpy as np
import pytest

from cdsph import contact, io

from conftest import BENCH, ROOT, SPH_2D, assert_lammps_error, error_box, run_lmp

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"


@pytest.fixture(scope="module")
def slide_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("slide")
    run_lmp(BENCH / "sliding_block.in", d, {"out": d / "s"})
    return io.read_dat(d / "s.dat")


def test_sliding_velocity_is_coulomb(slide_run):
    """Default deck: 0.1 m gypsum block, 60 degrees, mu 0.2, 0.3 s (0.34 m of travel), dx = 1 cm
    (side/10, the coarsest spacing that meets both bounds: docs/speed_accuracy.md).
    Coulomb: v = g (sin 60 - 0.2 cos 60) t = 7.515 t. Issue 4's target: within 1% while sliding.
    Measured: fitted acceleration -0.29%, max |v - a t|/(a t) 0.54% from t = 0.05 s (before that
    the block is still settling onto its contact springs, 0.05 s is 150 contact periods); at
    dx = 5 mm -0.25% and 0.43%."""
    s = contact.slide(slide_run, 60.0, 0.2, t_min=0.05)
    assert abs(s.acceleration_error) < 0.01, s
    assert s.max_rel_error < 0.01, s
    # the block really travelled: s = a t^2/2 within 1%
    assert abs(s.travel / (0.5 * s.analytic * slide_run["time"][-1] ** 2) - 1) < 0.01, s


def test_stick_case_holds(tmp_path):
    """8 degrees, tan 8 = 0.141 < mu = 0.2: the block must stay. Measured: 0.22 mm of start-up slip
    while it settles onto the plate (its shear springs load from zero), then 0.34 um of creep
    over 0.2 s and speeds below 0.4 mm/s. Bounds: settled creep under 5 um (1e-3 dx), speed under
    2 mm/s (a frictionless block would be at 0.14 m/s by 0.1 s), total slip under dx/10."""
    run_lmp(BENCH / "sliding_block_stick.in", tmp_path, {"out": tmp_path / "st"})
    st = contact.stick(io.read_dat(tmp_path / "st.dat"), t_settle=0.1)
    assert st.late_travel < 5e-6, st
    assert st.late_speed < 2e-3, st
    assert st.travel < 5e-4, st


# ck: the contact step as a fraction of sqrt(m/k_n) (m: the dropped particle on a fixed floor).
# cdsph/timestep's rule takes 0.2 sqrt(m_eff/k_n) with m_eff = m/2 (the body's own type pair could
# touch), so safety = ck / 0.2 * sqrt(2) gives dt = ck sqrt(m/k_n)
@pytest.mark.parametrize("zeta,ck,tol", [(0.0, 0.05, 0.001), (0.2, 0.025, 0.01)])
def test_particle_rebound_is_spring_dashpot(tmp_path, zeta, ck, tol):
    """One DP dropped 5 cm onto one floor particle: its restitution coefficient is that of a
    linear spring-dashpot that cannot pull (solve_ivp reference in cdsph.contact; 0.5717 at zeta 0.2,
    against exp(-pi zeta/sqrt(1-zeta^2)) = 0.527 for a dashpot that could). Undamped, energy
    is conserved: measured e = 1.0001 at ck = 0.05 (the step error falls as dt^2: 0.9987 at the
    deck's default step). Damped: -0.4% at ck = 0.025; the dashpot's force jump at first touch
    gives errors of a percent that do not fall smoothly with dt (measured -1.8%, -0.15%, -0.9%,
    -0.4% at ck 0.16, 0.1, 0.05, 0.025), and gravity during the 0.3 ms contact shifts e by about
    0.3%: 1% is the bound."""
    run_lmp(BENCH / "drop_block.in", tmp_path, {"out": tmp_path / "d", "body": "particle",
                                               "kn": 4e6, "damp": zeta,
                                               "safety": ck / 0.2 * 2 ** 0.5})
    r = contact.rebound(io.read_dat(tmp_path / "d.dat"))
    ref = contact.restitution_linear_dashpot(zeta)
    assert abs(r.restitution / ref - 1) < tol, (r, ref)


def test_block_drop_creates_no_energy(tmp_path):
    """An elastic IP block dropped onto the floor: kinetic plus potential energy can only lose to
    strain energy and artificial viscosity, so it never exceeds its start (measured: never above
    it by more than 2e-13 relative), and the block does bounce (apex 84% of the drop: the rest
    rings in the block)."""
    run_lmp(BENCH / "drop_block.in", tmp_path, {"out": tmp_path / "b"})
    r = contact.rebound(io.read_dat(tmp_path / "b.dat"))
    assert r.energy_max_gain < 1e-6, r
    assert 0.5 < r.apex / r.drop < 1.0, r


COLLIDE = SPH_2D + """region box block -0.3 0.3 -0.3 0.3 -0.5 0.5 units box
create_box 2 box
lattice sq 0.01 origin 0.5 0.5 0.0
region a block -0.12 -0.02 -0.05 0.05 INF INF units box
region b block 0.005 0.085 -0.02 0.08 INF INF units box
create_atoms 1 region a
create_atoms 2 region b
mass 1 0.25
mass 2 0.25
reset_atoms id sort yes
group a type 1
group b type 2
include {state}
set type 1 i_phase 1
set type 2 i_phase 2
set group all sph/rho 2500
set group all d_rho0 2500
set group all d_wfac 1.0
neighbor 0.004 bin
neigh_modify every 1 delay 0 check yes
pair_style hybrid/overlay sph/rock-damage sph/dp-contact
pair_coeff 1 1 sph/rock-damage 2500 1e8 0.25 0.012 dp 0.01
pair_coeff * * sph/dp-contact 1e7 5e6 0.3 0.01 damp 0.1
fix integrate all cdsph/integrate
velocity a set 2.0 0.3 0 units box
velocity b set -1.0 0 0 units box
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
thermo_style custom step v_px v_py
thermo_modify format float %.17g
timestep 2e-6
run 0
print "P0 $(v_px:%.17g) $(v_py:%.17g)"
run 15000
print "P1 $(v_px:%.17g) $(v_py:%.17g)"
print "PB $(mass(b)*vcm(b,x):%.17g) $(mass(b)*vcm(b,y):%.17g)"
"""


def test_collision_conserves_momentum(tmp_path):
    """An elastic IP block hits a loose assembly of DPs obliquely (normal springs, damping,
    friction with shear history, DP-DP contacts): every contact force acts equal and opposite,
    so the total momentum after 30 ms equals the initial one to round-off (1e-12 of |p|)."""
    p = run_lmp(None, tmp_path, stdin=COLLIDE.format(state=STATE))
    p0 = np.array(re.search(r"^P0 (\S+) (\S+)", p.stdout, re.M).groups(), float)
    p1 = np.array(re.search(r"^P1 (\S+) (\S+)", p.stdout, re.M).groups(), float)
    assert np.abs(p1 - p0).max() < 1e-12 * np.abs(p0).max(), (p0, p1)
    # the bodies did meet: the DPs (starting at -1 m/s, 90 of 0.25 kg: -22.5 kg m/s in x, 0 in y;
    # measured +24.8 and +2.8 after the collision)
    # took x momentum from the block and, through the oblique contact and friction, y momentum
    pb = np.array(re.search(r"^PB (\S+) (\S+)", p.stdout, re.M).groups(), float)
    assert pb[0] > -22.5 + 1.0 and abs(pb[1]) > 0.1, pb


@pytest.mark.parametrize("np_,procs", [(2, "1 2 1"), (3, "3 1 1")])
def test_ranks_agree_while_crossing(tmp_path, np_, procs):
    """The sliding block on 1 rank and on 2 (cut in y at -0.15 m) or 3 ranks (cut in x at
    0.167 m): it crosses the cut mid-slide, its contacts migrate with their shear history, and the
    trajectories agree to round-off (measured 1e-13 m/s)."""
    run_lmp(BENCH / "sliding_block.in", tmp_path / "1", {"out": tmp_path / "r1", "t_end": 0.2,
                                                        "procs": "1 1 1"})
    run_lmp(BENCH / "sliding_block.in", tmp_path / "n", {"out": tmp_path / "rn", "t_end": 0.2,
                                                        "procs": procs}, np=np_)
    a, b = io.read_dat(tmp_path / "r1.dat"), io.read_dat(tmp_path / "rn.dat")
    assert len(a["time"]) == len(b["time"])
    assert np.abs(a["s_block"] - b["s_block"]).max() < 1e-10
    assert np.abs(a["v_block"] - b["v_block"]).max() < 1e-9
    # the block did cross the cut: its centre moved by more than its size
    assert a["s_block"][-1] > 0.14


def _stick_run(tmp_path, name, vars, np_=1):
    run_lmp(BENCH / "sliding_block_stick.in", tmp_path / name,
            {"out": tmp_path / name, **vars}, np=np_)


def _dump(path):
    return np.loadtxt(path, skiprows=9)


def test_stick_ranks_agree_with_cut_through_block(tmp_path):
    """Stick case on 2 ranks with the cut through the block (balance x 0.2): the sticking
    contacts' shear forces (below the Coulomb cap, so the history decides them) agree with one
    rank to round-off (measured 1e-15 m)."""
    _stick_run(tmp_path, "a", {"t_end": 0.15, "write_dump": 1})
    _stick_run(tmp_path, "b", {"t_end": 0.15, "write_dump": 1, "procs": "2 1 1", "xcut": 0.2}, 2)
    a, b = _dump(tmp_path / "a.dump"), _dump(tmp_path / "b.dump")
    assert np.abs(a - b)[:, 1:3].max() < 1e-12
    assert np.abs(a - b)[:, 3:5].max() < 1e-9


CONTINUE = """
read_restart {restart}
include {state}
variable dx equal 0.005
variable dxp equal ${{dx}}/2.7
variable d0 equal 0.5*(${{dx}}+${{dxp}})
pair_coeff 1 1 sph/rock-damage 1850 1e7 0.3 $(1.2*v_dx) dp ${{dx}}
pair_coeff 1 1 sph/dp-contact 1e6 1e6 0.2 ${{dx}} damp 0.3
pair_coeff 1 2 sph/dp-contact 1e6 1e6 0.2 ${{d0}} damp 0.3
pair_coeff 2 2 sph/dp-contact 0 0 0 ${{dxp}}
group block type 1
neighbor $(0.3*1.2*v_dx) bin
neigh_modify every 1 delay 0 check yes
fix integrate all cdsph/integrate
fix gravity block gravity 9.81 vector 0 -1 0
run {upto} upto
write_dump all custom {dump} id x y vx vy modify sort id format float %.17g
"""


def test_restart_mid_stick_continues(tmp_path):
    """Stick case (contacts below the cap: the stored shear forces hold the block) stopped at
    0.05 s, written to a restart file and continued to 0.15 s. fix NEIGH_HISTORY/CDSPH's per-atom
    record brings the shear forces back ("Resetting peratom fix info ... NEIGH_HISTORY/CDSPH"), and the
    continuation equals the same script run twice in one process bit for bit. Against a single
    uninterrupted run the state differed by 1e-9 m (2e-7 dx) before fix cdsph/integrate took the
    set-up call's rho and S back by the last half step (d_drho_last); measured 5.7e-16 m on
    2026-12-15 (with and without the contact's set-up call working on a copy of the history),
    and the bound, 1e-7 m before, is 1e-12 m since that measurement. Without the history the
    block would slip again (the shear springs reload from zero: 0.2 mm at the start)."""
    _stick_run(tmp_path, "full", {"t_end": 0.15, "write_dump": 1})
    nfull = int(re.findall(r"for (\d+) steps", (tmp_path / "full" / "log.lammps").read_text())[-1])
    _stick_run(tmp_path, "half", {"t_end": 0.05, "write_restart": 1})
    cont = CONTINUE.format(restart=tmp_path / "half.restart", state=STATE, upto=nfull,
                           dump=tmp_path / "cont.dump")
    p = run_lmp(None, tmp_path / "cont", stdin=cont)
    assert re.search(r"fix style: NEIGH_HISTORY/CDSPH, fix ID: NEIGH_HISTORY_DPC\d", p.stdout)
    a, b = _dump(tmp_path / "full.dump"), _dump(tmp_path / "cont.dump")
    assert np.abs(a - b)[:, 1:3].max() < 1e-12
    # two runs in one process: bit for bit the restart's answer
    deck = (BENCH / "sliding_block.in").read_text().replace(
        "run             ${nsteps}\n", f"run             ${{nsteps}}\nrun             {nfull} upto\n")
    (BENCH / "_two_runs.in").write_text(deck)
    try:
        run_lmp(None, tmp_path / "two", stdin="variable dx index 0.005\n"
                "variable angle index 8.0\nvariable damp index 0.3\n"
                f"variable out index {tmp_path / 'two'}\nvariable t_end index 0.05\n"
                "variable write_dump index 1\ninclude _two_runs.in\n")
    finally:
        (BENCH / "_two_runs.in").unlink()
    c = _dump(tmp_path / "two.dump")
    assert np.array_equal(b, c)


BASE = error_box(2)


@pytest.mark.parametrize("cmds,expected", [
    ("pair_style sph/dp-contact walls maybe",
     "Expected boolean parameter instead of 'maybe' in input script or data file"),
    ("pair_style sph/dp-contact stiff 1",
     "Pair style sph/dp-contact: unknown keyword 'stiff', expected walls, start or neighbors"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2",
     "Illegal pair_coeff sph/dp-contact (I J kn ks mu d0) command: missing argument"),
    ("pair_style sph/dp-contact\npair_coeff * * -1e6 1e6 0.2 0.01",
     "Pair coeff sph/dp-contact: normal stiffness kn must be >= 0 (0: no contact), got -1e6"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 -0.2 0.01",
     "Pair coeff sph/dp-contact: friction coefficient mu must be >= 0, got -0.2"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0",
     "Pair coeff sph/dp-contact: contact distance d0 = (R_i + R_j)/2 must be > 0 (m), got 0"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01 damp 1.5",
     "Pair coeff sph/dp-contact damp: expected a fraction of critical damping in [0, 1), got 1.5"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01 friction 1",
     "Pair coeff sph/dp-contact: unknown keyword 'friction', expected damp"),
    ("pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01\n"
     "create_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0",
     "Pair style sph/dp-contact requires the per-atom integer vector 'phase'"),
    ("fix state all property/atom i_phase ghost yes\npair_style sph/dp-contact\n"
     "pair_coeff 1 1 1e6 1e6 0.2 0.01\npair_coeff 2 2 1e6 1e6 0.2 0.01\n"
     "create_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0",
     "Pair style sph/dp-contact: pair_coeff for types 1 2 is not set"),
])
def test_bad_arguments_name_the_command(tmp_path, cmds, expected):
    assert_lammps_error(tmp_path, BASE + cmds, expected)


def test_timestep_above_contact_limit_warns(tmp_path):
    """The pair prints its contact step limit 0.2 sqrt(m_eff/k_n) and warns above it."""
    p = run_lmp(None, tmp_path, stdin=BASE + f"""
include {STATE}
create_atoms 1 single 0.5 0.5 0
create_atoms 2 single 0.5 0.509 0
mass * 1.0
set type 1 i_phase 2
set type 2 i_phase 2
pair_style sph/dp-contact
pair_coeff * * 1e6 1e6 0.2 0.01
fix integrate all cdsph/integrate vmax off
timestep 2e-4
run 0
""")
    # m_eff = 0.5 kg: 0.2 sqrt(0.5/1e6) = 1.414e-4 s
    assert "contact time step limit 0.2 sqrt(m_eff/k_n) = 0.000141421 s" in p.stdout
    assert "exceeds the contact limit" in p.stdout


def test_contact_list_gives_the_forces_of_the_whole_list(tmp_path):
    """Issue 16 (lean step): the style walks its own contact list, the pairs of LAMMPS' list within
    d0 + skin, and keeps the history for those only. A pair further apart cannot touch before the
    next build and holds no history, so the answer must be that of LAMMPS' whole list (`neighbors
    all`) bit for bit. qys_roof_45 at dx 2 m on 2 ranks (ghost pairs), 0.05 s of excavation: the
    barrier cracks (measured: 60-odd cracked particles, DPs touching DPs and rock), so the contacts
    are exercised; the dump (positions, velocities, stresses) and the monitor rows are compared."""
    qys_dir = ROOT / "lammps-inputs" / "qys"
    for mode in ("contact", "all"):
        run_lmp(qys_dir / "qys_roof_45.in", tmp_path / mode,
                {"dx": 2.0, "t_end": 0.05, "out": tmp_path / mode / "q", "contact_list": mode},
                np=2, cwd=qys_dir)
    a, b = (io.read_dat(tmp_path / m / "q.dat") for m in ("contact", "all"))
    cracked = a["cracks_tensile"][-1] + a["cracks_shear"][-1]
    assert cracked > 20, cracked          # DPs exist and collide
    for k in a.names:
        assert np.array_equal(a[k], b[k]), k
    da, db = ((tmp_path / m / "q.dump").read_bytes() for m in ("contact", "all"))
    assert da == db
