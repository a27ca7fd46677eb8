"""Outputs the field's tools open (issue 19): compute cdsph/atom against closed forms, every deck
family's <out>.dump opened by MDAnalysis with the columns a picture needs, cdsph vtk's files read
back by meshio, the opt-in crack pictures, and the compute's errors."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import cli, io, physics, reference, vtk

from conftest import BENCH, ROOT, assert_lammps_error, run_lmp

pytestmark = pytest.mark.filterwarnings("ignore:Reader has no dt information")
EXAMPLES = ROOT / "lammps-inputs" / "examples"
QYS = ROOT / "lammps-inputs" / "qys"
STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"
G = 9.81
C0_DAM = 10 * np.sqrt(2 * G * 2 * 0.146)
# %g: six significant digits in the dump, a relative rounding of at most 5e-6 per value
DUMP_ROUNDING = 5e-6

# one short run of each deck family: (folder, deck, -var values, the water's rho0 and c0 or None)
FAMILIES = {
    "dam_break": (BENCH, "dam_break.in", {"dx": 0.0146, "t_end": 0.05, "t_dump": 0.02},
                  (1000.0, C0_DAM)),
    "dam_break_stock": (BENCH, "dam_break_stock.in", {"dx": 0.0146, "t_end": 0.05, "t_dump": 0.02},
                        (1000.0, C0_DAM)),
    "hydrostatic_stock": (BENCH, "hydrostatic_stock.in", {"dx": 0.1, "t_end": 0.1, "t_dump": 0.05},
                          (1000.0, 40.0)),
    "ucs_intact": (BENCH, "ucs_intact.in", {"dx": 0.004, "t_end": 0.0005, "t_dump": 2e-4}, None),
    "hydrofrac_60": (BENCH, "hydrofrac_60.in", {"dx": 0.004, "t_end": 0.0005, "t_dump": 2e-4},
                     (1000.0, 600.0)),
    "oscillating_plate": (BENCH, "oscillating_plate.in",
                          {"dx": 0.004, "t_end": 0.02, "t_dump": 0.01}, None),
    "sliding_block": (BENCH, "sliding_block.in", {"dx": 0.02, "t_end": 0.02, "t_dump": 0.01}, None),
    "drop_block": (BENCH, "drop_block.in", {"t_end": 0.02, "t_dump": 0.01}, None),
    "impulse_wave": (BENCH, "impulse_wave.in", {"dx": 0.015, "t_end": 0.01, "t_dump": 0.005},
                     (1000.0, 40.0)),
    "eps_contours": (EXAMPLES, "eps_contours.in", {"dx": 0.02}, None),
    "qys_roof_45": (QYS, "qys_roof_45.in",
                    {"dx": 2.0, "t_balance": 0.005, "t_end": 0.02, "t_dump": 0.01},
                    (1000.0, 250.0)),
}


def _universe(path):
    import MDAnalysis as mda

    return mda.Universe(str(path), format="LAMMPSDUMP", additional_columns=True)


def _assert_tait(rho, p, rho0, c0, rounding=0.0):
    """p is the Tait pressure of rho, up to the dump's rounding of both (0: to round-off)."""
    B = physics.tait_B(rho0, c0)
    ref = physics.tait_pressure(rho, rho0, c0)
    tol = 7 * B * (rho / rho0) ** 7 * rounding + rounding * np.abs(p) + 1e-9 * B
    assert np.all(np.abs(p - ref) <= 1.01 * tol), np.max(np.abs(p - ref) - tol)


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_deck_dump_opens_in_mdanalysis(family, tmp_path):
    """Each family's <out>.dump (cdsph_dump.inc) opens in MDAnalysis with x y z and the columns
    a picture is coloured by: mass and radius, a density (rho), pressure, a stress invariant
    (sigma_*), damage, the crack state and the phase; the first frame is step 0, the last the
    end of the run. 2D: every particle at z = 0 (MDAnalysis puts the box's lower corner at 0, so z
    reads 0.5 in the decks' -0.5..0.5 box). Water particles carry the Tait pressure of their
    density with the deck's rho0 and c0 (pair sph/fluid-lj's, or compute cdsph/atom tait for the
    stock decks) to the dump's six digits."""
    folder, deck, vars_, water = FAMILIES[family]
    run_lmp(folder / deck, tmp_path, {**vars_, "out": tmp_path / "o"}, cwd=folder)
    frames = vtk.read_frames(tmp_path / "o.dump")
    u = _universe(tmp_path / "o.dump")
    assert u.trajectory.n_frames == len(frames) >= (1 if family == "eps_contours" else 2)
    assert frames[0].step == 0
    assert frames[-1].step == io.read_log(tmp_path / "log.lammps").runs[-1]["Step"][-1]
    ts = u.trajectory[-1]
    names = set(ts.data)
    assert {"mass", "radius", "rho", "pressure", "sigma_vm", "sigma1", "sigma2", "damage",
            "i_crack", "i_phase"} <= names, names
    assert any("rho" in n for n in names) and any("sigma" in n for n in names)
    assert u.atoms.positions.shape == (len(frames[-1].columns["id"]), 3)
    assert np.allclose(u.atoms.positions[:, 2], 0.5, atol=1e-6)
    # radius = sqrt(volume)/2, volume = m/rho (2D: per metre of depth): (2 r)^2 rho = m, to the
    # rounding of r (twice), rho and m
    d = ts.data
    assert np.allclose(4 * d["radius"] ** 2 * d["rho"], d["mass"], rtol=5 * DUMP_ROUNDING)
    if water:
        last = frames[-1].columns
        w = last["i_phase"] == 0
        assert w.sum() > 0
        _assert_tait(last["rho"][w], last["pressure"][w], *water, rounding=DUMP_ROUNDING)
        assert np.all(last["sigma_vm"][w] == 0.0)      # -P I: no deviator


