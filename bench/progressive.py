#!/usr/bin/env python3
"""Progressive failure (issue 15): the measures fixed in cdsph.rock.progressive for the softening
decks at several spacings, loading rates and lattices, beside the paper's brittle switch.

    .venv/bin/python bench/progressive.py [--cases mesh tension rate lattice gii brittle]
        [--dx 0.004 0.002 0.001] [--jobs 2] [--keep DIR] [--figure docs/figures/progressive.png]

Cases (deck defaults unless named):
  mesh     ucs_progressive.in at each --dx
  projection  the same with -var residual projection (r of the effective stress, before
           'residual incremental' became the decks' default)
  tension  tension_direct.in at each --dx (mode softening, no heterogeneity)
  rate     ucs_progressive.in and ucs_intact.in at dx 2 mm, v_load 0.5 and 0.125 m/s
  lattice  ucs_progressive.in at dx 2 mm, square lattice and jitter 0.1
  gii      ucs_progressive.in at dx 4 mm, G_II 500, 2000, 1e4, 4e4 J/m^2
  brittle  ucs_intact.in at each --dx (the paper's switch, deck defaults)
  flaws    hydrofrac_intact.in -var fracture softening (its calibration at 2 mm) at each --dx,
           and dry flaws at 2 mm
  dip      hydrofrac_<0|30|45|60|90>.in -var fracture softening at dx 2 mm, the first peaks as
           fractions of the paper's 17.6 MPa beside its 41% at 60 deg and 97% at 90 deg
Prints one line per run: first peak, apparent modulus (20-50% of the peak), the stress at 0.5%
cracked over the peak, the cracked fractions at the peak and at 1.2x its strain, the fracture
energy at 1.5x the peak strain (J per m of thickness), the kinetic over strain energy of the
sample at half the peak, and the energy account at the end (platens' work, viscous dissipation,
artificial stress's work, fracture energy, the broken parts' plastic work ('return'), the largest
balance residual over the work). dx = 1 mm takes about 2 minutes. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, rock  # noqa: E402

W, H = 0.0762, 0.1524
PROG = launch.BENCH / "ucs_progressive.in"
INTACT = launch.BENCH / "ucs_intact.in"
TENSION = launch.BENCH / "tension_direct.in"
HYDRO = launch.BENCH / "hydrofrac_intact.in"


def runs(cases, dxs):
    out = []
    for c in cases:
        if c == "mesh":
            out += [(f"softening dx {dx * 1e3:g} mm", PROG, {"dx": dx}, 1.0, dx) for dx in dxs]
        elif c == "projection":
            out += [(f"projection dx {dx * 1e3:g} mm", PROG, {"dx": dx, "residual": "projection"},
                     1.0, dx) for dx in dxs]
        elif c == "tension":
            out += [(f"tension dx {dx * 1e3:g} mm", TENSION, {"dx": dx}, -1.0, dx) for dx in dxs]
        elif c == "rate":
            out += [("softening v 0.5", PROG, {}, 1.0, 0.002),
                    ("softening v 0.125", PROG, {"v_load": 0.125, "t_end": 0.0088}, 1.0, 0.002),
                    ("brittle v 0.5", INTACT, {}, 1.0, 0.002),
                    ("brittle v 0.125", INTACT, {"v_load": 0.125, "t_end": 0.006}, 1.0, 0.002)]
        elif c == "lattice":
            out += [("softening square", PROG, {}, 1.0, 0.002),
                    ("softening jitter 0.1", PROG, {"jitter": 0.1}, 1.0, 0.002)]
        elif c == "gii":
            out += [(f"softening dx 4 mm G_II {g:g}", PROG, {"dx": 0.004, "G_II": g}, 1.0, 0.004)
                    for g in (500.0, 2000.0, 1.0e4, 4.0e4)]
        elif c == "flaws":
            out += [(f"flaws dx {dx * 1e3:g} mm", HYDRO, {"dx": dx, "fracture": "softening"}, 1.0,
                     dx) for dx in dxs]
            out += [("flaws dry dx 2 mm", HYDRO, {"fracture": "softening", "flaw": "dry"}, 1.0,
                     0.002)]
        elif c == "dip":
            out += [(f"dip {d} deg", launch.BENCH / f"hydrofrac_{d}.in", {"fracture": "softening"},
                     1.0, 0.002) for d in (0, 30, 45, 60, 90)]
        elif c == "brittle":
            out += [(f"brittle dx {dx * 1e3:g} mm", INTACT, {"dx": dx}, 1.0, dx) for dx in dxs]
        else:
            raise SystemExit(f"unknown case {c}")
    return out


def summary(name, tab, sign, dx):
    n = round(W / dx) * round(H / dx)
    p = rock.progressive(tab, n, sign)
    e = sign * np.asarray(tab["strain"])
    k = int(np.argmin(np.abs(e - 0.5 * p.strain_at_peak)))
    ratio = float(tab["kinetic_energy"][k] / tab["strain_energy"][k])
    return (f"{name:28s} peak {p.peak / 1e6:7.3f} MPa  E {p.modulus / 1e9:6.3f} GPa  onset "
            f"{p.onset_ratio:5.2f}  cracked peak {100 * p.cracked_at_peak:5.1f}%  1.2x "
            f"{100 * p.cracked_at_1p2:5.1f}%  G(1.5x) {p.energy_at_1p5:8.1f} J  KE/U(half peak) "
            f"{ratio:.1e}" + balance(tab) + ("" if p.reaches_1p5 else "  [table ends before 1.5x]"))


def balance(tab):
    """The energy account of ucs_output.inc at the end: the platens' work, the viscous
    dissipation, the artificial stress's work, the fracture energy, the plastic work of the
    broken parts' returns ('residual incremental'; J per m) and the largest
    |energy_residual| over the run / the final work."""
    if "energy_residual" not in tab.names:
        return ""
    w = float(tab["work"][-1])
    res = float(np.abs(np.asarray(tab["energy_residual"])).max() / w) if w else float("nan")
    rd = (f" return {tab['residual_dissipation'][-1]:.1f}" if "residual_dissipation" in tab.names
          else "")
    return (f"  W {w:.1f} visc {tab['viscous'][-1]:.1f} art {tab['artificial_stress_work'][-1]:.2f} "
            f"G {tab['fracture_energy'][-1]:.1f}{rd} J |res|/W {100 * res:.2f}%")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", default=["mesh", "tension", "rate", "lattice", "gii"])
    ap.add_argument("--dx", type=float, nargs="+", default=[0.004, 0.002, 0.001])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", default=None, help="folder for the runs (default: a temporary one)")
    ap.add_argument("--figure", default=None)
    ap.add_argument("--pattern", default=None,
                    help="also run ucs_progressive.in at dx 2 mm with dumps and plot the damage at "
                         "0.9, 1 and 1.2 x the peak strain and at the end (a PNG path)")
    ap.add_argument("--pattern-flaws", default=None,
                    help="the same for hydrofrac_intact.in in mode softening (water-filled flaws), "
                         "with the distance of the first cracks from the flaw tips")
    ap.add_argument("--reuse", action="store_true",
                    help="with --keep: summarise the runs there that finished instead of rerunning them")
    a = ap.parse_args(argv)
    todo = runs(a.cases, a.dx)
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(a.keep or tmp)

        def one(i):
            name, deck, vars_, sign, dx = todo[i]
            d = base / f"run{i:02d}"
            log = d / "log.lammps"
            if a.reuse and log.exists() and "Total wall time" in log.read_text():
                return name, io.read_dat(d / "run.dat"), sign, dx
            try:
                tab = launch.run_deck(deck, d, vars_)
            except launch.LammpsError as e:    # a run that stops: what it wrote, and why
                print(f"{name}: {str(e).splitlines()[0][:200]}", flush=True)
                tab = io.read_dat(d / "run.dat")
                name += " [stopped]"
            return name, tab, sign, dx

        with ThreadPoolExecutor(a.jobs) as ex:
            done = list(ex.map(one, range(len(todo))))
        for name, tab, sign, dx in done:
            print(summary(name, tab, sign, dx), flush=True)
        dips = [(n, t) for n, t, _, _ in done if n.startswith("dip ")]
        if dips:
            paper = {"60": 0.41, "90": 0.97}
            print("dip sweep, first peak / 17.6 MPa (paper: U-shaped, 41% at 60 deg, 97% at 90 deg):")
            for n, t in dips:
                p = rock.progressive(t, 1)
                d = n.split()[1]
                ref = f"  paper {100 * paper[d]:.0f}%" if d in paper else ""
                print(f"  {d:>2s} deg  {p.peak / 1e6:6.2f} MPa  {100 * p.peak / 17.6e6:5.1f}%{ref}")
        if a.figure:
            figure(done, a.figure)
            print("wrote", a.figure)
        if a.pattern:
            pattern(base / "pattern", a.pattern)
            print("wrote", a.pattern)
        if a.pattern_flaws:
            pattern(base / "pattern_flaws", a.pattern_flaws, HYDRO,
                    {"fracture": "softening"}, (0.5, 0.9, 1.0), tips=True)
            print("wrote", a.pattern_flaws)
    return 0


def figure(done, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, tab, sign, dx in done:
        if name.startswith("tension"):
            continue
        e, s = sign * np.asarray(tab["strain"]), sign * np.asarray(tab["stress"])
        n = round(W / dx) * round(H / dx)
        c = (np.asarray(tab["cracks_tensile"]) + np.asarray(tab["cracks_shear"])) / n
        ax[0].plot(100 * e, s / 1e6, label=name)
        ax[1].plot(100 * e, 100 * c, label=name)
    ax[0].set(xlabel="axial strain (%)", ylabel="axial stress (MPa)")
    ax[1].set(xlabel="axial strain (%)", ylabel="cracked particles (% of the sample)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def flaw_tips(dx=0.002):
    """The four tips of hydrofrac_intact.in's flaws (its defaults: 12.7 mm flaws at 45 deg, a
    12.7 mm bridge at 45 deg through the sample centre)."""
    L = br = 0.0127
    be = al = np.radians(45.0)
    ex, ey = np.cos(be), np.sin(be)
    bx, by = 0.5 * br * np.cos(be + al), 0.5 * br * np.sin(be + al)
    x1, y1, x2, y2 = W / 2 - bx, H / 2 - by, W / 2 + bx, H / 2 + by
    return np.array([[x1, y1], [x1 - L * ex, y1 - L * ey], [x2, y2], [x2 + L * ex, y2 + L * ey]])


def pattern(d, path, deck=PROG, vars_=None, factors=(0.9, 1.0, 1.2), tips=False, dx=0.002):
    from cdsph import plots

    dump_dt = 1.0e-5 if tips else 2.0e-5
    log = d / "log.lammps"
    if not (log.exists() and "Total wall time" in log.read_text()):
        try:
            launch.run_deck(deck, d, {**(vars_ or {}), "dump_dt": dump_dt})
        except launch.LammpsError as e:    # what it wrote up to the stop
            print(f"pattern run: {str(e).splitlines()[0][:200]}")
    tab = io.read_dat(d / "run.dat")
    frames = io.read_dump(d / "run.pattern.dump")
    p = rock.progressive(tab, round(W / dx) * round(H / dx))
    t, e = np.asarray(tab["time"]), np.asarray(tab["strain"])
    times = np.arange(len(frames)) * dump_dt          # the dump's first frame is at time 0
    pick = {}
    for f in factors:
        te = float(np.interp(f * p.strain_at_peak, e, t))
        k = int(np.argmin(np.abs(times - te)))
        pick[f"{f:g} x peak strain"] = frames[k]
    pick["end"] = frames[-1]
    plots.damage_pattern(pick, tab, path)
    print(summary(deck.name, tab, 1.0, dx))
    if tips:    # where the first cracks are: distance to the nearest flaw tip
        tp = flaw_tips(dx)
        for f in frames:
            c = f["i_crack"] > 0
            if c.any():
                pts = np.c_[f["x"][c], f["y"][c]]
                dist = np.min(np.linalg.norm(pts[:, None, :] - tp[None], axis=2), axis=1)
                print(f"first cracks at step {f.step}: {int(c.sum())}, at "
                      f"{', '.join(f'{v:.1f}' for v in dist / dx)} dx from the nearest flaw tip")
                break

if __name__ == "__main__":
    sys.exit(main())
