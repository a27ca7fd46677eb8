"""Two resolutions against one (issue 16): qys_kirsch.in with a fine window (-var dx_fine) against
the uniform run at the window's spacing, in one call.

    .venv/bin/python bench/multires.py [--dx 1.0] [--dx-fine 0.5] [--t-end 0.5] [--np 1]
                                       [--var NAME=VALUE ...]      # about 2 minutes

Prints, for the uniform run at dx_fine and the two-band run (dx outside, dx_fine in the window):
particles, wall time (LAMMPS' loop time), bytes per particle (LAMMPS' per-rank memory x ranks /
particles), the hoop stresses and inward displacements at the crown and the sidewall (mean over
the last quarter of <out>.dat) with their deviation from the uniform run and from the header's
Kirsch reference, and the odd-even amplitude of the final pressure field: the RMS over intact
particles more than 3 m from the opening and from the faces of p_i minus the median pressure of
its four nearest neighbours, relative to the mean pressure (a smooth field gives a small value;
a checkerboard mode a large one), and the ring pressure: the mean pressure of the intact
particles in the full rings r = 8 ... 33 m, which Kirsch's field gives as (1 + nu)(sv + sh)/3 =
6.25 MPa (what the servo-loaded faces deliver to the interior), and its components: the mean
sigma_xx and sigma_yy of those particles over Kirsch's at the same positions (from the deck's
<out>.stress.dump), with the change of the crown's and the sidewall's hoop stress that the
two runs' difference in them alone would make (3 sh - sv, 3 sv - sh). Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch  # noqa: E402
from cdsph.reference import kirsch_xy  # noqa: E402

_MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes")
_REF = re.compile(r"sigma_t_crown = ([-0-9.e+]+) Pa, sigma_t_wall = ([-0-9.e+]+) Pa")


def last_frame(dump: Path) -> dict:
    return io.read_dump(dump)[-1].data


def odd_even(frame: dict, centre=35.0, a=5.0, size=70.0) -> float:
    x, y, p = frame["x"], frame["y"], frame["pressure"]
    rock = frame["i_phase"] == 1
    r = np.hypot(x - centre, y - centre)
    inner = rock & (r > a + 3) & (x > 3) & (x < size - 3) & (y > 3) & (y < size - 3)
    pts = np.c_[x[rock], y[rock]]
    idx = np.flatnonzero(rock)
    tree = cKDTree(pts)
    _, nb = tree.query(np.c_[x[inner], y[inner]], k=5)
    resid = p[inner] - np.median(p[idx[nb[:, 1:]]], axis=1)
    return float(np.sqrt(np.mean(resid ** 2)) / np.mean(p[inner]))


def rings_with_kirsch(dump: Path, centre=35.0):
    """The stress dump's last frame, the selection of its intact particles in the full rings
    r = 8 ... 33 m, and Kirsch's sigma_xx and sigma_yy at them."""
    f = io.read_dump(dump)[-1].data
    r = np.hypot(f["x"] - centre, f["y"] - centre)
    sel = (f["i_phase"] == 1) & (r > 8) & (r < 33)
    return (f, sel, *kirsch_xy(f["x"][sel], f["y"][sel], centre))


def far_components(dump: Path, centre=35.0, volume=False) -> tuple[float, float]:
    """The far field's horizontal and vertical stress: the mean sigma_xx and sigma_yy
    (compression positive) of the intact particles in the full rings r = 8 ... 33 m, each over
    Kirsch's mean at the same positions, minus 1 (what the faces deliver of sh and of sv).
    volume=True: both means weighted by the particles' volumes m / rho (what the rings servo
    follows), else plain means over the particles (the measure of the protocol)."""
    f, sel, kxx, kyy = rings_with_kirsch(dump, centre)
    w = f["mass"][sel] / f["c_rho_k"][sel] if volume else np.ones(sel.sum())
    return (float(np.average(-f["c_cs[1]"][sel], weights=w) / np.average(kxx, weights=w) - 1),
            float(np.average(-f["c_cs[2]"][sel], weights=w) / np.average(kyy, weights=w) - 1))


def kirsch_plain_bias(dump: Path, centre=35.0) -> tuple[float, float]:
    """Kirsch's own plain mean sigma_xx / sh - 1 and sigma_yy / sv - 1 over the particles of the
    rings r = 8 ... 33 m: zero on a uniform lattice, not where the rings span bands of different
    spacing (what a servo on the plain mean would set the far field off by)."""
    _, _, kxx, kyy = rings_with_kirsch(dump, centre)
    return float(kxx.mean() / 5e6 - 1), float(kyy.mean() / 10e6 - 1)


def far_field(frame: dict, centre=35.0) -> float:
    """Mean pressure of the intact particles in the full rings r = 8 ... 33 m around the opening:
    Kirsch's field gives (1 + nu)(sv + sh)/3 on every ring (the cos 2 theta terms average out)."""
    r = np.hypot(frame["x"] - centre, frame["y"] - centre)
    sel = (frame["i_phase"] == 1) & (r > 8) & (r < 33)
    return float(frame["pressure"][sel].mean())