def test_dump_ends_with_the_final_state(tmp_path):
    """The dump's last frame is the state at the end of the run when t_end is no multiple of
    t_dump (cdsph_dump_end.inc appends it): the same step and positions as <out>.final.dump; with
    -var image 1 a picture for each frame, that one included."""
    run_lmp(BENCH / "dam_break.in", tmp_path, {"dx": 0.0146, "t_end": 0.03, "t_dump": 0.02,
                                                "image": 1, "out": tmp_path / "o"})
    frames = vtk.read_frames(tmp_path / "o.dump")
    final = vtk.read_frames(tmp_path / "o.final.dump")[-1]
    assert len(frames) == 3 and frames[0].step == 0
    assert frames[-1].step == final.step and final.step % frames[1].step != 0
    assert sorted(int(p.name.split(".")[1]) for p in tmp_path.glob("o.*.png")) == [
        f.step for f in frames]
    a, b = frames[-1].columns, final.columns
    oa, ob = np.argsort(a["id"]), np.argsort(b["id"])
    assert np.allclose(a["x"][oa], b["x"][ob], rtol=DUMP_ROUNDING, atol=1e-12)


# ---------------------------------------------------------------------------- compute cdsph/atom

E, NU, RHO_R = 1.0e9, 0.25, 2500.0
K = physics.bulk_modulus(E, NU)
SIGMA, TAU = 10.0e6, 2.0e6       # uniaxial compression along y, in-plane shear
C0_W = 40.0

