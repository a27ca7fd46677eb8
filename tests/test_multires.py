"""Particles of two spacings in one run (issue 16, multi-resolution): each band is its own type
with its own h and mass; the type pairs across bands are mixed from each band's pair_coeff with
`pair_modify mix arithmetic` (the mean h, dp, d0, ...), so every pair force stays antisymmetric.

- Momentum: a block of two bands (spacing 1 cm and 2 cm) with a non-uniform velocity field and
  nothing outside it keeps its total momentum to round-off, for the rock, the water and DPs in
  contact (conservation law; tolerance 1e-12 of the momentum scale sum m |v|).
- Without `pair_modify mix arithmetic` a missing cross pair is still an error naming how to mix.
- The oscillating plate with its free half at twice the spacing keeps the uniform plate's period
  within 1% (the issue's target).
- The water column across two bands (hydrostatic_bands.in) against exact compressible
  hydrostatics: the target of the issue is 1% at both probes; the bottom probe meets it, the mid
  probe 0.1 m below the interface does not (strict xfail with the measurement; cause in
  docs/validation.md#multi-resolution), nor with 300 iterations of fix cdsph/relax (-var relax
  300; strict xfail: +3.03%; the bottom probe +0.81%).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from cdsph import io, rock
from conftest import BENCH, ROOT, assert_lammps_error, error_box, run_lmp

STATE = f"include {ROOT / 'lammps-inputs' / 'cdsph_state.inc'}\n"


def two_bands(phase, rho, pair, steps=300):
    """A 0.2 x 0.1 m block, 1 cm spacing for x < 0.1 (type 1), 2 cm beyond (type 2), phase
    ``phase``, with a smooth non-uniform velocity field; prints the total momentum."""
    return f"""units si
