"""The command cdsph/bands (issue 16, item 2: band placement belongs with the geometry).

- Same atoms as create_atoms: on hand-built regions with the documented edge rule (each window
  the opening's bounding box grown by the margin, its edges rounded out to multiples of Lw; each
  shell the windows grown by its width rounded up to Lw), create_atoms with one lattice per band
  (origin 0.5) makes the same particles in the same order with the same IDs, on 1 and 2 ranks
  (the stock LAMMPS result; exact). The QYS and Kirsch decks that used such hand-built regions
  give bit-identical runs (docs/cdsph_bands.md).
- Tiling (2D and 3D): each band fills its part of an aligned region exactly, so the particles'
  volumes (spacing^dim) add up to the region's volume and each band's count is its volume over
  spacing^dim (exact up to round-off: 1e-12); no two particles of different bands closer than
  their mean spacing (the rule that kept the in-situ state of the windows intact, docs/qys.md
  "Band edges"); the same particles on 1 and 3 ranks.
- Bad input stops with an error naming the keyword and what was expected.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from cdsph import io
from conftest import SPH_2D, assert_lammps_error, error_box, run_lmp

DUMP = "write_dump all custom {out} id type x y z modify sort id format float %.17g\n"


def bands_2d(body: str, out, periodic=False) -> str:
    head = SPH_2D.replace("boundary f f p", "boundary p p p") if periodic else SPH_2D
    box = "0 20 0 20" if periodic else "-1 21 -1 21"
    return (head + f"region box block {box} -0.5 0.5 units box\ncreate_box 3 box\n"
            "region all block 0 20 0 20 INF INF units box\n"
            "region hole sphere 8.3 9.1 0 1.7 units box\n" + body + DUMP.format(out=out))


def frame_of(path):
    f = io.read_dump(path)[0]
    return np.c_[f["id"], f["type"], f["x"], f["y"], f["z"]]


@pytest.mark.parametrize("np_,periodic", [(1, False), (2, False), (2, True)],
                         ids=["1-rank", "2-ranks", "2-ranks-periodic"])
def test_bands_make_the_atoms_of_create_atoms_on_hand_built_regions(tmp_path, np_, periodic):
    """dx 1 m outside, 0.25 m in the window around a disc (centre 8.3, 9.1, radius 1.7) with
    margin 2 m, a 0.5 m shell 2.2 m wide: Lw = 1 m; the window [floor(4.6), ceil(12.0)] x
    [floor(5.4), ceil(12.8)] = [4, 12] x [5, 13]; the shell 3 m (2.2 rounded up) around it. Also
    in a periodic 20 m box on 2 ranks (create_atoms' insertion margin at the periodic edges)."""
    cmd = "cdsph/bands all 1.0 1 fine 0.25 2 around hole margin 2 shell 2.2 3\n"
    w = (math.floor(8.3 - 1.7 - 2), math.ceil(8.3 + 1.7 + 2),
         math.floor(9.1 - 1.7 - 2), math.ceil(9.1 + 1.7 + 2))
    assert w == (4, 12, 5, 13)
    g = (w[0] - 3, w[1] + 3, w[2] - 3, w[3] + 3)
    hand = (
        f"region win block {w[0]} {w[1]} {w[2]} {w[3]} INF INF units box\n"
        f"region win_out block {w[0]} {w[1]} {w[2]} {w[3]} INF INF side out units box\n"
        f"region grown block {g[0]} {g[1]} {g[2]} {g[3]} INF INF units box\n"
        f"region grown_out block {g[0]} {g[1]} {g[2]} {g[3]} INF INF side out units box\n"
        "region outside intersect 2 all grown_out\n"
        "region in_shell intersect 3 all grown win_out\n"
        "region in_win intersect 2 all win\n"
        "lattice sq 1.0 origin 0.5 0.5 0.0\ncreate_atoms 1 region outside\n"
        "lattice sq 0.5 origin 0.5 0.5 0.0\ncreate_atoms 3 region in_shell\n"
        "lattice sq 0.25 origin 0.5 0.5 0.0\ncreate_atoms 2 region in_win\n")
    got, logs = {}, {}
    for name, body in (("bands", cmd), ("hand", hand)):
        out = tmp_path / f"{name}.dump"
        logs[name] = run_lmp(None, tmp_path / name, stdin=bands_2d(body, out, periodic),
                             np=np_).stdout
        got[name] = frame_of(out)
    assert "cdsph/bands: band edges on multiples of 1 m; windows [4, 12] x [5, 13]" in logs["bands"]
    a, b = got["bands"], got["hand"]
    assert a.shape == b.shape and a.shape[0] > 0
    assert np.array_equal(a, b)
    assert set(a[:, 1].astype(int)) == {1, 2, 3}
    assert a.shape[0] == 20 * 20 - 14 * 14 + (14 * 14 - 8 * 8) * 4 + 8 * 8 * 16


# Band edges on a multiple of dx larger than dx, and two shells (expected counts: each band's
# area over its spacing squared; the edges below are what the rule gives):
# - dx 1, fine 0.35, shell 0.7 (width 2): Lw 7 m; a disc at (10.2, 10.6) radius 1, margin 1:
#   window [floor(8.2/7), ceil(12.2/7)] x 7 = [7, 14] x [7, 14] (49 m^2 / 0.35^2 = 400); shell
#   grown by 2 rounded up to 7: [0, 21]^2 (392 / 0.49 = 800); outside of the 28 m square 343.
# - dx 0.8, fine 0.1, shells 0.2 and 0.4 (0.5 wide each): Lw 0.8 m; a block [3.3, 4.1] x
#   [3.9, 4.5], margin 0.2: window [2.4, 4.8] x [3.2, 4.8] (3.84 m^2 / 0.01 = 384); shell 1
#   [1.6, 5.6] x [2.4, 5.6] (8.96 / 0.04 = 224); shell 2 [0.8, 6.4] x [1.6, 6.4] (14.08 / 0.16 =
#   88); outside of the 8 m square 37.12 / 0.64 = 58.
EDGES = {
    "Lw-7": ("region all block 0 28 0 28 INF INF units box\n"
             "region o sphere 10.2 10.6 0 1 units box\n"
             "cdsph/bands all 1 1 fine 0.35 2 around o margin 1 shell 2 3\n",
             28.0, 7, {1: (1.0, 343), 2: (0.35, 400), 3: (0.7, 800)}),
    "two-shells": ("region all block 0 8 0 8 INF INF units box\n"
                   "region o block 3.3 4.1 3.9 4.5 INF INF units box\n"
                   "cdsph/bands all 0.8 1 fine 0.1 2 around o margin 0.2 shell 0.5 3 "
                   "shell 0.5 4\n",
                   8.0, 0.8, {1: (0.8, 58), 2: (0.1, 384), 3: (0.2, 224), 4: (0.4, 88)}),
}


@pytest.mark.parametrize("case", EDGES)
def test_bands_edges_on_the_common_multiple(tmp_path, case):
    """Each band's count as the edge rule gives it (EDGES), the logged Lw, and no pair of
    different bands closer than their mean spacing: a regression to edges on multiples of dx
    (docs/qys.md, "Band edges") or a shell paired with the wrong spacing changes the counts."""
    body, side, lw, bands = EDGES[case]
    out = tmp_path / "b.dump"
    log = run_lmp(None, tmp_path, stdin=SPH_2D + f"region box block -1 {side + 1} -1 {side + 1} "
                  "-0.5 0.5 units box\ncreate_box 4 box\n" + body + DUMP.format(out=out)).stdout
    assert f"cdsph/bands: band edges on multiples of {lw:g} m" in log
    f = frame_of(out)
    for t, (sp, n) in bands.items():
        assert (f[:, 1] == t).sum() == n, (t, (f[:, 1] == t).sum(), n)
    s = np.array([bands[int(t)][0] for t in f[:, 1]])
    assert abs((s ** 2).sum() / side ** 2 - 1) < 1e-12
    d, j = cKDTree(f[:, 2:4]).query(f[:, 2:4], k=2)
    nb = j[:, 1]
    other = f[nb, 1] != f[:, 1]
    assert other.any()
    ratio = d[other, 1] / (0.5 * (s[other] + s[nb][other]))
    assert ratio.min() >= 1 - 1e-9, ratio.min()


# Two openings in an 8 m square (cube), dx 1 m, windows 0.25 m with margin 0.3 m, a 0.5 m shell
# 1 m wide, Lw = 1 m. Opening a, a sphere at (2.4, 2.6[, 4.5]) of radius 0.5: bounding box grown
# by the margin [1.6, 3.2] x [1.8, 3.4] [x [3.7, 5.3]] -> window [1, 4] x [1, 4] [x [3, 6]];
# opening b, a block [5.2, 5.8] x [5.1, 5.9] [x [4.2, 4.8]] -> [4, 7] x [4, 7] [x [3, 6]]. The
# windows touch at a corner (an edge in 3D): 2 x 9 = 18 m^2 (2 x 27 = 54 m^3). Grown by the shell:
# [0, 5]^2 and [3, 8]^2, overlapping in [3, 5]^2: 25 + 25 - 4 = 46 m^2 (3D, z [2, 7]: 125 + 125 -
# 20 = 230 m^3). Outside: 64 - 46 = 18 m^2 (512 - 230 = 282 m^3).
TILING = {2: (18.0, 46.0, 64.0), 3: (54.0, 230.0, 512.0)}


@pytest.mark.parametrize("dim", [2, 3])
def test_bands_tile_the_region_and_meet_at_the_mean_spacing(tmp_path, dim):
    """Two windows, a shell and the outside (TILING): each band's count is its volume / s^dim,
    the volumes add up to the region's, no pair of different bands closer than their mean
    spacing, and the same particles (types and positions) on 1 and 3 ranks."""
    if dim == 2:
        head = (SPH_2D + "region box block -1 9 -1 9 -0.5 0.5 units box\ncreate_box 3 box\n"
                "region all block 0 8 0 8 INF INF units box\n")
        zc, zb = "0", "INF INF"
    else:
        head = ("units si\ndimension 3\natom_style sph\nboundary f f f\natom_modify map array\n"
                "region box block -1 9 -1 9 -1 9 units box\ncreate_box 3 box\n"
                "region all block 0 8 0 8 0 8 units box\n")
        zc, zb = "4.5", "4.2 4.8"
    deck = (head + f"region a sphere 2.4 2.6 {zc} 0.5 units box\n"
            f"region b block 5.2 5.8 5.1 5.9 {zb} units box\n"
            "cdsph/bands all 1 1 fine 0.25 2 around a around b margin 0.3 shell 1 3\n")
    frames, logs = {}, {}
    for np_ in (1, 3):
        out = tmp_path / f"np{np_}.dump"
        logs[np_] = run_lmp(None, tmp_path / f"np{np_}", stdin=deck + DUMP.format(out=out),
                            np=np_).stdout
        f = frame_of(out)[:, 1:]                              # type x y z (IDs follow the ranks)
        frames[np_] = f[np.lexsort(f[:, 1:4].T)]
    assert np.array_equal(frames[1], frames[3])
    f = frames[1]
    win, grown, total = TILING[dim]
    spacing = {1: 1.0, 2: 0.25, 3: 0.5}
    volume = {2: win, 3: grown - win, 1: total - grown}
    for t, s in spacing.items():
        assert (f[:, 0] == t).sum() == round(volume[t] / s ** dim), t
        assert f"cdsph/bands: {round(volume[t] / s ** dim)} particles of type {t} at spacing {s:g}" \
            in logs[1]
    s = np.array([spacing[int(t)] for t in f[:, 0]])
    assert abs((s ** dim).sum() / total - 1) < 1e-12
    pos = f[:, 1:1 + dim]
    d, j = cKDTree(pos).query(pos, k=2)
    nb = j[:, 1]
    other = f[nb, 0] != f[:, 0]
    assert other.any()
    ratio = d[other, 1] / (0.5 * (s[other] + s[nb][other]))
    assert ratio.min() >= 1 - 1e-9, ratio.min()
    assert np.all(d[:, 1] >= np.minimum(s, s[nb]) * (1 - 1e-9))


@pytest.mark.parametrize("args,expected", [
    ("all 1 1 around hole", "cdsph/bands: 'fine D type' is required"),
    ("all 1 1 fine 0.5 2", "cdsph/bands: at least one 'around region-ID' is required"),
    ("all 1 1 fine 0.25 2 around hole",
     "cdsph/bands: fine spacing 0.25 with dx 1 needs 1 shell keyword(s), one per band of spacing 0.5"),
    ("all 1 1 fine 0.5 2 around hole shell 1 2",
     "fine spacing 0.5 with dx 1 needs 0 shell keyword(s)"),
    ("all 1 1 fine 0.33 2 around hole shell 1 2",
     "cdsph/bands: no multiple of dx 1 up to 10 dx is also one of the bands' spacings"),
    ("all 1 1 fine 0.5 2 around outside",
     "cdsph/bands around outside: the region has no finite bounding box"),
    ("all 1 1 fine 1 2 around hole", "cdsph/bands fine: expected a spacing below dx 1, got 1"),
    ("all 1 5 fine 0.5 2 around hole", "cdsph/bands type: atom type 5 is not in 1 ... 2"),
    ("all 1 1 fine 0.5 2 around hole margin -1", "cdsph/bands margin: expected a length >= 0, got -1"),
    ("all 1 1 fine 0.25 2 around hole shell 0 2", "cdsph/bands shell: expected a width W > 0, got 0"),
    ("all 1 1 fine 0.5 2 around nope", "cdsph/bands around: region nope does not exist"),
    ("all 0 1 fine 0.5 2 around hole", "cdsph/bands dx: expected a spacing > 0, got 0"),
    ("all 1 1 fine 0.5 2 around hole colour red",
     "cdsph/bands: unknown keyword 'colour', expected fine, around, margin or shell"),
])
def test_bands_bad_input_names_the_argument(tmp_path, args, expected):
    assert_lammps_error(
        tmp_path, error_box(2) + "region all block 0 1 0 1 INF INF units box\n"
        "region hole sphere 0.5 0.5 0 0.1 units box\n"
        "region outside block 0.4 0.6 0.4 0.6 INF INF side out units box\n"
        f"cdsph/bands {args}", expected)


def test_bands_refuse_a_moving_region_and_a_window_across_a_periodic_edge(tmp_path):
    """The bounding box of a moving region is where it was defined, not where it is: refused;
    a window that crosses a periodic boundary would not be wrapped: refused."""
    assert_lammps_error(
        tmp_path / "moving", error_box(2) + "region all block 0 1 0 1 INF INF units box\n"
        "variable sx equal 0.3\nregion hole sphere 0.5 0.5 0 0.1 move v_sx NULL NULL units box\n"
        "cdsph/bands all 0.1 1 fine 0.05 2 around hole",
        "cdsph/bands around hole: the region moves or has variable parameters")
    assert_lammps_error(
        tmp_path / "periodic", SPH_2D.replace("boundary f f p", "boundary p f p") +
        "region box block 0 1 0 1 -0.1 0.1 units box\ncreate_box 2 box\n"
        "region all block 0 1 0 1 INF INF units box\nregion hole sphere 0.05 0.5 0 0.02 units box\n"
        "cdsph/bands all 0.1 1 fine 0.05 2 around hole margin 0.1",
        "cdsph/bands: a window [-0.1, 0.2] along x crosses the periodic boundary of the box [0, 1]")


def test_bands_error_on_two_ranks_stops_both(tmp_path):
    """An error found by the command stops every rank (error->all), no hang."""
    p = run_lmp(None, tmp_path, np=2, check=False, timeout=60, stdin=error_box(2) +
                "region all block 0 1 0 1 INF INF units box\n"
                "region hole sphere 0.5 0.5 0 0.1 units box\n"
                "cdsph/bands all 1 1 fine 0.25 2 around hole\n")
    assert p.returncode != 0 and "needs 1 shell keyword(s)" in p.stdout, p.stdout[-800:]


def test_bands_before_the_box_is_refused(tmp_path):
    assert_lammps_error(tmp_path, "units si\ndimension 2\ncdsph/bands all 1 1 fine 0.5 2 around a",
                        "cdsph/bands: the simulation box is not defined yet")