# rock (type 1 intact, type 2 with damage 0.5 by d_dmg, type 3 DPs), water (type 4) at densities
# 1000 (1 + 1e-4 id mod 50), boundary particles (type 5); the rock's state is the uniaxial stress
# -SIGMA along y with shear TAU: S = (SIGMA/3, -2 SIGMA/3, SIGMA/3, TAU), P = SIGMA/3
COMPUTE_DECK = """
units si
dimension 2
atom_style sph
boundary f f p
atom_modify map array
newton on
region box block -0.2 0.8 -0.2 0.2 -0.5 0.5 units box
create_box 5 box
lattice sq 0.01 origin 0.5 0.5 0.0
region r1 block -0.1 0.0 -0.1 0.1 INF INF units box
region r2 block 0.0 0.1 -0.1 0.1 INF INF units box
region r3 block 0.1 0.2 -0.1 0.1 INF INF units box
region wt block 0.3 0.5 -0.1 0.1 INF INF units box
region bd block 0.5 0.53 -0.1 0.1 INF INF units box
create_atoms 1 region r1
create_atoms 2 region r2
create_atoms 3 region r3
create_atoms 4 region wt
create_atoms 5 region bd
mass 1*3 0.25
mass 4*5 0.1
reset_atoms id sort yes
include {state}
set type 1*3 i_phase 1
set type 3 i_phase 2
set type 1*3 d_rho0 {rho_r}
set type 1*3 sph/rho {rho}
set type 1*3 d2_S[1] {s1}
set type 1*3 d2_S[2] {s2}
set type 1*3 d2_S[3] {s1}
set type 1*3 d2_S[4] {tau}
set type 2 d_dmg 0.5
set type 4 i_phase 0
set type 5 i_phase 3
set type 4*5 d_rho0 1000
variable rw atom 1000*(1+1e-4*(id%50))
set type 4*5 sph/rho v_rw
{pair}
neighbor 0.005 bin
compute cd all cdsph/atom pressure sigma_vm sigma1 sigma2 sxx syy szz sxy damage crack phase rho
compute ct all cdsph/atom pressure tait 1000 30
fix integrate all cdsph/integrate
timestep 1e-8
run 0
write_dump all custom {out} id type c_cd[*] c_ct modify sort id format float %.17g
"""


ROCK_WATER = f"""pair_style hybrid/overlay sph/rock-damage sph/fluid-lj kernel cubic
pair_coeff 1*3 1*3 sph/rock-damage {RHO_R} {E} {NU} 0.012 dp 0.01
pair_coeff * * sph/fluid-lj 1000 {C0_W} 0.012 r0 0.01"""


def _deck(out, pair=ROCK_WATER):
    rho = RHO_R * (1 + SIGMA / 3 / K)
    return rho, COMPUTE_DECK.format(state=STATE, rho_r=RHO_R, rho=repr(rho), s1=repr(SIGMA / 3),
                                    s2=repr(-2 * SIGMA / 3), tau=repr(TAU), pair=pair, out=out)


def _compute_run(tmp_path, np_):
    rho, deck = _deck(tmp_path / "c.dump")
    p = run_lmp(None, tmp_path, stdin=deck, np=np_)
    return vtk.read_frames(tmp_path / "c.dump")[-1].columns, rho, p.stdout


@pytest.mark.parametrize("np_", [1, 2])
def test_compute_matches_closed_forms(tmp_path, np_):
    """compute cdsph/atom on a set state, 1 and 2 ranks, to round-off (1e-9 of the stress):
    rock: pressure K (rho/rho0 - 1) of the rock pair's type (= SIGMA/3: the density set for it),
    von Mises sqrt(SIGMA^2 + 3 TAU^2) of the uniaxial state with shear (szz = 0 in plane strain
    here), in-plane principal stresses -SIGMA/2 +- sqrt(SIGMA^2/4 + TAU^2); with damage D = 0.5 the
    nominal stress (1 - D) sigma (the residual of a state with no tension but only one compressive
    principal stress is 0: no confinement), a DP the stress of its frozen state and damage 1;
    water: the Tait pressure of pair sph/fluid-lj's rho0 1000 and c0 40 (not the 'tait 1000 30'
    of the second compute: the pair that models a particle comes first), boundary particles 0 from
    the styles and the Tait pressure of 'tait 1000 30' from the second compute."""
    c, rho, _ = _compute_run(tmp_path, np_)
    t = c["type"].astype(int)
    p, vm, s1, s2 = (c[f"c_cd[{k}]"] for k in (1, 2, 3, 4))
    sxx, syy, szz, sxy = (c[f"c_cd[{k}]"] for k in (5, 6, 7, 8))
    dmg, crack, phase, rho_c = (c[f"c_cd[{k}]"] for k in (9, 10, 11, 12))
    tol = 1e-9 * SIGMA
    P = K * (rho / RHO_R - 1)
    assert abs(P - SIGMA / 3) < tol
    r = np.sqrt(SIGMA ** 2 / 4 + TAU ** 2)
    for types, f, d in (((1, 3), 1.0, 0.0), ((2,), 0.5, 0.5)):
        m = np.isin(t, types)
        assert m.sum() == 200 * len(types)
        assert np.allclose(p[m], f * SIGMA / 3, rtol=0, atol=tol)
        assert np.allclose(vm[m], f * np.sqrt(SIGMA ** 2 + 3 * TAU ** 2), rtol=0, atol=tol)
        assert np.allclose(s1[m], f * (-SIGMA / 2 + r), rtol=0, atol=tol)
        assert np.allclose(s2[m], f * (-SIGMA / 2 - r), rtol=0, atol=tol)
        assert np.allclose(np.column_stack([sxx[m], syy[m], szz[m], sxy[m]]),
                           f * np.array([0.0, -SIGMA, 0.0, TAU]), rtol=0, atol=tol)
        assert np.all(rho_c[m] == rho)
    assert np.all(dmg[t == 1] == 0) and np.all(dmg[t == 2] == 0.5) and np.all(dmg[t == 3] == 1)
    assert np.all(phase[t == 3] == 2) and np.all(crack == 0)
    w, b = t == 4, t == 5
    _assert_tait(rho_c[w], p[w], 1000.0, C0_W)
    assert np.all(vm[w] == 0) and np.all(s1[w] == -p[w]) and np.all(s2[w] == -p[w])
    assert np.all(p[b] == 0) and np.all(vm[b] == 0)
    _assert_tait(rho_c[b], c["c_ct"][b], 1000.0, 30.0)
    assert np.array_equal(c["c_ct"][~b], p[~b])