dimension 2
atom_style sph
atom_modify map array
boundary f f p
region box block -0.5 0.7 -0.5 0.6 -0.1 0.1
create_box 2 box
lattice sq 0.01 origin 0.5 0.5 0
region fine block 0 0.1 0 0.1 INF INF units box
create_atoms 1 region fine
lattice sq 0.02 origin 0.5 0.5 0
region coarse block 0.1 0.2 0 0.1 INF INF units box
create_atoms 2 region coarse
mass 1 {rho * 1e-4}
mass 2 {rho * 4e-4}
{STATE}set group all i_phase {phase}
set group all sph/rho {rho}
set group all d_rho0 {rho}
set group all d_wfac 1.0
variable vx atom 0.5*sin(31*x+17*y)
variable vy atom 0.5*cos(23*x-13*y)
velocity all set v_vx v_vy 0 units box
{pair}
pair_modify mix arithmetic
neighbor 0.01 bin
neigh_modify every 1 delay 0 check yes
fix i all cdsph/integrate
cdsph/timestep
variable px atom mass*vx
variable py atom mass*vy
variable pm atom mass*sqrt(vx*vx+vy*vy)
compute p all reduce sum v_px v_py v_pm
thermo_style custom step c_p[1] c_p[2] c_p[3]
thermo_modify format float %.17g
thermo 50
run {steps}
"""


def momentum(out):
    rows = [ln.split() for ln in out.splitlines() if re.match(r"^\s*\d+\s+[-0-9.e+]+\s+", ln)]
    a = np.array([[float(v) for v in r[:4]] for r in rows if len(r) >= 4])
    assert len(a) >= 2, out[-2000:]
    return a


CASES = {
    "rock": (1, 2500.0, "pair_style sph/rock-damage artstress 0.3 4\n"
             "pair_coeff 1 1 2500 1e9 0.25 0.012 dp 0.01\n"
             "pair_coeff 2 2 2500 1e9 0.25 0.024 dp 0.02"),
    "water": (0, 1000.0, "pair_style sph/fluid-lj kernel wendland delta 0.1\n"
              "pair_coeff 1 1 1000 20 0.02\npair_coeff 2 2 1000 20 0.04"),
    "dp": (2, 2500.0, "pair_style sph/dp-contact\n"
           "pair_coeff 1 1 1e7 1e7 0.5 0.01\npair_coeff 2 2 1e7 1e7 0.5 0.02"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_two_bands_keep_momentum(tmp_path, case):
    phase, rho, pair = CASES[case]
    out = run_lmp(None, tmp_path, stdin=two_bands(phase, rho, pair), timeout=120).stdout
    assert "Generated 1 of 1 mixed pair_coeff terms from arithmetic mixing rule" in out
    a = momentum(out)
    scale = a[0, 3]
    drift = np.max(np.abs(a[:, 1:3] - a[0, 1:3])) / scale
    assert drift < 1e-12, f"momentum drift {drift:.3g} of sum m|v| = {scale:.4g}"


def test_cross_pair_without_mixing_names_the_remedy(tmp_path):
    assert_lammps_error(
        tmp_path, error_box(2) + STATE + "pair_style sph/rock-damage\n"
        "pair_coeff 1 1 2500 1e9 0.25 0.012 dp 0.01\npair_coeff 2 2 2500 1e9 0.25 0.024 dp 0.02\n"
        "create_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0",
        "give 1 1 and 2 2 and 'pair_modify mix arithmetic' to mix it from them")


def hydrostatic_bands(tmp_path, **extra):
    run_lmp(BENCH / "hydrostatic_bands.in", tmp_path, vars={"out": tmp_path / "hb", **extra},
            timeout=300)
    text = (tmp_path / "hb.dat").read_text()
    ref = re.search(r"p_bottom = ([0-9.]+) Pa .* p_mid = ([0-9.]+) Pa", text)
    rows = np.loadtxt(tmp_path / "hb.dat", comments="#")
    last = rows[rows[:, 0] >= 0.75 * rows[-1, 0]]    # the last quarter (undamped half)
    return (last[:, 1].mean() / float(ref.group(1)) - 1, last[:, 2].mean() / float(ref.group(2)) - 1)


@pytest.fixture(scope="module")
def bands(tmp_path_factory):
    return hydrostatic_bands(tmp_path_factory.mktemp("hb"))


def test_water_column_across_bands_bottom(bands):
    """Mean over the last quarter; measured 2026-12-15: +0.34% (uniform 1/30 m, last row: +0.14%)."""
    assert abs(bands[0]) < 0.01, f"bottom probe {bands[0]:+.2%} of exact hydrostatics"


@pytest.mark.xfail(strict=True, reason="measured -2.64% (mean of the last quarter) at the mid probe 0.1 m below the band "
                   "interface (target 1%): the SPH pressure sum is not zero-order consistent at "
                   "the 2:1 spacing jump (docs/validation.md#multi-resolution)")
def test_water_column_across_bands_mid(bands):
    assert abs(bands[1]) < 0.01, f"mid probe {bands[1]:+.2%} of exact hydrostatics"


@pytest.fixture(scope="module")
def bands_relaxed(tmp_path_factory):
    return hydrostatic_bands(tmp_path_factory.mktemp("hbr"), relax=300)


def test_water_column_across_bands_bottom_relaxed(bands_relaxed):
    """The same column after 300 iterations of fix cdsph/relax (-var relax 300: the water between
    4 dx above the floor and 4 dx_coarse below H, 0.2 m beside each side wall held). Measured
    2026-12-15: +0.81%."""
    assert abs(bands_relaxed[0]) < 0.01, f"bottom probe {bands_relaxed[0]:+.2%}"


@pytest.mark.xfail(strict=True, reason="measured +3.03% (mean of the last quarter) at the mid probe "
                   "with -var relax 300 (target 1%): the relaxation takes the interface's "
                   "spurious acceleration from 2.31 g to 0.24 g at the set-up (bench/"
                   "relax_interface.py), yet the column settles with the mid probe off by as much "
                   "as without it, of the other sign (docs/validation.md#multi-resolution)")
def test_water_column_across_bands_mid_relaxed(bands_relaxed):
    assert abs(bands_relaxed[1]) < 0.01, f"mid probe {bands_relaxed[1]:+.2%} of exact hydrostatics"


def test_mixed_pairs_survive_a_restart(tmp_path):
    """A rock run of two bands split by write_restart / read_restart: the restart file holds the
    mixed pair (written as set) and the continuation equals the same two runs in one process bit
    for bit (positions and velocities)."""
    phase, rho, pair = CASES["rock"]
    base = two_bands(phase, rho, pair).rsplit("run ", 1)[0]
    dump = "write_dump all custom {} id x y vx vy modify sort id format float %.17g\n"
    one = base + "run 150\nrun 150\n" + dump.format(tmp_path / "one.dump")
    run_lmp(None, tmp_path / "one", stdin=one, timeout=120)
    first = base + f"run 150\nwrite_restart {tmp_path / 'mid.restart'}\n"
    run_lmp(None, tmp_path / "first", stdin=first, timeout=120)
    second = (f"read_restart {tmp_path / 'mid.restart'}\n" + STATE +
              "neighbor 0.01 bin\nneigh_modify every 1 delay 0 check yes\n"
              "fix i all cdsph/integrate\ncdsph/timestep\nrun 150\n" +
              dump.format(tmp_path / "two.dump"))
    out = run_lmp(None, tmp_path / "second", stdin=second, timeout=120).stdout
    # the restart file holds the mixed pair as set: nothing is mixed again
    assert "Generated 0 of 1 mixed pair_coeff terms" in out, out[-2000:]
    a = np.loadtxt(tmp_path / "one.dump", skiprows=9)
    b = np.loadtxt(tmp_path / "two.dump", skiprows=9)
    assert a.shape == b.shape and np.array_equal(a, b), np.abs(a - b).max()


def test_plate_across_two_bands_keeps_its_period(tmp_path):
    """oscillating_plate.in at dx 2 mm (H/10) against the same plate with its free half
    (x > L/2) at 4 mm (H/5): the issue's target, the period within 1% of the uniform plate's.
    Measured 2026-12-15: 0.27026 s against 0.26870 s, +0.58%, with half the particles past L/2."""
    periods = []
    for name, extra in (("uniform", {}), ("bands", {"dx_coarse": 0.004})):
        run_lmp(BENCH / "oscillating_plate.in", tmp_path / name,
                {"out": tmp_path / name / "p", "dx": 0.002, "t_dump": 0, **extra}, timeout=300)
        tab = io.read_dat(tmp_path / name / "p.dat")
        o = rock.oscillation(tab["time"], tab["tip_y"])
        assert o.nperiods >= 1.0
        periods.append(o.period)
    assert abs(periods[1] / periods[0] - 1) < 0.01, periods


HYBRID = ("pair_style hybrid/overlay sph/rock-damage artstress 0.3 4 sph/dp-contact\n"
          "pair_coeff 1 1 sph/rock-damage 2500 1e9 0.25 0.012 dp 0.01\n"
          "pair_coeff 2 2 sph/rock-damage 2500 1e9 0.25 0.024 dp 0.02\n"
          "pair_coeff 1 2 sph/rock-damage mix\n"
          "pair_coeff 1 1 sph/dp-contact 1e7 1e7 0.5 0.01\n"
          "pair_coeff 2 2 sph/dp-contact 1e7 1e7 0.5 0.02\n"
          "pair_coeff 1 2 sph/dp-contact mix")


def test_hybrid_bands_mixed_by_pair_coeff_keep_momentum(tmp_path):
    """Under pair hybrid/overlay a sub-style acts on a type pair only through a pair_coeff of its
    own, so the bands' cross pairs are given as 'pair_coeff 1 2 <style> mix' (the QYS windows do
    this): rock with contact, half the particles DPs, momentum to round-off."""
    deck = two_bands(1, 2500.0, HYBRID).replace(
        "velocity all set", "set group all i_phase 2\nset type 1 i_phase 1\nvelocity all set")
    out = run_lmp(None, tmp_path, stdin=deck, timeout=120).stdout
    a = momentum(out)
    assert np.max(np.abs(a[:, 1:3] - a[0, 1:3])) / a[0, 3] < 1e-12


@pytest.mark.parametrize("coeffs,expected", [
    ("pair_coeff 1 1 2500 1e9 0.25 0.012 dp 0.01\npair_coeff 1 2 mix 0.5",
     "Pair coeff sph/rock-damage: 'mix' takes no values, got '0.5'"),
    ("pair_coeff 1 1 2500 1e9 0.25 0.012 dp 0.01\npair_coeff 1 1 mix",
     "Pair coeff sph/rock-damage 1 1 mix: no pair of two different types"),
])
def test_mix_keyword_errors(tmp_path, coeffs, expected):
    assert_lammps_error(tmp_path, error_box(2) + STATE + "pair_style sph/rock-damage\n" + coeffs +
                        "\ncreate_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0", expected)


def test_mix_without_both_types_names_them(tmp_path):
    """Under hybrid the other sub-style can give type 2 its only pair_coeff; the rock style's
    mix of 1 2 then has no 2 2 to mix from."""
    assert_lammps_error(
        tmp_path, error_box(2) + STATE +
        "pair_style hybrid/overlay sph/rock-damage sph/dp-contact\n"
        "pair_coeff 1 1 sph/rock-damage 2500 1e9 0.25 0.012 dp 0.01\n"
        "pair_coeff 1 2 sph/rock-damage mix\npair_coeff * * sph/dp-contact 1e7 1e7 0.5 0.01\n"
        "create_atoms 1 single 0.5 0.5 0\nmass * 1\nrun 0",
        "Pair style sph/rock-damage: types 1 2 are mixed from 1 1 and 2 2: give both their own "
        "pair_coeff")


def total_mass(dump, size=70.0):
    """Mass and count of the particles inside the 70 x 70 m domain (the faces' rows, 3 dx thick,
    lie outside it)."""
    frame = io.read_dump(dump)[-1]
    x, y = frame["x"], frame["y"]
    inside = (x > 0) & (x < size) & (y > 0) & (y < size)
    return frame["mass"][inside].sum(), int(inside.sum())


@pytest.mark.parametrize("fine,uniform", [(1.0, 1.0), (0.5, 0.5)], ids=["two-bands", "three-bands"])
def test_qys_windows_fill_the_domain(tmp_path, fine, uniform):
    """qys_roof_0 with dx 2 m outside and windows at 1 m (two bands) or at 0.5 m with a 1 m shell
    (three bands) against the uniform scene at the windows' spacing: the bands fill the same
    domain, so the mass inside it (rock, bedding, cave water; the excavated tunnel removed) agrees
    within 1% (the staircase of the cave's disc and of the tunnel's outline cut from different
    lattices), and the banded scene holds fewer particles."""
    qys = ROOT / "lammps-inputs" / "qys"
    common = {"t_balance": 0.004, "t_end": 0.002, "t_dump": 0.002}
    runs = {}
    for name, v in (("uniform", {"dx": uniform}), ("bands", {"dx": 2.0, "dx_fine": fine})):
        out = run_lmp(qys / "qys_roof_0.in", tmp_path / name, cwd=qys, timeout=300,
                      vars={**common, **v, "out": tmp_path / name / "q"}).stdout
        runs[name] = total_mass(tmp_path / name / "q.dump")
    (m_u, n_u), (m_b, n_b) = runs["uniform"], runs["bands"]
    assert abs(m_b / m_u - 1) < 0.01, (m_b, m_u)
    assert n_b < 0.8 * n_u, (n_b, n_u)


@pytest.mark.parametrize("dx,fine,lw", [(2.0, 0.7, 14), (2.0, 1.0, 2)], ids=["three-bands-0.7", "two-bands-1"])
def test_qys_band_edges_meet_every_lattice_half_a_spacing_away(tmp_path, dx, fine, lw):
    """The windows' and the shell's edges lie on multiples of Lw, the smallest multiple of dx that
    is one of each band's spacing, so that neighbouring bands' rows meet at their mean spacing:
    no particle's nearest neighbour closer than the smaller of the two spacings (1% for the
    handful of steps that have moved them). With edges on multiples of dx only, dx_fine 0.35 and
    0.4 m (dx 1 m) put pairs at 0.71 and 0.64 of the fine spacing, and the in-situ state broke
    (docs/qys.md, "Band edges"). Here dx 2 m with 0.7 m windows and a 1.4 m shell (Lw 14 m), and
    the aligned two-band case (Lw = dx)."""
    from scipy.spatial import cKDTree
    qys = ROOT / "lammps-inputs" / "qys"
    out = run_lmp(qys / "qys_roof_0.in", tmp_path, cwd=qys, timeout=300,
                  vars={"dx": dx, "dx_fine": fine, "sfac": 1, "t_balance": 0.0002,
                        "t_end": 0.0001, "t_dump": 0.0001, "out": tmp_path / "q"}).stdout
    assert f"band edges on multiples of {lw:g} m" in out
    f = io.read_dump(tmp_path / "q.dump")[0]
    xy = np.c_[f["x"], f["y"]]
    s = np.where(f["i_phase"] == 0, np.sqrt(f["mass"] / 1000.0), np.sqrt(f["mass"] / 2500.0))
    d, j = cKDTree(xy).query(xy, k=2)
    ratio = d[:, 1] / np.minimum(s, s[j[:, 1]])
    assert ratio.min() > 0.99, ratio.min()


def test_qys_band_spacing_without_a_common_multiple_is_refused(tmp_path):
    """dx_fine 0.33 m with dx 1 m: no multiple of dx up to 10 dx is one of 0.33 and 0.66 m, so the
    bands cannot meet; cdsph/bands says so before any particle is made."""
    qys = ROOT / "lammps-inputs" / "qys"
    p = run_lmp(qys / "qys_roof_0.in", tmp_path, cwd=qys, check=False,
                vars={"dx": 1.0, "dx_fine": 0.33, "out": tmp_path / "q"})
    assert p.returncode != 0 and "cdsph/bands: no multiple of dx 1 up to 10 dx" in p.stdout, \
        p.stdout[-600:]
    assert not re.search(r"Created \d+ atoms", p.stdout) and "particles of type" not in p.stdout
