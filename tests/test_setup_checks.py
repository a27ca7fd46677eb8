"""Lengths far from the particle spacing are named at the start of the first run (issue 18,
items 3 and 4). Each pair style compares its lengths with the spacing its own particles' mass and
density give, (m / rho)^(1/dim) (src/cdsph_checks.h), and the water pair looks for walls that do
not fill the kernel support. Before these checks every case below ran on and ended steps later
in "Lost atoms" or a time-step message that named neither the cause nor the keyword, or (the thin
wall) in a bottom pressure 2.5% low that oscillates.

Each case asserts the warning's text (the keyword, its value and how many spacings it is); the
shipped decks, run for a few steps, must give none of these warnings: the ranges (h 0.5-3, dp
2/3-1.5, d0 0.5-2, r0 0.5-1.1 spacings; the wall test's thresholds) were chosen so that every deck
passes while the cases of the issue do not.
"""

from __future__ import annotations

import re

import pytest

from conftest import BENCH, ROOT, run_lmp

QYS = ROOT / "lammps-inputs" / "qys"
STATE = f"include {ROOT / 'lammps-inputs' / 'cdsph_state.inc'}\n"


def block(dim=2, dx=0.01, phase=1, rho=2500.0, mass=None):
    """A square (cube) of particles of spacing dx in a 1 m box, phase ``phase``."""
    zlo, zhi = ("-0.1", "0.1") if dim == 2 else ("0", "1")
    m = mass if mass is not None else rho * dx ** dim
    zr = "INF INF" if dim == 2 else "0.4 0.6"
    return (f"units si\ndimension {dim}\natom_style sph\n"
            f"{'boundary p p p' if dim == 3 else ''}\n"
            f"region box block 0 1 0 1 {zlo} {zhi}\ncreate_box 2 box\n"
            f"lattice {'sq' if dim == 2 else 'sc'} {dx} origin 0.5 0.5 {0.0 if dim == 2 else 0.5}\n"
            f"region r block 0.4 0.6 0.4 0.6 {zr} units box\ncreate_atoms 1 region r\n"
            f"mass * {m}\n" + STATE +
            f"set group all sph/rho {rho}\nset group all i_phase {phase}\n")


ROCK = "fix i all cdsph/integrate\ntimestep 1e-8\nrun 0\n"

CASES = [
    # d0 a tenth of the spacing: a block sinks into its plate
    (block(phase=2) + "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.001\n" + ROCK,
     "Pair coeff sph/dp-contact 1 1: d0 = 0.001 m is 0.1 particle spacings (m/rho)^(1/2) = 0.01 m"),
    # d0 far above the spacing: the particles blow apart at step 0
    (block(phase=2) + "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.05\n" + ROCK,
     "d0 = 0.05 m is 5 particle spacings"),
    # a rock h of many spacings, reaching past the box
    (block() + "pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.6 dp 0.01\n" + ROCK,
     "Pair coeff sph/rock-damage 1 1: h = 0.6 m is 60 particle spacings (m/rho)^(1/2) = 0.01 m"),
    (block() + "pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.6 dp 0.01\n" + ROCK,
     "Pair style sph/rock-damage: h = 0.6: the kernel support 2h = 1.2 m exceeds the box's "
     "extent 1 m along x"),
    # dp far from the spacing (the artificial stress is normalised by W(dp))
    (block() + "pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.012 dp 0.005\n" + ROCK,
     "dp = 0.005 m is 0.5 particle spacings"),
    # a 3D run with 2D masses
    (block(dim=3, mass=2500 * 0.01 ** 2) +
     "pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.012 dp 0.01\n" + ROCK,
     "with 2D masses (m = rho dx^2) it would be 1.2 spacings: in 3D the mass is rho dx^3"),
    # a water h far from the spacing
    (block(phase=0, rho=1000.0) + "pair_style sph/fluid-lj\npair_coeff * * 1000 20 0.2\n" + ROCK,
     "Pair coeff sph/fluid-lj 1 1: h = 0.2 m is 20 particle spacings"),
]


@pytest.mark.parametrize("deck,expected", CASES,
                         ids=["d0-small", "d0-large", "h-rock", "h-box", "dp", "3d-2d-mass",
                              "h-water"])
def test_length_far_from_the_spacing_is_warned(tmp_path, deck, expected):
    p = run_lmp(None, tmp_path, stdin=deck, check=False, timeout=60)
    assert p.returncode == 0, p.stdout[-2000:]
    assert expected in p.stdout, p.stdout[-2000:]