def test_compute_same_on_two_ranks(tmp_path):
    """The set state read on 1 and on 2 ranks: every column bit for bit (a per-atom compute of
    local particles only)."""
    a = _compute_run(tmp_path / "one", 1)[0]
    b = _compute_run(tmp_path / "two", 2)[0]
    for k in a:
        assert np.array_equal(a[k], b[k]), k


@pytest.fixture(scope="module")
def hydrostatic_runs(tmp_path_factory):
    """hydrostatic.in at dx 1/15 m to t = 1 s (settled for 0.5 s with drag, 0.5 s free), 1 and 2
    ranks; the dump's last frame."""
    out = {}
    for np_ in (1, 2):
        d = tmp_path_factory.mktemp(f"hydro{np_}")
        run_lmp(BENCH / "hydrostatic.in", d, {"dx": 0.0666666666667, "t_end": 1.0,
                                              "t_dump": 1.0, "out": d / "h"}, np=np_)
        out[np_] = vtk.read_frames(d / "h.dump")[-1].columns
    return out


@pytest.mark.parametrize("np_", [1, 2])
def test_compute_pressure_of_the_water_column(hydrostatic_runs, np_):
    """The water column's particle pressures against exact compressible hydrostatics,
    P = B ((1 + 6 k d / 7)^(7/6) - 1) at depth d below the compressed surface Hc (rho0 g d to
    0.3%): every particle deeper than the kernel support 2h, within 1% of rho0 g H (the target of
    the deck's probes, issue 2). Measured at 1 rank: largest 0.48%, mean +0.35%; nearer the
    surface the kernel is truncated (up to 3.2%). The stress of water is -P I: sigma_vm 0."""
    c = hydrostatic_runs[np_]
    rho0, c0, H, dx = 1000.0, 40.0, 1.0, 1 / 15
    B = physics.tait_B(rho0, c0)
    k = rho0 * G / B
    Hc = 7 / (6 * k) * ((1 + k * H) ** (6 / 7) - 1)
    w = c["i_phase"] == 0
    y, p = c["y"][w], c["pressure"][w]
    deep = Hc - y > 2 * 2 * dx
    assert deep.sum() > 150
    err = (p - reference.hydrostatic_pressure(Hc - y, rho0, c0)) / (rho0 * G * H)
    assert np.max(np.abs(err[deep])) < 0.01, np.max(np.abs(err[deep]))
    assert np.all(c["sigma_vm"][w] == 0)


