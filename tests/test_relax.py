"""fix cdsph/relax (issue 16, multi-resolution): particle shifting x -= C h_i^2 sum_j V_j grad W_ij
done once at the start of the next run.

- A water column of two bands (1 cm below y = 0.3 m, 2 cm above, periodic in x, the bottom and
  top rows held): the fix's own measure, the largest h_i |sum_j V_j grad W_ij| over the group,
  falls by at least 10x over 300 iterations (measured: the numbers in the docstring of
  test_interface_sum_falls); the particles outside the group do not move (bit for bit); the
  positions on 1 and 2 ranks agree to 1e-12 of dx.
- N = 0 leaves every position bit for bit.
- Bad input: N < 0, C <= 0, cap <= 0, an unknown keyword, no CDSPH pair style, a missing group,
  a particle without density: errors that name the command, the argument and what was expected.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from cdsph import io
from conftest import ROOT, assert_lammps_error, error_box, run_lmp

STATE = f"include {ROOT / 'lammps-inputs' / 'cdsph_state.inc'}\n"
DX = 0.01


def column(relax: str, dump_before, dump_after, skin=DX) -> str:
    """Two bands of water, 0.2 m wide (periodic), 1 cm spacing for y < 0.3, 2 cm up to 0.6 m;
    density rho0 everywhere (no gravity); the group 'relaxed' is 0.1 < y < 0.5."""
    return f"""units si
