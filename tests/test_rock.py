"""Rock, elastic core of pair sph/rock-damage: the Jaumann stress rate and continuity against
exact values for homogeneous motions, momentum conservation, ranks, errors. Fracture, loading and
the UCS/plate benchmarks are not done yet (issue 3)."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import io, physics

from conftest import ROCK_BLOCK_2D, ROOT, assert_lammps_error, error_box, run_lmp

E, NU, RHO0 = 1.0e9, 0.25, 2500.0
G = physics.shear_modulus(E, NU)
K = physics.bulk_modulus(E, NU)
DX = 0.01

BLOCK = """
units si
dimension {dim}
atom_style sph
boundary f f {zb}
atom_modify map array
region box block -0.2 0.2 -0.2 0.2 {zr} units box
create_box 1 box
lattice {lat} {dx} origin 0.5 0.5 {oz}
region blk block -0.12 0.12 -0.12 0.12 {zblk} units box
create_atoms 1 region blk
mass 1 {m}
reset_atoms id sort yes
include {state}
set type 1 i_phase 1
set type 1 sph/rho {rho0}
set type 1 d_rho0 {rho0}
{setup}
pair_style sph/rock-damage kernel wendland artstress {art} 4
pair_coeff * * {rho0} {E} {nu} {h}
fix integrate all cdsph/integrate
compute rho all sph/rho/atom
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
thermo_style custom step v_px v_py
thermo {thermo}
timestep {dt}
run {nrun}
write_dump all custom {out} id x y z vx vy c_rho d2_S[1] d2_S[2] d2_S[3] d2_S[4] d2_dS[1] d2_dS[2] d2_dS[3] d2_dS[4] modify sort id format float %.16g
"""


def block(tmp, setup, nrun=0, dim=2, art=0.0, thermo=1, np_=1, name="b"):
    d = tmp / name
    d.mkdir(parents=True, exist_ok=True)
    deck = BLOCK.format(dim=dim, zb="p" if dim == 2 else "f",
                        zr="-0.5 0.5" if dim == 2 else "-0.2 0.2",
                        zblk="INF INF" if dim == 2 else "-0.12 0.12",
                        lat="sq" if dim == 2 else "sc", oz=0.0 if dim == 2 else 0.5, dx=DX, m=RHO0 * DX ** dim,
                        state=ROOT / "lammps-inputs" / "cdsph_state.inc", rho0=RHO0, E=E, nu=NU,
                        h=2 * DX, art=art, setup=setup, thermo=thermo, dt=2e-7, nrun=nrun,
                        out=d / "out.dump")
    (d / "in").write_text(deck)
    run_lmp(d / "in", d, np=np_)
    fr = io.read_dump(d / "out.dump")[-1]
    return fr, io.read_log(d / "log.lammps")


def interior(fr, dim=2):
    keep = (np.abs(fr["x"]) < 0.07) & (np.abs(fr["y"]) < 0.07)
    if dim == 3:
        keep &= np.abs(fr["z"]) < 0.07
    assert keep.sum() >= 100    # 14 x 14 (x 14) particles more than 2 supports from the edges
    return keep


@pytest.mark.parametrize("dim", [2, 3])
def test_uniaxial_strain_rate(tmp_path, dim):
    """v_x = e x: the Jaumann rate is 2G (e - e/3) for S_xx and -2G e/3 for S_yy, S_zz (plane
    strain in 2D). Exact for a linear field up to the kernel's lattice quadrature (measured ratio
    0.9992 for Wendland h = 2 dx, the lattice sum of the kernel gradient), so 1% away from the
    free edges."""
    e = 10.0
    fr, _ = block(tmp_path, f"velocity all ramp vx {-0.12 * e} {0.12 * e} x -0.12 0.12 units box", dim=dim)
    k = interior(fr, dim)
    assert np.allclose(fr["d2_dS[1]"][k], 4 * G * e / 3, rtol=0.01)
    assert np.allclose(fr["d2_dS[2]"][k], -2 * G * e / 3, rtol=0.01)
    assert np.allclose(fr["d2_dS[3]"][k], -2 * G * e / 3, rtol=0.01)
    assert np.abs(fr["d2_dS[4]"][k]).max() < 1e-6 * G * e


def test_rigid_rotation_rotates_stress(tmp_path):
    """Rigid rotation omega about z with S = diag(s0, 0, 0): no strain rate, and the Jaumann
    terms give dS_xy/dt = s0 omega, dS_xx/dt = dS_yy/dt = 0 (the stress turns with the body)."""
    w, s0 = 20.0, 1.0e6
    setup = ("variable vx atom -{w}*y\nvariable vy atom {w}*x\nvelocity all set v_vx v_vy 0 units box\n"
             "set type 1 d2_S[1] {s0}").format(w=w, s0=s0)
    fr, _ = block(tmp_path, setup)
    k = interior(fr)
    assert np.allclose(fr["d2_dS[4]"][k], s0 * w, rtol=0.01)
    assert np.abs(fr["d2_dS[1]"][k]).max() < 0.01 * s0 * w
    assert np.abs(fr["d2_dS[2]"][k]).max() < 0.01 * s0 * w


def test_momentum_conserved_and_ranks_agree(tmp_path):
    """Random velocities in a free block, 200 steps with artificial stress on: total momentum stays
    at its initial value to round-off (pair forces are exactly antisymmetric), and 1 and 2 ranks
    give the same state to round-off."""
    setup = "velocity all create 1.0e20 4928459 mom yes rot no dist gaussian loop geom"
    fr1, lg1 = block(tmp_path, setup, nrun=200, art=0.3, thermo=50, name="np1")
    fr2, lg2 = block(tmp_path, setup, nrun=200, art=0.3, thermo=50, np_=2, name="np2")
    p = lg1.thermo("v_px")
    vscale = np.abs(fr1["vx"]).max() * RHO0 * DX * DX * len(fr1["vx"])
    assert vscale > 0
    assert np.abs(p).max() < 1e-12 * vscale
    for c in ("x", "y", "vx", "vy", "d2_S[1]", "d2_S[4]"):
        scale = max(np.abs(fr1[c]).max(), 1e-30)
        assert np.abs(fr1[c] - fr2[c]).max() < 1e-9 * scale, c
    assert np.abs(fr1["d2_S[1]"]).max() > 0    # stresses did develop


def test_3d_block_with_cracks_same_on_1_2_3_ranks(tmp_path):
    """The 3D rock pair with the corrected gradient, the artificial stress and the smoothed-stress
    fracture switch (bench/decks/rock_block_3d.in: 1,200 particles stretched and sheared, about
    140 of them crack in 600 steps) gives the same answer on 1, 2 and 3 ranks: the same number of cracked
    particles in every row, and kinetic energy, pair energy and the spread sum |x|^2 within 1e-9
    of each column's largest value (summation order only: seen 1e-14). The ranks' ghosts carry the
    correction B and the smoothed stress (forward and reverse communication of all six 3D
    components)."""
    deck = ROOT / "bench" / "decks" / "rock_block_3d.in"
    tabs = []
    for np_ in (1, 2, 3):
        d = tmp_path / f"np{np_}"
        run_lmp(deck, d, {"out": d / "o"}, np=np_, cwd=deck.parent)
        tabs.append(io.read_dat(d / "o.dat"))
    one = tabs[0]
    assert one["cracks"][0] == 0 and one["cracks"][-1] > 50    # the switch did work
    for other in tabs[1:]:
        assert np.array_equal(one["cracks"], other["cracks"])
        for c in ("ke", "pe", "sum_r2"):
            assert np.abs(one[c] - other[c]).max() < 1e-9 * np.abs(one[c]).max(), c


BASE = error_box(1)


@pytest.mark.parametrize("cmds,expected", [
    ("pair_style sph/rock-damage kernel gauss",
     "Pair style sph/rock-damage kernel: unknown kernel 'gauss', expected 'cubic' or 'wendland'"),
    ("pair_style sph/rock-damage artstress 0.3",
     "Illegal pair_style sph/rock-damage artstress (eps n) command: missing argument"),
    ("pair_style sph/rock-damage artstress 2 4", "artstress: expected epsilon in [0,1] (0 off), got 2"),
    ("pair_style sph/rock-damage artform lattice",
     "Pair style sph/rock-damage artform: expected 'monaghan' or 'excess', got 'lattice'"),
    ("pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.5 0.01",
     "Pair coeff sph/rock-damage: Poisson ratio nu must be in (-1, 0.5), got 0.5"),
    ("pair_style sph/rock-damage\npair_coeff * * 2500 -1e9 0.25 0.01",
     "Pair coeff sph/rock-damage: Young's modulus E must be > 0 (Pa), got -1e9"),
    ("pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.01 gamma 1",
     "Pair coeff sph/rock-damage: unknown keyword 'gamma', expected beta1, beta2 or dp"),
    # a trailing extra value is an unknown keyword, not a missing argument (issue 18)
    ("pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.01 7",
     "Pair coeff sph/rock-damage: unknown keyword '7', expected beta1, beta2 or dp"),
    ("pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25",
     "Illegal pair_coeff sph/rock-damage (I J rho0 E nu h) command: missing argument"),
    ("fix state all property/atom i_phase ghost yes\npair_style sph/rock-damage\n"
     "pair_coeff * * 2500 1e9 0.25 0.01\ncreate_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0",
     "Pair style sph/rock-damage requires the per-atom array 'S' of 6 columns"),
])
def test_bad_rock_input_gives_named_error(tmp_path, cmds, expected):
    assert_lammps_error(tmp_path, BASE + cmds, expected)


# ---------------------------------------------------------------------------- fracture switch

FRACTURE = ROCK_BLOCK_2D + """
set type 1 sph/rho {rho}
set type 1 d2_S[1] {sxx}
set type 1 d2_S[2] {syy}
set type 1 d2_S[3] {szz}
pair_style sph/rock-damage kernel wendland
pair_coeff * * 2500 1.0e9 0.25 0.02
fix frac all cdsph/fracture strength 1 {c} {phi} {t} {extra}
fix integrate all cdsph/integrate
variable nt equal f_frac[1]
variable ns equal f_frac[2]
thermo_style custom step v_nt v_ns
run 0
write_dump all custom {out} id i_phase i_crack d_wfac modify sort id format float %.16g
"""

C, PHI, T = 5.0e6, 30.0, 2.0e6
UCS = physics.mohr_coulomb_ucs(C, PHI)


def fracture(tmp, name, p, s, extra="", np_=1):
    """Uniform state: pressure p (tension negative) and deviatoric diag(s)."""
    d = tmp / name
    d.mkdir(parents=True, exist_ok=True)
    rho = 2500.0 * (1 + p / K)
    (d / "in").write_text(FRACTURE.format(state=ROOT / "lammps-inputs" / "cdsph_state.inc", rho=rho,
                                          sxx=s[0], syy=s[1], szz=s[2], c=C, phi=PHI, t=T,
                                          extra=extra, out=d / "f.dump"))
    run_lmp(d / "in", d, np=np_)
    lg = io.read_log(d / "log.lammps")
    return io.read_dump(d / "f.dump")[-1], lg.thermo("v_nt")[-1], lg.thermo("v_ns")[-1]


@pytest.mark.parametrize("factor,expect", [(0.99, 0), (1.01, 1)])
def test_tension_cut_off(tmp_path, factor, expect):
    """Equal tension T in all directions: every particle cracks in tension just above sigma_t
    and none just below."""
    fr, nt, ns = fracture(tmp_path, "t", -factor * T, (0.0, 0.0, 0.0))
    n = len(fr["id"])
    assert (nt, ns) == (expect * n, 0)
    assert np.all(fr["i_crack"] == expect) and np.all(fr["i_phase"] == (2 if expect else 1))


@pytest.mark.parametrize("smooth", ["no", "yes"])
@pytest.mark.parametrize("factor,expect", [(0.99, 0), (1.01, 2)])
def test_mohr_coulomb_uniaxial(tmp_path, factor, expect, smooth):
    """Uniaxial compression s (sigma_yy = -s, others 0): shear cracks exactly when s passes
    2 c cos(phi) / (1 - sin(phi)) (the Mohr-Coulomb UCS), none below; the kernel-smoothed stress
    of a uniform field is the field itself (Shepard), so 'smooth yes' gives the same answer."""
    s = factor * UCS
    fr, nt, ns = fracture(tmp_path, "s", s / 3, (s / 3, -2 * s / 3, s / 3), extra=f"smooth {smooth}")
    n = len(fr["id"])
    assert nt == 0 and ns == (n if expect else 0)
    assert np.all(fr["i_crack"] == expect)


def test_switch_off_keeps_rock_intact(tmp_path):
    fr, nt, ns = fracture(tmp_path, "off", -2 * T, (0.0, 0.0, 0.0), extra="switch off")
    assert nt == ns == 0 and np.all(fr["i_phase"] == 1)


def test_weibull_draws(tmp_path):
    """Weibull strength factors: mean 1 and the coefficient of variation of shape m = 20
    (sqrt(G(1+2/m)/G(1+1/m)^2 - 1) = 0.0634) within sampling error of 441 draws (3 sigma), and the
    same factor for the same atom on 1 and 2 ranks; the weakest particles crack first."""
    from math import gamma
    m = 20.0
    f1, _, _ = fracture(tmp_path, "w1", 0.0, (0.0, 0.0, 0.0), extra=f"weibull {m} 8123")
    f2, _, _ = fracture(tmp_path, "w2", 0.0, (0.0, 0.0, 0.0), extra=f"weibull {m} 8123", np_=2)
    w = f1["d_wfac"]
    cv = np.sqrt(gamma(1 + 2 / m) / gamma(1 + 1 / m) ** 2 - 1)
    n = len(w)
    assert abs(w.mean() - 1) < 3 * cv / np.sqrt(n)
    assert abs(w.std() / cv - 1) < 3 * np.sqrt(0.5 / n) + 0.05
    assert np.array_equal(f1["d_wfac"], f2["d_wfac"])
    ft, nt, _ = fracture(tmp_path, "w3", -T, (0.0, 0.0, 0.0), extra=f"weibull {m} 8123")
    cracked = ft["i_crack"] == 1
    assert 0 < nt < n and np.all(ft["d_wfac"][cracked] <= 1.0)


# ---------------------------------------------------------------------------- loading, UCS deck

@pytest.fixture(scope="module")
def ucs_elastic(tmp_path_factory):
    d = tmp_path_factory.mktemp("ucs")
    run_lmp(ROOT / "lammps-inputs" / "benchmarks" / "ucs_homogeneous.in", d,
            {"t_end": 0.0015, "out": d / "ucs"})
    return io.read_dat(d / "ucs.dat"), io.read_log(d / "log.lammps")


def test_ucs_initial_slope_is_plane_strain_modulus(ucs_elastic):
    """Frictionless platens at 0.5 m/s on the 76.2 x 152.4 mm sample: the slope of platen stress
    against strain over strain 0.001-0.004 (after the first stress waves have crossed the sample) is
    the plane-strain modulus with free sides, E/(1 - nu^2) = 6.51 GPa. Measured -5.3% at dx = 2 mm
    and -2.7% at 1 mm (first order in dx; -var dx 0.001 -var t_end 0.001): the free sides' outer
    particles have truncated kernels and are softer. 7% is the bound at 2 mm."""
    tab, _ = ucs_elastic
    e, s = tab["strain"], tab["stress"]
    w = (e > 0.001) & (e < 0.004)
    assert w.sum() > 10
    slope = np.polyfit(e[w], s[w], 1)[0]
    ref = physics.plane_strain_modulus(6.0e9, 0.28)
    assert abs(tab.header_value("E/(1-nu^2)") / ref - 1) < 1e-5
    assert abs(slope / ref - 1) < 0.07, slope / ref
    assert np.all(tab["cracks_tensile"] == 0) and np.all(tab["cracks_shear"] == 0)    # elastic


def test_crack_counts_never_decrease(ucs_elastic):
    tab, _ = ucs_elastic
    for c in ("cracks_tensile", "cracks_shear"):
        assert np.all(np.diff(tab[c]) >= 0)


@pytest.mark.parametrize("cmds,expected", [
    ("fix l all cdsph/load push 1", "Fix cdsph/load: expected 'velocity', 'servo' or 'absorb', got 'push'"),
    ("fix l all cdsph/load velocity 0 -1 0 area 0.1",
     "Fix cdsph/load velocity needs 'normal x|y|z +|-' to report the face's stress"),
    ("fix l all cdsph/load velocity 0 -1 0 normal y + ", "Fix cdsph/load needs 'area A'"),
    ("fix l all cdsph/load servo w + target 1e6 gain 1 vmax 1 area 1",
     "Fix cdsph/load: expected direction x, y or z, got 'w'"),
    ("fix l all cdsph/load servo y + target 1e6 area 1",
     "Fix cdsph/load servo needs 'target', 'gain' and 'vmax' (all > 0)"),
    ("mass * 1\nfix l all cdsph/load velocity 0 -1 0 normal z + area 1\nrun 0",
     "Fix cdsph/load l: normal z in a 2D run: expected x or y"),
    ("mass * 1\nfix l all cdsph/load velocity 0 0 -1 normal y + area 1\nrun 0",
     "Fix cdsph/load l velocity: vz = -1 in a 2D run: expected 0"),
    ("fix l all cdsph/load velocity 0 -1 0 normal y + area 1 3",
     "Fix cdsph/load: unknown keyword '3', expected normal, tangential, target, gain, vmax, area, "
     "tol, hold, measure, ramp, impedance or shear"),
    ("fix l all cdsph/load velocity 0 -1 0 normal y + area 1 tangential slippery",
     "Fix cdsph/load tangential: expected 'fixed' or 'free', got 'slippery'"),
    ("fix f all cdsph/fracture weibull 20 5", "Fix cdsph/fracture needs at least one 'strength type c phi sigma_t'"),
    ("fix f all cdsph/fracture strength 1 5e6 95 1e6",
     "Fix cdsph/fracture strength: friction angle must be in [0, 90) degrees, got 95"),
    ("fix f all cdsph/fracture strength 1 5e6 30 1e6 weibull 0 5",
     "Fix cdsph/fracture weibull: shape m must be > 0, got 0"),
    ("fix f all cdsph/fracture criterion hoek-brown strength 1 5e6 30 1e6",
     "Fix cdsph/fracture criterion: unknown criterion 'hoek-brown', expected one of: mohr-coulomb"),
    ("fix f all cdsph/fracture strength 1 5e6 30 1e6 smear 1",
     "Fix cdsph/fracture: unknown keyword 'smear', expected criterion, strength, weibull, vref, mode, energy, band, open, switch, smooth or every"),
])
def test_bad_loading_and_fracture_input(tmp_path, cmds, expected):
    assert_lammps_error(tmp_path, BASE + cmds, expected)


RESTART_A = """
variable dx index 0.004
variable t_end index 1.0
variable out index {out}/a
variable hfac index 1.2
variable kernel index cubic
variable label string restart
include ucs_scene.inc
fix frac sample cdsph/fracture strength 1 ${{c}} ${{phi}} ${{sigt}} weibull 20 77
cdsph/timestep
run 400
write_restart {out}/mid.restart
run 400
write_dump all custom {out}/a.dump id x y vx vy d2_S[1] d2_S[2] d2_S[4] modify sort id format float %.16g
"""

RESTART_B = """
units si
dimension 2
atom_style sph
atom_modify map array
read_restart {out}/mid.restart
include ../cdsph_state.inc
neighbor {skin} bin
neigh_modify every 1 delay 0 check yes
fix integrate all cdsph/integrate
fix lbot bot cdsph/load velocity 0 0 0 normal y - area 0.0762 tangential free
fix ltop top cdsph/load velocity 0 -0.5 0 normal y + area 0.0762 tangential free ramp 2.0e-4
fix frac sample cdsph/fracture strength 1 50e6 45 23e6 weibull 20 77
variable strain equal -f_ltop[2]/0.1524
thermo_style custom step v_strain f_ltop
run 400
write_dump all custom {out}/b.dump id x y vx vy d2_S[1] d2_S[2] d2_S[4] modify sort id format float %.16g
"""


def test_rock_restart_mid_loading(tmp_path):
    """Mid-loading restart of the UCS sample: the rock pair's coefficients, the deviatoric stress,
    the phases, the platen travel and its ramp clock (fix cdsph/load's restart record) come back,
    and the state after the restart equals the uninterrupted run's to round-off."""
    (tmp_path / "a.in").write_text(RESTART_A.format(out=tmp_path))
    (tmp_path / "b.in").write_text(RESTART_B.format(out=tmp_path, skin=0.3 * 1.2 * 0.004))
    bench = ROOT / "lammps-inputs" / "benchmarks"
    run_lmp(tmp_path / "a.in", tmp_path / "ra", cwd=bench)
    p = run_lmp(tmp_path / "b.in", tmp_path / "rb", cwd=bench)
    assert "sph/rock-damage: kernel cubic" in p.stdout
    a = io.read_dump(tmp_path / "a.dump")[-1]
    b = io.read_dump(tmp_path / "b.dump")[-1]
    for c in ("x", "y", "vx", "vy", "d2_S[1]", "d2_S[2]", "d2_S[4]"):
        scale = max(np.abs(a[c]).max(), 1e-30)
        assert np.abs(a[c] - b[c]).max() < 1e-10 * scale, c
    assert np.abs(a["d2_S[2]"]).max() > 1e6    # loaded
    # the platen travel kept counting across the restart: 800 steps at 0.5 m/s
    dt = 0.25 * 1.2 * 0.004 / physics.p_wave_speed(6.0e9, 0.28, 2650.0)
    # the top platen starts with the scene's smooth ramp of 2e-4 s, (1 - cos(pi t/T))/2: the travel
    # sums it step by step, across the restart (its clock is in the restart record)
    t = dt * np.arange(800)
    ramp = np.where(t < 2.0e-4, 0.5 * (1 - np.cos(np.pi * t / 2.0e-4)), 1.0)
    strain = io.read_log(tmp_path / "rb" / "log.lammps").thermo("v_strain")[-1]
    assert abs(strain / (0.5 * dt * ramp.sum() / 0.1524) - 1) < 1e-6


def test_homogeneous_ucs_is_mohr_coulomb(tmp_path):
    """The homogeneous sample (frictionless platens, Table 1 strengths, criterion on the
    kernel-smoothed stress) peaks within 5% of the Mohr-Coulomb UCS 2c cos(phi)/(1 - sin(phi)) =
    241.4 MPa (issue 3's target): measured 233.1 MPa (-3.5%) at dx = 2 mm, failing in shear. On the
    unsmoothed particle stress it peaks at 218.5 MPa (-9.5%, particle-level stress noise). About
    2.5 minutes."""
    run_lmp(ROOT / "lammps-inputs" / "benchmarks" / "ucs_homogeneous.in", tmp_path,
            {"out": tmp_path / "ucs"})
    tab = io.read_dat(tmp_path / "ucs.dat")
    ucs = tab.header_value("(1-sin(phi))")
    assert abs(ucs / 241.421e6 - 1) < 1e-4
    peak = tab["stress"].max()
    assert abs(peak / ucs - 1) < 0.05, peak
    k = np.argmax(tab["stress"])
    after = slice(k, None)
    assert tab["cracks_shear"][after].max() > tab["cracks_tensile"][after].max()    # shear failure
    assert np.all(tab["cracks_shear"][:k] == 0)                                      # none before
