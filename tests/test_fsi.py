"""Issue 5: explicit particle search (fix cdsph/eps), water-rock coupling in pair sph/fluid-lj
(Eqs. 16-18), and the paper's two water-rock benchmarks (hydraulic fracturing sweep, impulse
wave). Real lmp runs; numbers against geometry, conservation laws, hydrostatics and Coulomb."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import contact, fsi, io, physics

from conftest import (BENCH, ROCK_BLOCK_2D, ROOT, SPH_2D, assert_lammps_error, error_box,
                      particle_state, run_lmp)

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"
EXAMPLES = ROOT / "lammps-inputs" / "examples"

# contours of lammps-inputs/examples/eps_contours.in: (fix, kind, numbers, R_s, region)
LEFT, RIGHT = (0.0, 1.0), (1.02, 1.5)
GALLERY = [
    ("seg", "segment", (0.1, 0.1, 0.4, 0.3), 0.02, LEFT),
    ("pline", "polyline", (0.1, 0.45, 0.2, 0.35, 0.3, 0.45, 0.4, 0.35), 0.02, LEFT),
    ("circ", "circle", (0.72, 0.25, 0.15), 0.02, LEFT),
    ("arc", "arc", (0.25, 0.72, 0.15, 0.0, 120.0), 0.02, LEFT),
    ("disc", "disc", (0.72, 0.72, 0.1), 0.0, LEFT),
    ("poly", "polygon", (0.5, 0.5, 0.62, 0.5, 0.56, 0.6), 0.0, LEFT),
    ("lay", "layers", (30.0, 0.2, 0.04, 1.25, 0.5), 0.0, RIGHT),
    ("hole", "disc", (1.25, 0.15, 0.06), 0.0, (0.0, 1.5)),
]


def _lattice(dx=0.01, w=1.5, h=1.0):
    x, y = np.meshgrid((np.arange(round(w / dx)) + 0.5) * dx, (np.arange(round(h / dx)) + 0.5) * dx)
    return x.ravel(), y.ravel()


def _gallery(tmp_path, np_=1):
    run_lmp(EXAMPLES / "eps_contours.in", tmp_path, {"out": tmp_path / "g"}, np=np_, cwd=EXAMPLES)
    counts = {}
    for line in (tmp_path / "g.txt").read_text().split("\n"):
        if line.strip():
            parts = line.split()
            counts[parts[-2]] = int(float(parts[-1]))
    return counts, io.read_dump(tmp_path / "g.dump")[-1]


def test_eps_counts_match_geometry(tmp_path):
    """Every contour kind selects exactly the lattice points the geometry puts within R_s (numpy
    re-implementation, cdsph.fsi.eps_covers), and that count is the continuum area / dx^2 within
    6% (observed 0.3-3%): a band of half-width R_s = 2 dx on a square lattice gains or loses part
    of a row of points along its length. Not for the zigzag polyline: its +-45 deg legs cross the
    lattice diagonally, where rows are dx/sqrt(2) apart and a 4 dx band holds 5 or 6 of them
    depending on its offset (-11% here, and its inner corners overlap)."""
    counts, frame = _gallery(tmp_path)
    x, y = _lattice()
    dx = 0.01
    for name, kind, p, rs, (xlo, xhi) in GALLERY:
        inreg = (x >= xlo) & (x <= xhi)
        n = int((fsi.eps_covers(kind, p, x, y, rs) & inreg).sum())
        assert counts[name] == n, (name, counts[name], n)
        if kind == "polyline":
            continue
        area = fsi.eps_area(kind, p, rs)
        if kind == "layers":
            area *= (xhi - xlo) * 1.0
        assert abs(n * dx * dx / area - 1) < 0.06, (name, n, area / dx**2)
    assert counts["atoms"] == 150 * 100 - counts["hole"]
    # retyped particles are where the geometry says (types 2-8 in gallery order)
    for t, (name, kind, p, rs, (xlo, xhi)) in enumerate(GALLERY[:7], start=2):
        sel = frame["type"] == t
        m = fsi.eps_covers(kind, p, frame["x"][sel], frame["y"][sel], rs)
        assert sel.sum() == counts[name] and m.all(), name


def test_eps_same_on_1_2_3_ranks(tmp_path):
    """The selection is a per-particle test of its position: any domain decomposition gives the
    same particles (same types by ID, same counts)."""
    ref, f1 = _gallery(tmp_path / "np1")
    for n in (2, 3):
        c, f = _gallery(tmp_path / f"np{n}", np_=n)
        assert c == ref
        assert np.array_equal(f["id"], f1["id"]) and np.array_equal(f["type"], f1["type"])


_BLOCK = ROCK_BLOCK_2D.replace("create_box 1 box", "create_box 2 box").replace("mass 1", "mass *")
EPS_SMALL = _BLOCK.replace("{", "{{").replace("}", "}}").replace("{{state}}", "{state}") + """
set type 1 d_rho0 2500
set type 1 sph/rho 2500
set group all d_wfac 1.0
pair_style hybrid/overlay sph/rock-damage sph/fluid-lj
pair_coeff * * sph/rock-damage 2500 1.0e7 0.25 0.012 dp 0.01
pair_coeff * * sph/fluid-lj 1000 20 0.012
fix flaw all cdsph/eps water 2 {p} segment -0.05 0 0.05 0
fix dig all cdsph/eps delete disc 0.05 0.05 0.03 at {t}
fix integrate all cdsph/integrate
timestep 1.0e-6
thermo_style custom step time atoms f_flaw[1] f_dig[1]
thermo 1
run 20
write_restart {restart}
"""


def test_eps_water_pressure_delete_at_time_and_restart(tmp_path):
    """'water T P' gives the Tait density of P for T's rho0 and c0; 'delete ... at T' acts on the
    first step whose time reaches T; after read_restart neither fix acts again."""
    p, t_act = 2.0e3, 1.05e-5
    deck = EPS_SMALL.format(state=STATE, p=p, t=t_act, restart=tmp_path / "a.restart")
    deck = deck.replace("run 20", "compute rh all property/atom rho\nrun 20")
    deck += f"write_dump all custom {tmp_path / 'a.dump'} id type x y c_rh i_phase modify sort id\n"
    run_lmp(None, tmp_path, stdin=deck)
    log = io.read_log(tmp_path / "log.lammps")
    step, atoms = log.thermo("Step"), log.thermo("Atoms")
    assert atoms[0] == 400 and atoms[-1] < 400
    # acts at step 11 (t = 1.1e-5 >= 1.05e-5), seen in that step's thermo line
    assert step[np.argmax(atoms < 400)] == 11
    fr = io.read_dump(tmp_path / "a.dump")[-1]
    w = fr["i_phase"] == 0
    assert w.sum() > 0 and np.allclose(fr["type"][w], 2)
    # the flaw water has not moved much in 20 steps: its density is still within 1e-4 of Tait(P)
    assert np.allclose(fr["c_rh"][w], physics.tait_density(p, 1000.0, 20.0), rtol=1e-4)
    n_after = int(atoms[-1])
    restart = f"""read_restart {tmp_path / 'a.restart'}