@pytest.mark.parametrize("np_", [1, 2])
def test_compute_stress_of_a_uniaxially_loaded_block(tmp_path, np_):
    """ucs_homogeneous.in (elastic at these strains: 39 MPa of its 241 MPa strength), frictionless
    platens, free sides: the sample's middle half is in uniaxial stress, sigma_yy = -S with S the
    platens' reaction (the .dat's stress), sigma_xx = 0 and, in plane strain, sigma_zz = nu
    sigma_yy. Its particles' mean sigma_vm against S sqrt(1 - nu + nu^2), mean sigma2 (in-plane
    minor principal) against -S, sigma1 against 0 and the pressure against S (1 + nu)/3, each
    within 2% of S at 0.5, 1, 1.5 and 2 ms. Measured at dx 4 mm (1 rank): 0.2-0.6%, the
    sample's stress waves (the particle scatter of sigma_vm is 0.8-1.4%)."""
    run_lmp(BENCH / "ucs_homogeneous.in", tmp_path,
            {"dx": 0.004, "t_end": 0.002, "t_dump": 5e-4, "dt_out": 1e-6, "dump_time": 1,
             "out": tmp_path / "u"}, np=np_)
    tab = np.loadtxt(tmp_path / "u.dat")
    H, W, dx, nu = 0.1524, 0.0762, 0.004, 0.28
    frames = vtk.read_frames(tmp_path / "u.dump")
    assert len(frames) == 5 and frames[-1].time == pytest.approx(0.002, rel=1e-3)
    for fr in frames[1:]:
        c = fr.columns
        S = np.interp(fr.time, tab[:, 0], tab[:, 2])
        m = (c["i_phase"] == 1) & (np.abs(c["y"] - H / 2) < H / 4) & (c["x"] > 2 * dx) & (
            c["x"] < W - 2 * dx)
        assert m.sum() > 250 and S > 5e6
        assert abs(c["sigma_vm"][m].mean() - S * np.sqrt(1 - nu + nu ** 2)) < 0.02 * S
        assert abs(c["sigma2"][m].mean() + S) < 0.02 * S
        assert abs(c["sigma1"][m].mean()) < 0.02 * S
        assert abs(c["pressure"][m].mean() - S * (1 + nu) / 3) < 0.02 * S


@pytest.mark.parametrize("args, expected", [
    ("foo", "Compute cdsph/atom: unknown attribute 'foo', expected rho, volume, pressure"),
    ("pressure sigma3", "Compute cdsph/atom: sigma3 is the third principal stress of a 3D run"),
    ("pressure tait 1000", "Illegal compute cdsph/atom tait (rho0 c0) command: missing argument"),
    ("tait -1 40", "Compute cdsph/atom tait: expected rho0 > 0 (kg/m^3), got -1"),
    ("tait 1000 0", "Compute cdsph/atom tait: expected c0 > 0 (m/s), got 0"),
    ("tait 1000 abc", "Expected floating point parameter instead of 'abc'"),
])
def test_compute_refuses_bad_arguments(tmp_path, args, expected):
    assert_lammps_error(tmp_path, "units si\ndimension 2\natom_style sph\n"
                        "region box block 0 1 0 1 -0.1 0.1\ncreate_box 1 box\n"
                        f"compute c all cdsph/atom {args}", expected)


def test_compute_needs_sph_and_the_phase(tmp_path):
    assert_lammps_error(tmp_path / "a", "units si\natom_style atomic\nregion box block 0 1 0 1 0 1"
                        "\ncreate_box 1 box\ncompute c all cdsph/atom",
                        "Compute cdsph/atom requires atom_style sph (per-atom rho)")
    assert_lammps_error(tmp_path / "b", "units si\ndimension 2\natom_style sph\n"
                        "region box block 0 1 0 1 -0.1 0.1\ncreate_box 1 box\nmass 1 1\n"
                        "compute c all cdsph/atom\ncompute r all reduce sum c_c[1]\n"
                        "thermo_style custom step c_r\nrun 0",
                        "Compute cdsph/atom requires the per-atom integer vector 'phase'")


def test_compute_warns_about_particles_no_style_models(tmp_path):
    """Water particles (phase 0) with no water pair style read 0, and the compute says so once,
    with their count (400 of type 4; the rock pair's coefficients for every type do not model
    water)."""
    _, deck = _deck(tmp_path / "c.dump", "pair_style sph/rock-damage\n"
                    f"pair_coeff * * {RHO_R} {E} {NU} 0.012 dp 0.01")
    # (fix cdsph/integrate would refuse the water: it is not integrated in run 0 either)
    p = run_lmp(None, tmp_path, stdin=deck.replace("fix integrate all cdsph/integrate\n", ""))
    text = " ".join(p.stdout.split())
    assert text.count("WARNING: Compute cdsph/atom cd: 400 water, 0 rock and 0 DP particles are "
                      "of types that no CDSPH pair style models") == 1, p.stdout[-2000:]
    c = vtk.read_frames(tmp_path / "c.dump")[-1].columns
    w = c["type"] == 4
    assert np.all(c["c_cd[1]"][w] == 0) and np.all(c["c_cd[1]"][~w & (c["type"] < 4)] > 0)