def run(work: Path, name: str, vars_: dict, np_: int) -> dict:
    log = work / f"log.{name}"
    out = work / name
    launch.run("qys_kirsch.in", launch.QYS, {**vars_, "out": out, "t_dump": vars_["t_end"]},
               log=log, np_=np_).check()
    lg = io.read_log(log)
    mem = [float(m) for m in _MEM.findall(log.read_text())]
    text = (work / f"{name}.dat").read_text()
    rows = np.loadtxt(work / f"{name}.dat", comments="#")
    last = rows[rows[:, 0] >= 0.75 * rows[-1, 0]].mean(axis=0)
    ref = [float(v) for v in _REF.search(text).groups()]
    n = lg.atoms[-1]
    return {"atoms": n, "loop": sum(lg.loop_times), "bytes": mem[-1] * 2 ** 20 * np_ / n,
            "crown": last[1], "wall": last[2], "u_crown": last[3], "u_wall": last[4],
            "ref": ref, "odd_even": odd_even(frame := last_frame(work / f"{name}.dump")),
            "far": far_field(frame), "far_xy": far_components(work / f"{name}.stress.dump"),
            "far_xy_vol": far_components(work / f"{name}.stress.dump", volume=True),
            "bias": kirsch_plain_bias(work / f"{name}.stress.dump")}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=1.0, help="spacing outside the window (m)")
    ap.add_argument("--dx-fine", type=float, default=0.5, help="spacing in the window (m)")
    ap.add_argument("--t-end", type=float, default=0.5, help="simulated time of each run (s)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--var", type=launch.name_value, action="append", default=[],
                    metavar="NAME=VALUE", help="another index variable of qys_kirsch.in for both "
                    "runs (e.g. art=0, gradient=standard)")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        extra = dict(a.var)
        uni = run(work, "uniform", {**extra, "dx": a.dx_fine, "t_end": a.t_end}, a.np)
        two = run(work, "bands", {**extra, "dx": a.dx, "dx_fine": a.dx_fine, "t_end": a.t_end},
                  a.np)
    print(f"qys_kirsch, t_end {a.t_end} s, {a.np} rank(s): uniform dx {a.dx_fine} m against "
          f"dx {a.dx} m with a {a.dx_fine} m window")
    print(f"{'':10s} {'particles':>9s} {'loop (s)':>9s} {'B/particle':>10s} {'crown (MPa)':>12s} "
          f"{'wall (MPa)':>11s} {'u_crown (mm)':>12s} {'u_wall (mm)':>11s} {'odd-even':>9s} "
          f"{'ring p (MPa)':>12s}")
    for name, r in (("uniform", uni), ("two bands", two)):
        print(f"{name:10s} {r['atoms']:9d} {r['loop']:9.2f} {r['bytes']:10.0f} "
              f"{r['crown'] / 1e6:12.4f} {r['wall'] / 1e6:11.4f} {r['u_crown'] * 1e3:12.3f} "
              f"{r['u_wall'] * 1e3:11.3f} {r['odd_even']:9.4f} {r['far'] / 1e6:12.4f}")
    for key in ("crown", "wall", "u_crown", "u_wall", "far"):
        print(f"two bands - uniform, {key}: {two[key] / uni[key] - 1:+.2%}")
    for r, name in ((uni, "uniform"), (two, "two bands")):
        print(f"{name} against Kirsch: crown {r['crown'] / r['ref'][0] - 1:+.1%}, "
              f"wall {r['wall'] / r['ref'][1] - 1:+.1%}, ring pressure {r['far'] / 6.25e6 - 1:+.1%}")
    for key in ("crown", "wall"):
        print(f"two bands - uniform, {key} / ring pressure: "
              f"{(two[key] / two['far']) / (uni[key] / uni['far']) - 1:+.2%}")
    # the far field's share: sigma_t = 3 sh - sv at the crown and 3 sv - sh at the wall, so the
    # two runs' far-field components (eh, ev over Kirsch) move the wall values by about
    # 3 sh deh - sv dev and 3 sv dev - sh deh
    for r, name in ((uni, "uniform"), (two, "two bands")):
        print(f"{name}: far-field sigma_xx {r['far_xy'][0]:+.2%}, sigma_yy {r['far_xy'][1]:+.2%} "
              "of Kirsch's at the same particles (rings r = 8 ... 33 m)")
        print(f"{name}: the same, volume-weighted: sigma_xx {r['far_xy_vol'][0]:+.2%}, sigma_yy "
              f"{r['far_xy_vol'][1]:+.2%}; Kirsch's own plain mean over these particles: "
              f"sigma_xx {r['bias'][0]:+.2%} of sh, sigma_yy {r['bias'][1]:+.2%} of sv")
    deh = two["far_xy"][0] - uni["far_xy"][0]
    dev = two["far_xy"][1] - uni["far_xy"][1]
    for key, (kh, kv) in (("crown", (3.0, -1.0)), ("wall", (-1.0, 3.0))):
        pred = (kh * 5e6 * deh + kv * 10e6 * dev) / uni[key]
        print(f"two bands - uniform, {key}, from the far field alone: {pred:+.2%} "
              f"(measured {two[key] / uni[key] - 1:+.2%})")
    print(f"particles {two['atoms'] / uni['atoms']:.3f}, loop time {two['loop'] / uni['loop']:.3f} "
          f"of the uniform run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