include {STATE}
pair_coeff * * sph/rock-damage 2500 1.0e7 0.25 0.012 dp 0.01
pair_coeff * * sph/fluid-lj 1000 20 0.012
fix flaw all cdsph/eps water 2 {p} segment -0.05 0 0.05 0
fix dig all cdsph/eps delete disc 0.05 0.05 0.03 at {t_act}
fix integrate all cdsph/integrate
run 5
print "ATOMS $(atoms)"
"""
    out = run_lmp(None, tmp_path / "r", stdin=restart).stdout
    assert f"ATOMS {n_after}" in out
    assert "fix cdsph/eps flaw" not in out and "fix cdsph/eps dig" not in out


BAD = error_box(2) + f"include {STATE}\n"


@pytest.mark.parametrize("cmd,expected", [
    ("fix e all cdsph/eps melt disc 0 0 1",
     "Fix cdsph/eps: unknown action 'melt', expected dp, type, water or delete"),
    ("fix e all cdsph/eps dp",
     "Illegal fix cdsph/eps (action contour ...) command: missing argument"),
    ("fix e all cdsph/eps dp square 0 0 1", "Fix cdsph/eps: unknown contour or keyword 'square'"),
    ("fix e all cdsph/eps dp segment 0 0 1",
     "Illegal fix cdsph/eps segment (x1 y1 x2 y2) command: missing argument"),
    ("fix e all cdsph/eps dp disc 0 0 -1", "Fix cdsph/eps disc: radius must be > 0, got -1"),
    ("fix e all cdsph/eps dp polygon 2 0 0 1 1",
     "Fix cdsph/eps polygon: expected at least 3 points, got N = 2"),
    # a count that overflowed int to a small number and let the parser run past argv (issue 18)
    ("fix e all cdsph/eps dp polygon 1073741824 0 0 1 1 1 0",
     "Fix cdsph/eps polygon: N = 1073741824 points need 2147483648 coordinates, but only 6 "
     "arguments follow"),
    ("fix e all cdsph/eps dp polyline 3 0 0 1 1",
     "Fix cdsph/eps polyline: N = 3 points need 6 coordinates, but only 4 arguments follow"),
    ("fix e all cdsph/eps dp layers 30 0.1 0.2 0 0",
     "Fix cdsph/eps layers: thickness must be > 0 and <= the spacing 0.1 (m), got 0.2"),
    ("fix e all cdsph/eps dp segment 0 0 1 1 radius 0",
     "Fix cdsph/eps radius: expected a search radius > 0 (m), got 0"),
    ("fix e all cdsph/eps type 5 disc 0 0 1",
     "Fix cdsph/eps type: atom type 5 is out of range 1-2"),
    ("fix e all cdsph/eps water 2 -1 disc 0 0 1",
     "Fix cdsph/eps water: expected a pressure >= 0 (Pa), got -1"),
    ("fix e all cdsph/eps dp disc 0 0 1 at soon",
     "Expected floating point parameter instead of 'soon'"),
    ("fix e all cdsph/eps dp disc 0 0 1 region nowhere",
     "Fix cdsph/eps region: region ID 'nowhere' does not exist"),
    ("fix e all cdsph/eps dp radius 0.1", "Fix cdsph/eps: no contour given"),
    ("mass * 1\npair_style sph/rock-damage\npair_coeff * * 2500 1e7 0.25 0.01\n"
     "fix e all cdsph/eps water 2 100 disc 0 0 1\nrun 0",
     "Fix cdsph/eps water: type 2 needs rho0 and c0 from a pair_coeff of pair style sph/fluid-lj"),
    ("mass * 1\npair_style zero 0.1\npair_coeff * *\nfix e all cdsph/eps dp disc 0 0 1\nrun 0",
     "Fix cdsph/eps e: give 'radius R'"),
])
def test_eps_errors(tmp_path, cmd, expected):
    assert_lammps_error(tmp_path, BAD + cmd, expected)


def test_eps_warns_outside_and_empty(tmp_path):
    deck = EPS_SMALL.format(state=STATE, p=0, t=0, restart=tmp_path / "x.restart")
    deck = deck.replace("fix flaw all cdsph/eps water 2 0 segment -0.05 0 0.05 0",
                        "fix flaw all cdsph/eps dp circle 5 5 0.1")
    out = run_lmp(None, tmp_path, stdin=deck).stdout
    assert "Fix cdsph/eps flaw: contour 1 (circle) lies outside the simulation box" in out
    assert "Fix cdsph/eps flaw: contour 1 (circle) selected no particle" in out


# ---------------------------------------------------------------------------- coupling

PLATE = """
variable dx index 0.02
variable t_end index 1.0
{pre}variable H equal 0.5
variable W equal 0.5
variable g equal 9.81
variable c0 equal 30.0
variable h equal 2*${{dx}}
variable B equal ${{c0}}^2*1000/7
variable dt equal 0.125*${{h}}/${{c0}}
variable tr equal 5*${{dx}}
region box block $(-4*v_dx) $(v_W+4*v_dx) $(-v_tr-v_dx) $(v_H+6*v_dx) -0.5 0.5 units box
create_box 3 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region water block 0 ${{W}} 0 ${{H}} INF INF units box
region plate block $(-3*v_dx) $(v_W+3*v_dx) -${{tr}} 0 INF INF units box
region outer block $(-3*v_dx) $(v_W+3*v_dx) 0 $(v_H+6*v_dx) INF INF units box
region inner block 0 ${{W}} 0 INF INF INF units box side out
region walls intersect 2 outer inner
create_atoms 1 region water
create_atoms 2 region plate
create_atoms 3 region walls
group water type 1
group rock type 2
{particles}variable k equal 1000*${{g}}/${{B}}
variable rhoh atom 1000*(1+6*${{k}}*(${{H}}-y)*(y<${{H}})/7)^(1/6)
set group water sph/rho v_rhoh
set type 3 sph/rho v_rhoh
pair_style hybrid/overlay sph/rock-damage sph/fluid-lj kernel wendland
pair_coeff * * sph/rock-damage 2500 1.0e9 0.25 $(1.2*v_dx) dp ${{dx}}
pair_coeff * * sph/fluid-lj 1000 ${{c0}} ${{h}}
fix gravity water gravity ${{g}} vector 0 -1 0
fix integrate all cdsph/integrate
fix hold rock setforce 0 0 0
variable load equal -f_hold[2]/${{W}}
variable mg equal mass(water)*${{g}}/${{W}}
variable ratio equal v_load/v_mg
thermo_style custom step time v_load v_mg v_ratio
thermo_modify format float %.15g
thermo $(round(0.02/v_dt))
timestep ${{dt}}
run $(round(v_t_end/v_dt))
"""


def _plate():
    return PLATE.format(pre=SPH_2D, particles=particle_state(
        STATE, {1: (0, 1000), 2: (1, 2500), 3: (3, 1000)}))


def test_water_column_loads_rock_plate_with_rho_g_h(tmp_path):
    """A 0.5 m water column in a tank whose floor is a plate of intact rock particles (held):
    the vertical force the water puts on the rock (Eqs. 16-17, through fix setforce's total)
    per unit width is rho g H (the column's weight per width, 4905 Pa) within 2% on average over
    0.3-1 s, the issue's bound (measured: +0.08%); single samples ring by the column's acoustic
    oscillation, within 3% (measured 1.7%)."""
    run_lmp(None, tmp_path, stdin=_plate())
    log = io.read_log(tmp_path / "log.lammps")
    t, r = log.thermo("Time"), log.thermo("v_ratio")
    late = t >= 0.3
    assert abs(r[late].mean() - 1) < 0.02, r[late].mean()
    assert np.abs(r[late] - 1).max() < 0.03


def test_coupling_same_on_1_2_3_ranks(tmp_path):
    """The plate load after 0.2 s on 1, 2 and 3 ranks: the coupling terms are pairwise and the
    solids' extrapolated state is reverse-communicated, so ranks differ by summation order only
    (1e-9 relative bound: round-off growing over 1200 steps; measured about 1e-13)."""
    vals = []
    for n in (1, 2, 3):
        run_lmp(None, tmp_path / f"np{n}", stdin=_plate(), np=n,
                vars={"t_end": 0.2})
        vals.append(io.read_log(tmp_path / f"np{n}" / "log.lammps").thermo("v_load")[-1])
    assert max(abs(v / vals[0] - 1) for v in vals) < 1e-9, vals


MOMENTUM = """
{pre}variable dx equal 0.01
variable h equal 2*${{dx}}
region box block -0.5 0.5 -0.5 0.5 -0.5 0.5 units box
create_box 3 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region wat block -0.15 -0.02 -0.1 0.1 INF INF units box
region rk block 0.0 0.1 -0.2 0.0 INF INF units box
region dp block 0.0 0.1 0.0 0.2 INF INF units box
create_atoms 1 region wat
create_atoms 2 region rk
create_atoms 3 region dp
{particles}group water type 1
group rock type 2
group dps type 3
velocity water set 3.0 0.5 0 units box
pair_style hybrid/overlay sph/rock-damage sph/fluid-lj kernel wendland dp {dp}
pair_coeff * * sph/rock-damage 2500 1.0e8 0.25 $(1.2*v_dx) dp ${{dx}}
pair_coeff * * sph/fluid-lj 1000 40 ${{h}}
fix integrate all cdsph/integrate
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
variable pr equal mass(rock)*vcm(rock,x)
variable pd equal mass(dps)*vcm(dps,x)
thermo_style custom step v_px v_py v_pr v_pd
thermo_modify format float %.17g
thermo 500
timestep 1e-5
run 3000
"""


@pytest.mark.parametrize("dp", ["repulsion", "pressure"])
def test_water_rock_and_dp_coupling_conserve_momentum(tmp_path, dp):
    """A water slug (3 m/s) hits a free IP block and a free DP block: every coupling force is
    paired, so the total momentum (78, 13 kg m/s per m) stays to round-off (1e-12 relative, 3000
    steps of sums of about 1e3 terms of 1e-1), while both blocks take a real share of it."""
    run_lmp(None, tmp_path, stdin=MOMENTUM.format(pre=SPH_2D, dp=dp, particles=particle_state(
        STATE, {1: (0, 1000), 2: (1, 2500), 3: (2, 2500)})))
    log = io.read_log(tmp_path / "log.lammps")
    px, py = log.thermo("v_px"), log.thermo("v_py")
    assert np.abs(px / px[0] - 1).max() < 1e-12 and np.abs(py / py[0] - 1).max() < 1e-12
    assert log.thermo("v_pr")[-1] > 0.05 * px[0] and log.thermo("v_pd")[-1] > 0.05 * px[0]


MOMENTUM_3D = """
units si
dimension 3
atom_style sph
boundary f f f
atom_modify map array
newton on
variable dx equal 0.02
variable h equal 2*${{dx}}
region box block -0.5 0.5 -0.5 0.5 -0.5 0.5 units box
create_box 2 box
lattice sc ${{dx}} origin 0.5 0.5 0.5
region wat block -0.16 -0.04 -0.06 0.06 -0.06 0.06 units box
region rk block 0.0 0.12 -0.1 0.1 -0.1 0.1 units box
create_atoms 1 region wat
create_atoms 2 region rk
mass 1 $(1000*v_dx^3)
mass 2 $(2500*v_dx^3)
reset_atoms id sort yes
neighbor $(0.5*v_h) bin
neigh_modify every 1 delay 0 check yes
include {state}
set type 1 i_phase 0
set type 2 i_phase 1
set type 1 d_rho0 1000
set type 2 d_rho0 2500
set type 1 sph/rho 1000
set type 2 sph/rho 2500
set group all d_wfac 1.0
group water type 1
group rock type 2
velocity water set 3.0 0.0 0 units box
pair_style hybrid/overlay sph/rock-damage sph/fluid-lj kernel wendland
pair_coeff * * sph/rock-damage 2500 1.0e8 0.25 $(1.2*v_dx) dp ${{dx}}
pair_coeff * * sph/fluid-lj 1000 40 ${{h}}
fix integrate all cdsph/integrate
variable px equal mass(all)*vcm(all,x)
variable pr equal mass(rock)*vcm(rock,x)
thermo_style custom step v_px v_pr
thermo_modify format float %.17g
thermo 500
timestep 2e-5
run 2000
"""


def test_3d_water_rock_coupling_conserves_momentum(tmp_path):
    """The same coupling in 3D (a 6 x 6 x 6 water slug at 3 m/s on a free IP block): total momentum
    kept to 1e-12 relative (seen: 7e-16), the block takes 60% of it in 0.04 s."""
    run_lmp(None, tmp_path, stdin=MOMENTUM_3D.format(state=STATE))
    log = io.read_log(tmp_path / "log.lammps")
    px = log.thermo("v_px")
    assert np.abs(px / px[0] - 1).max() < 1e-12
    assert log.thermo("v_pr")[-1] > 0.3 * px[0]


DPBOX = """
{pre}variable dx equal 0.01
variable h equal 2*${{dx}}
variable c0 equal 20
region box block -0.1 0.4 -0.1 0.6 -0.5 0.5 units box
create_box 2 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region wat block 0 0.3 0 0.3 INF INF units box
region outer block $(-2*v_dx) $(0.3+2*v_dx) $(-2*v_dx) 0.5 INF INF units box
region inner block 0 0.3 0 INF INF INF units box side out
region walls intersect 2 outer inner
create_atoms 1 region wat
create_atoms 2 region walls
{particles}group water type 1
group dps type 2
pair_style sph/fluid-lj kernel wendland
pair_coeff * * 1000 ${{c0}} ${{h}}
fix gravity water gravity 9.81 vector 0 -1 0
fix integrate all cdsph/integrate
fix hold dps setforce 0 0 0
variable out atom "type==1 && (x<0 || x>0.3 || y<0)"
compute nout all reduce sum v_out
compute ymin water reduce min y
thermo_style custom step time c_nout c_ymin
thermo 500
timestep $(0.125*v_h/v_c0)
run 8000
"""


def test_water_in_dp_walled_box_does_not_leak(tmp_path):
    """Water 0.3 m deep in a box of two layers of DPs (held), coupled by the paper's Eq. 18
    repulsion only: after 1 s no water particle is outside the box and the lowest one stays above
    the floor's inner face (the repulsion range r0 = dx holds the 2.9 kPa at the bottom)."""
    particles = particle_state(STATE, {1: (0, 1000), 2: (2, 2500)})
    run_lmp(None, tmp_path, stdin=DPBOX.format(pre=SPH_2D, particles=particles))
    log = io.read_log(tmp_path / "log.lammps")
    assert log.thermo("c_nout").max() == 0
    assert log.thermo("c_ymin").min() > 0.0


# ---------------------------------------------------------------------------- benchmarks

def test_impulse_wave_block_follows_coulomb_then_decelerates_in_water(tmp_path):
    """impulse_wave.in at dx = 1 cm to t = 0.45 s: on the plate the block's speed is within 1% of
    Coulomb's a t (the issue's target) from 0.1 s (the 10 x 10 block settles on the plate first:
    1.6% at 0.05 s) until 0.9 of the time its front reaches the water; after entry the water
    brakes it (along-slope acceleration negative, against +7.5 m/s2 on the plate) and the water
    tongue rises above the still level."""
    run_lmp(BENCH / "impulse_wave.in", tmp_path,
            {"dx": 0.01, "t_end": 0.45, "out": tmp_path / "iw", "dump_every": 0})
    tab = io.read_dat(tmp_path / "iw.dat")
    f = fsi.flume(tab, 0.45 / np.sin(np.radians(60)), t_min=0.1)
    assert f.slide_max_rel_err < 0.01, f
    assert abs(f.accel / contact.coulomb_acceleration(60, 0.2) - 1) < 0.01
    assert f.decel_after < 0.0, f
    assert f.tongue_max > 0.02


@pytest.fixture(scope="module")
def hydrofrac(tmp_path_factory):
    """All six hydraulic-fracturing decks at their default resolution (about 15 s each)."""
    d = tmp_path_factory.mktemp("hydrofrac")
    tables, n_rock = {}, {}
    for key in ["intact", *fsi.DIPS]:
        run_lmp(BENCH / f"hydrofrac_{key}.in", d / str(key), {"out": d / f"hydrofrac_{key}"})
        tables[key] = io.read_dat(d / f"hydrofrac_{key}.dat")
        n_rock[key] = fsi.rock_count(io.read_dump(d / f"hydrofrac_{key}.dump")[-1])
    return fsi.ucs_against_dip(tables, n_rock)


def test_hydrofrac_ucs_u_shaped_with_minimum_at_60(hydrofrac):
    """Weak layers lower the double-flaw sample's strength (damage onset: the highest stress before
    5% of the rock has cracked, cdsph.fsi.damage_strength) and its dependence on the dip is
    U-shaped with the minimum at 60 deg as in the paper (Sec. 3.1): falling from 0 to 60 deg,
    rising again at 90 deg (measured 50, 41, 37, 30, 39%; seed 7 gives the same order)."""
    r = hydrofrac["damage_ratio"]
    assert all(r[d] < 1.0 for d in fsi.DIPS), r
    assert r[0] > r[30] > r[45] > r[60] < r[90], r


@pytest.mark.xfail(strict=True, reason="known miss (issue 5 note): 90 deg reaches 39% of the "
                   "sample "
                   "without bedding (damage onset), the paper 97%: vertical weak layers crack in "
                   "tension under stress noise of about 7% of the axial stress")
def test_hydrofrac_90_within_10_percent_of_intact(hydrofrac):
    assert abs(hydrofrac["damage_ratio"][90] - 1) < 0.10, hydrofrac["damage_ratio"]