# ---------------------------------------------------------------------------- cdsph vtk, pictures

def test_cdsph_vtk_round_trip(tmp_path):
    """cdsph vtk writes one .vtu per frame and a .pvd whose times are the dump's ITEM: TIME
    (-var dump_time 1); meshio reads each .vtu back with the frame's particles (x y z) and every
    per-atom column of the dump as point data, the values as written (float64 of the dump's
    text)."""
    import meshio

    run_lmp(BENCH / "dam_break.in", tmp_path, {"dx": 0.0146, "t_end": 0.04, "t_dump": 0.02,
                                                "dump_time": 1, "out": tmp_path / "o"})
    assert cli.main(["vtk", str(tmp_path / "o.dump"), "-o", str(tmp_path / "vtk")]) == 0
    frames = vtk.read_frames(tmp_path / "o.dump")
    import xml.etree.ElementTree as ET

    sets = ET.parse(tmp_path / "vtk" / "o.pvd").getroot().find("Collection")
    assert [float(s.get("timestep")) for s in sets] == [f.time for f in frames]
    assert frames[-1].time == pytest.approx(0.04, rel=0.01)
    for s, fr in zip(sets, frames):
        m = meshio.read(tmp_path / "vtk" / s.get("file"))
        cols = fr.columns
        assert m.points.shape == (fr.n, 3)
        assert np.array_equal(m.points[:, 0], cols["x"]) and np.array_equal(m.points[:, 2], cols["z"])
        assert set(m.point_data) == (set(cols) - {"x", "y", "z"}) | {"velocity"}
        for name, v in cols.items():
            if name not in ("x", "y", "z"):
                assert np.array_equal(m.point_data[name], v), name
        assert np.array_equal(m.point_data["velocity"][:, 1], cols["vy"])


def test_cdsph_vtk_refuses_what_is_not_a_dump(tmp_path, capsys):
    (tmp_path / "a.dat").write_text("# time x\n0 1\n")
    with pytest.raises(SystemExit) as e:
        cli.main(["vtk", str(tmp_path / "a.dat"), "-o", str(tmp_path / "v")])
    assert e.value.code == 2
    assert "expected a LAMMPS text dump" in capsys.readouterr().err


def test_crack_pictures(tmp_path):
    """-var image 1: a PNG of the crack pattern per dump frame (dump image, 1024 x 1024). The
    dam break has water (light blue, hue 195 deg) and walls (grey) and no rock: of the drawn
    (not white) pixels, the water's hue takes about its share of the particles (186 of 824 at this
    spacing; measured 20%), greys most of the rest, and next to no pixel has the cracks' red or
    blue hue."""
    import matplotlib.image as mpimg
    from matplotlib.colors import rgb_to_hsv

    run_lmp(BENCH / "dam_break.in", tmp_path, {"dx": 0.0146, "t_end": 0.02, "t_dump": 0.02,
                                                "image": 1, "out": tmp_path / "o"})
    pngs = sorted(tmp_path.glob("o.*.png"))
    assert len(pngs) == 2
    img = mpimg.imread(pngs[-1])[:, :, :3]
    assert img.shape == (1024, 1024, 3)
    hsv = rgb_to_hsv(img.reshape(-1, 3))
    drawn = hsv[hsv[:, 2] < 0.97]                      # the background is white
    hue, sat = drawn[:, 0] * 360, drawn[:, 1]
    water = np.mean((sat > 0.5) & (np.abs(hue - 195) < 15))
    grey = np.mean(sat < 0.1)
    assert 0.1 < water < 0.4 and grey > 0.5, (water, grey)
    # (edge pixels of the light blue spheres reach hue 240: a few in 10^5)
    assert np.mean((sat > 0.5) & ((hue < 15) | (hue > 345) | (np.abs(hue - 240) < 15))) < 1e-3