def water_tank(layers, hfac, r0=None):
    """The hydrostatic deck with ``layers`` wall layers, h = hfac dx and an optional r0."""
    scene = (BENCH / "hydrostatic_scene.inc").read_text()
    for side in ("wlo equal -3*${dx}", "wxhi equal ${W}+3*${dx}"):
        assert side in scene, f"hydrostatic_scene.inc changed: {side} not found"
        scene = scene.replace(side, side.replace("3*", f"{layers}*"))
    deck = (BENCH / "hydrostatic.in").read_text()
    if r0 is not None:
        deck = deck.replace("mu 1.0e-3", f"mu 1.0e-3 r0 {r0}")
    return scene, deck.replace("hfac index 2.0", f"hfac index {hfac}")


def run_tank(tmp_path, layers, hfac, r0=None):
    """Run the changed tank from tmp_path: the decks' relative includes point to lammps-inputs."""
    scene, deck = water_tank(layers, hfac, r0)
    tmp_path.mkdir(parents=True, exist_ok=True)
    inputs = str(ROOT / "lammps-inputs") + "/"
    output = (BENCH / "hydrostatic_output.inc").read_text()
    for name, text in (("hydrostatic_scene.inc", scene), ("hydrostatic_output.inc", output),
                       ("tank.in", deck)):
        (tmp_path / name).write_text(text.replace("../", inputs))
    return run_lmp(tmp_path / "tank.in", tmp_path, vars={"t_end": 0.001, "out": tmp_path / "t"},
                   cwd=tmp_path, timeout=120)


WALL = re.compile(r"WARNING: Pair style sph/fluid-lj: (\d+) of (\d+) water particles beside "
                  r"boundary particles miss neighbours on the wall's side \(Shepard sum down to "
                  r"([0-9.]+)\)")


def test_thin_wall_is_warned(tmp_path):
    """One wall layer where the deck has three (h = 2 dx, support 4 dx): measured, the bottom
    probe reads 2.5% low and oscillates (7000 against 7180 Pa at t = 2 s); three layers fill the
    support of the water next to the wall (Shepard sum 1.001)."""
    thin = WALL.search(run_tank(tmp_path / "thin", 1, 2.0).stdout)
    assert thin, "no wall warning with one wall layer"
    assert int(thin.group(1)) > 0 and float(thin.group(3)) < 0.97
    thick = run_tank(tmp_path / "thick", 3, 2.0).stdout
    assert not WALL.search(thick), thick[-2000:]


def test_default_r0_far_from_the_spacing_is_warned(tmp_path):
    """h = 3 dx: the default r0 = h/2 is 1.5 spacings, so the repulsion pushes the water at rest
    off its walls; an r0 given as the spacing is not warned."""
    out = run_tank(tmp_path / "default", 5, 3.0).stdout
    assert re.search(r"the default r0 = h/2 = 0\.1\d* m is 1\.5 particle spacings", out), \
        out[-2000:]
    assert re.search(r"give 'r0 0\.066\d*'", out)    # m / rho of the compressed column
    given = run_tank(tmp_path / "given", 5, 3.0, r0=0.0666666666667).stdout
    assert "r0" not in "\n".join(ln for ln in given.splitlines() if "WARNING" in ln)


DECKS = [(BENCH, d) for d in ("hydrostatic", "dam_break", "sliding_block", "sliding_block_stick",
                              "ucs_intact", "ucs_progressive", "tension_direct",
                              "hydrofrac_intact", "hydrofrac_60", "oscillating_plate",
                              "drop_block")] + [(QYS, "qys_bottom_60")]
CHECKS = ("particle spacings", "exceeds the box", "miss neighbours on the wall's side")


@pytest.mark.parametrize("where,deck", DECKS, ids=[d for _, d in DECKS])
def test_shipped_decks_pass_the_set_up_checks(tmp_path, where, deck):
    """No false alarm on the decks (impulse_wave.in is left out: its tank arc and plate stand off
    the water by a gap of about dx, which the wall check reports; docs/validation.md)."""
    p = run_lmp(where / f"{deck}.in", tmp_path, cwd=where, timeout=300,
                vars={"t_end": 0.0002, "t_balance": 0.0002, "out": tmp_path / deck})
    warned = [ln for ln in p.stdout.splitlines() if "WARNING" in ln and any(c in ln for c in CHECKS)]
    assert not warned, "\n".join(warned)