dimension 2
atom_style sph
atom_modify map array
boundary p f p
region box block 0 0.2 -0.1 0.7 -0.1 0.1 units box
create_box 2 box
lattice sq {DX} origin 0.5 0.5 0
region fine block 0 0.2 0 0.3 INF INF units box
create_atoms 1 region fine
lattice sq {2 * DX} origin 0.5 0.5 0
region coarse block 0 0.2 0.3 0.6 INF INF units box
create_atoms 2 region coarse
mass 1 {1000 * DX ** 2}
mass 2 {1000 * 4 * DX ** 2}
{STATE}set group all i_phase 0
set group all sph/rho 1000
set group all d_rho0 1000
set group all d_wfac 1.0
pair_style sph/fluid-lj kernel wendland
pair_coeff 1 1 1000 20 {2 * DX}
pair_coeff 2 2 1000 20 {4 * DX}
pair_modify mix arithmetic
neighbor {skin} bin
region mid block INF INF 0.1 0.5 INF INF units box
group relaxed region mid
write_dump all custom {dump_before} id type x y modify sort id format float %.17g
{relax}
run 0
write_dump all custom {dump_after} id type x y modify sort id format float %.17g
"""


def run_column(tmp_path, relax, np_=1, skin=DX):
    tmp_path.mkdir(parents=True, exist_ok=True)
    deck = column(relax, tmp_path / "before.dump", tmp_path / "after.dump", skin)
    out = run_lmp(None, tmp_path, stdin=deck, np=np_, timeout=120).stdout
    before = io.read_dump(tmp_path / "before.dump")[-1]
    after = io.read_dump(tmp_path / "after.dump")[-1]
    return out, before, after


RELAX = "fix relax relaxed cdsph/relax 300 0.1"
LINE = re.compile(r"Fix cdsph/relax relax: (\d+) iterations of C = [0-9.e+-]+: max h_i \|sum_j V_j "
                  r"grad W_ij\| ([0-9.e+-]+) -> ([0-9.e+-]+)")


@pytest.fixture(scope="module")
def relaxed(tmp_path_factory):
    return run_column(tmp_path_factory.mktemp("relax") / "np1", RELAX)


def test_interface_sum_falls(relaxed):
    """The largest h_i |sum_j V_j grad W_ij| over the group (at the interface rows: zero on the
    lattice of one spacing) falls by at least 10x, the factor by which the spurious
    acceleration of bench/multires_interface.py falls (2.29 g -> 0.20 g). Measured 2026-12-15:
    see docs/fix_cdsph_relax.md."""
    out, before, after = relaxed
    m = LINE.search(out)
    assert m, out[-2000:]
    start, end = float(m.group(2)), float(m.group(3))
    assert int(m.group(1)) == 300
    assert start > 1e-3, start    # the lattice of two spacings is not consistent
    assert end < start / 10, (start, end)


def test_particles_outside_the_group_do_not_move(relaxed):
    _, before, after = relaxed
    assert np.array_equal(before["id"], after["id"])
    outside = (before["y"] < 0.1) | (before["y"] > 0.5)
    assert np.array_equal(before["x"][outside], after["x"][outside])
    assert np.array_equal(before["y"][outside], after["y"][outside])
    moved = np.hypot(after["x"] - before["x"], after["y"] - before["y"])
    assert moved[~outside].max() > 1e-3 * DX    # the group did move


def test_one_and_two_ranks_agree(relaxed, tmp_path):
    _, _, one = relaxed
    _, _, two = run_column(tmp_path / "np2", RELAX, np_=2)
    assert np.array_equal(one["id"], two["id"])
    dx = np.abs(one["x"] - two["x"])
    dx = np.minimum(dx, 0.2 - dx)    # periodic in x
    dev = max(dx.max(), np.abs(one["y"] - two["y"]).max())
    assert dev < 1e-12 * DX, dev


def deviation(a, b):
    assert np.array_equal(a["id"], b["id"])
    dx = np.abs(a["x"] - b["x"])
    dx = np.minimum(dx, 0.2 - dx)    # periodic in x
    return max(dx.max(), np.abs(a["y"] - b["y"]).max())


def test_neighbour_rebuilds_change_nothing(relaxed, tmp_path):
    """With a skin of 0.2 dx the particles pass half the skin several times (the default skin
    dx: never, the largest move is 0.38 dx): the atoms are sent to their processors again and
    the lists rebuilt during the relaxation, on 2 ranks; the positions agree with the run
    without rebuilds to 1e-12 of dx."""
    out1, _, one = relaxed
    assert "0 neighbour rebuilds" in out1
    out2, _, two = run_column(tmp_path, RELAX, np_=2, skin=0.2 * DX)
    rebuilds = int(re.search(r"(\d+) neighbour rebuilds", out2).group(1))
    assert rebuilds >= 2, out2[-1500:]
    assert deviation(one, two) < 1e-12 * DX


def test_zero_iterations_move_nothing(tmp_path):
    _, before, after = run_column(tmp_path, "fix relax relaxed cdsph/relax 0 0.1")
    assert np.array_equal(before["x"], after["x"]) and np.array_equal(before["y"], after["y"])


BOX = error_box(1) + STATE + "create_atoms 1 single 0.5 0.5 0\nmass * 1\n"
FLUID = "pair_style sph/fluid-lj\npair_coeff 1 1 1000 20 0.02\n"


@pytest.mark.parametrize("fix,expected", [
    ("fix r all cdsph/relax -1 0.1", "Fix cdsph/relax: N = -1: expected the number of iterations, N >= 0"),
    ("fix r all cdsph/relax 10 0", "Fix cdsph/relax: C = 0: expected a positive shifting coefficient"),
    ("fix r all cdsph/relax 10 -0.1", "Fix cdsph/relax: C = -0.1: expected a positive shifting coefficient"),
    ("fix r all cdsph/relax 10 0.1 cap 0", "Fix cdsph/relax: cap = 0: expected the largest shift of one "
     "iteration as a positive fraction of the particle spacing"),
    ("fix r all cdsph/relax 10 0.1 steps 3", "Fix cdsph/relax: unknown keyword 'steps': expected 'cap'"),
    ("fix r all cdsph/relax 10", "Illegal fix cdsph/relax command: expected 'fix ID group cdsph/relax N C"),
    ("fix r nogroup cdsph/relax 10 0.1", "Could not find fix group ID nogroup"),
])
def test_argument_errors(tmp_path, fix, expected):
    assert_lammps_error(tmp_path, BOX + FLUID + fix + "\nrun 0", expected)


def test_no_cdsph_pair_style(tmp_path):
    assert_lammps_error(tmp_path, BOX + "pair_style zero 0.1\npair_coeff * *\n"
                        "fix r all cdsph/relax 10 0.1\nrun 0",
                        "Fix cdsph/relax requires a CDSPH pair style with a smoothing length "
                        "(sph/fluid-lj or sph/rock-damage, alone or under pair hybrid): got pair "
                        "style zero")


def test_particle_without_density(tmp_path):
    assert_lammps_error(tmp_path, BOX + FLUID + "fix r all cdsph/relax 10 0.1\nrun 0",
                        "Fix cdsph/relax: atom 1 has density rho <= 0: set sph/rho")
