#!/usr/bin/env python3
"""The QYS scene's excavation and cave-water options (issue 17, items 1 and 2; docs/qys.md).

    .venv/bin/python bench/qys_options.py cave [--dx 1]           # sealed cave vs closed form
    .venv/bin/python bench/qys_options.py excavation [--deck qys_roof_0] [--dx 1] [--t-end 0.2]
    .venv/bin/python bench/qys_options.py path [--dx 1] [--t-end 0.2] [--no-cave]
    .venv/bin/python bench/qys_options.py head [--deck qys_roof_0] [--dx 1] [--t-end 0.2]
    .venv/bin/python bench/qys_options.py far [--deck qys_roof_0] [--dx 1] [--t-end 0.2]

``cave``: the cave water pressure at the end of the in-situ phase (the first row of <out>.dat,
t = 0, before any excavation step) of qys_roof_0 with `-var cave sealed` (the default) at
c0 = 250 and 1480 m/s, with the bedding given the matrix's elastic moduli (-var E2 12e9 -var nu2
0.25: one material, the closed form's) and with the scene's two materials, beside the closed form
``sealed_cave_pressure`` (derivation: docs/qys.md).

``excavation``: each of -var excavation sudden / insitu / gradual (t_release 0.05 and 0.1 s) at
the default strengths and at Table 3's (-var sfac 1: nothing breaks, so what moves is the
excavation's own wave); per run the cracks at t = 0.1 s, the probe's sigma_v and sigma_h at t = 0
and their mean over 0.1 ... t_end, and the ringing of sigma_v over the first 0.1 s: half its
peak-to-peak range, and the RMS of sigma_v minus its centred 20 ms moving average (the trend of a
gradual release removed) over 0.01 ... 0.09 s.

``path``: the elastic state (-var sfac 1) the barrier ends in after sudden and after insitu, at
--dx (and --no-cave: -var R_cave 0.01, no water): the probe's sigma_v and sigma_h at t = 0 and
their mean over the second half of the run, t_end/2 ... t_end (linear elasticity would make the
two paths end in the same state).

``head``: -var cave sealed against -var cave head (c0 250 and 1480 m/s): cave_p at t = 0 and its
mean and range over the first 0.1 s (at 1480 m/s the squeezed rock pushes the reset water back
up: the rebound of the closed form ``head_rebound``).

``far``: -var far_field held (the faces stay where the servos stopped them) against absorb
(viscous far-field faces after the in-situ phase, fix cdsph/load absorb), sudden excavation, at
the default strengths and at Table 3's; the columns of ``excavation``.

Runs one LAMMPS process at a time under `nice` (1 rank), outputs under runs/qys_options/.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, qys  # noqa: E402

QYS = launch.QYS    # lammps-inputs/qys, or $CDSPH_INPUTS/qys (a frozen copy for long grids)
LMP = os.environ.get("CDSPH_LMP", str(ROOT / "build" / "lmp"))
G = 9.81


def sealed_cave_pressure(p0, c0, sv, sh, E, nu, rho0=1000.0):
    """Pressure of a fluid-filled circular cavity in an infinite plane-strain elastic medium (E, nu)
    whose far field goes from 0 to (sv, sh) (compression positive) with the fluid sealed in,
    initially at p0, of bulk modulus Kf = rho0 c0^2: p = (p0 + a 2 (1 - nu) S) / (1 + a),
    S = (sv + sh)/2, a = 2 Kf (1 + nu)/E (docs/qys.md)."""
    kf = rho0 * c0 ** 2
    a = 2.0 * kf * (1.0 + nu) / E
    s = 0.5 * (sv + sh)
    return (p0 + a * 2.0 * (1.0 - nu) * s) / (1.0 + a)


def head_rebound(p0, p_sealed, c0, E, nu, rho0=1000.0):
    """Pressure after the cave water at p_sealed (in equilibrium with the rock) is reset to p0 and
    the rock relaxes onto it: p = (p0 + a p_sealed)/(1 + a), a = 2 Kf (1 + nu)/E."""
    a = 2.0 * rho0 * c0 ** 2 * (1.0 + nu) / E
    return (p0 + a * p_sealed) / (1.0 + a)


def scene_far_field(ycv, sv=10.0e6, sh=5.0e6, L=70.0, rho_r=2500.0):
    """The far-field stresses at the cave centre: the top face's sv plus the rock's weight down
    to the cave centre, and the right face's sh."""
    return sv + rho_r * G * (L - ycv), sh


def run(deck, out, vars_):
    """nice build/lmp -in <deck>.in from lammps-inputs/qys with -var out and vars_ (t_dump 0
    unless vars_ sets it); the .dat."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = ["nice", LMP, "-in", f"{deck}.in", "-log", f"{out}.log", "-screen", "none",
           "-var", "out", str(out)]
    # no dump unless asked for (LAMMPS keeps the first -var of a name: set it once)
    if "t_dump" not in vars_:
        cmd += ["-var", "t_dump", "0"]
    for k, v in vars_.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=QYS, check=True)
    return io.read_dat(f"{out}.dat")


def cmd_cave(args):
    outdir = ROOT / "runs" / "qys_options" / "cave"
    ycv = 30.5 + 4.0 + 5.0 + 2.0 + 6.0          # roof cave centre: crown 39.5 + gap 2 + R 6
    sv, sh = scene_far_field(ycv)
    E1, nu1, E2, nu2 = 12.0e9, 0.25, 4.0e9, 0.35
    print(f"qys_roof_0 at dx {args.dx} m, cave centre y = {ycv} m: far field sv = {sv / 1e6:.3f} "
          f"MPa (10 MPa + rho g d), sh = {sh / 1e6:.3f} MPa, p0 = 0.12 MPa")
    print("| c0 (m/s) | rock | cave_p deck (MPa) | closed form (MPa) | deck / closed form - 1 |")
    print("|---|---|---|---|---|")
    for c0 in (250.0, 1480.0):
        for label, extra in (("one material (E2 = E1, nu2 = nu1)", {"E2": E1, "nu2": nu1}),
                             ("two materials (the scene)", {})):
            tab = run("qys_roof_0", outdir / f"c{int(c0)}_{'one' if extra else 'two'}",
                      {"dx": args.dx, "t_end": 0.0025, "c0w": c0, **extra})
            p = tab["cave_p"][0]
            if extra:
                pc = sealed_cave_pressure(0.12e6, c0, sv, sh, E1, nu1)
                ref = f"{pc / 1e6:.3f}"
            else:
                # two materials: the matrix / bedding compliances averaged by area (0.8 / 0.2,
                # Reuss), an estimate, not a solution (docs/qys.md)
                kf = 1000.0 * c0 ** 2
                g1, g2 = E1 / (2 * (1 + nu1)), E2 / (2 * (1 + nu2))
                cp = 0.8 / (2 * g1) + 0.2 / (2 * g2)
                cs = 0.8 * (1 - nu1) / g1 + 0.2 * (1 - nu2) / g2
                pc = (0.12e6 + 2 * kf * cs * 0.5 * (sv + sh)) / (1 + 2 * kf * cp)
                ref = f"{pc / 1e6:.3f} (area-averaged compliance)"
            print(f"| {c0:.0f} | {label} | {p / 1e6:.3f} | {ref} | {p / pc - 1:+.1%} |")


def moving_average(y, n):
    k = np.ones(n) / n
    return np.convolve(y, k, mode="same")


def metrics(tab, t_end):
    t, sv, sh = tab["time"], tab["sigma_v"], tab["sigma_h"]
    cracks = tab["cracks_tensile"] + tab["cracks_shear"]
    i01 = int(np.argmin(abs(t - 0.1)))
    first = t <= 0.1 + 1e-9
    dt = t[1] - t[0]
    n = max(1, int(round(0.02 / dt)))
    osc = sv - moving_average(sv, n)
    win = (t >= 0.01) & (t <= 0.09)
    late = t >= 0.1 - 1e-9
    return {
        "cracks_0.1": int(cracks[i01]), "cracks_t": int(tab["cracks_tensile"][i01]),
        "sv0": sv[0], "sh0": sh[0], "sv_late": sv[late].mean(), "sh_late": sh[late].mean(),
        "half_p2p": 0.5 * (sv[first].max() - sv[first].min()),
        "rms_osc": float(np.sqrt(np.mean(osc[win] ** 2))),
    }


PROBE_HEADER = ("| strengths | cracks at 0.1 s | sigma_v t=0 | sigma_v mean 0.1-t_end "
                "| sigma_h t=0 | sigma_h mean 0.1-t_end | sigma_v half peak-to-peak 0-0.1 s "
                "| sigma_v RMS about 20 ms mean, 0.01-0.09 s |")


def probe_table(args, outdir, first, cases, strengths):
    """Run each (label, -var dict) of cases at each (sfac or None, label) of strengths and print
    the probe metrics as a table whose first column is `first`."""
    print(f"| {first} {PROBE_HEADER}")
    print("|---|---|---|---|---|---|---|---|---|")
    for sfac, slabel in strengths:
        for label, extra in cases:
            v = {"dx": args.dx, "t_end": args.t_end, **extra}
            if sfac is not None:
                v["sfac"] = sfac
            tag = label.replace(" ", "_") + ("" if sfac is None else "_sfac1")
            m = metrics(run(args.deck, outdir / f"{args.deck}_{tag}", v), args.t_end)
            print(f"| {label} | {slabel} | {m['cracks_0.1']} ({m['cracks_t']}) | "
                  f"{m['sv0'] / 1e6:.2f} | {m['sv_late'] / 1e6:.2f} | {m['sh0'] / 1e6:.2f} | "
                  f"{m['sh_late'] / 1e6:.2f} | {m['half_p2p'] / 1e6:.2f} | "
                  f"{m['rms_osc'] / 1e6:.3f} |", flush=True)


STRENGTHS = ((None, "the decks' default"), (1, "Table 3 (sfac 1)"))


def cmd_excavation(args):
    cases = [("sudden", {"excavation": "sudden"}), ("insitu", {"excavation": "insitu"}),
             ("gradual 0.05 s", {"excavation": "gradual", "t_release": 0.05}),
             ("gradual 0.1 s", {"excavation": "gradual", "t_release": 0.1})]
    print(f"{args.deck} at dx {args.dx} m, t_end {args.t_end} s; stresses at the probe in MPa, "
          "compression positive; cracks = tensile + shear (tensile)")
    probe_table(args, ROOT / "runs" / "qys_options" / "excavation", "excavation", cases,
                STRENGTHS)


def cmd_far(args):
    cases = [(far, {"far_field": far, "excavation": "sudden"}) for far in ("held", "absorb")]
    print(f"{args.deck} at dx {args.dx} m, t_end {args.t_end} s, sudden excavation; stresses at "
          "the probe in MPa, compression positive; cracks = tensile + shear (tensile)")
    probe_table(args, ROOT / "runs" / "qys_options" / "far", "far field", cases, STRENGTHS)


def cmd_path(args):
    outdir = ROOT / "runs" / "qys_options" / "path"
    extra = {"R_cave": 0.01} if args.no_cave else {}
    print(f"{args.deck} at dx {args.dx} m, t_end {args.t_end} s, sfac 1 (elastic)"
          f"{', no cave (R_cave 0.01)' if args.no_cave else ''}; probe stresses in MPa")
    print(f"| excavation | sigma_v t=0 | sigma_h t=0 | sigma_v mean {args.t_end / 2:g}-{args.t_end:g} s "
          f"| sigma_h mean {args.t_end / 2:g}-{args.t_end:g} s |")
    print("|---|---|---|---|---|")
    for exc in ("sudden", "insitu"):
        tag = f"{args.deck}_{exc}_dx{args.dx:g}{'_nocave' if args.no_cave else ''}"
        tab = run(args.deck, outdir / tag, {"dx": args.dx, "t_end": args.t_end, "sfac": 1,
                                            "excavation": exc, **extra})
        late = tab["time"] >= 0.5 * args.t_end - 1e-9
        print(f"| {exc} | {tab['sigma_v'][0] / 1e6:.2f} | {tab['sigma_h'][0] / 1e6:.2f} | "
              f"{tab['sigma_v'][late].mean() / 1e6:.2f} | {tab['sigma_h'][late].mean() / 1e6:.2f} |",
              flush=True)


def cmd_head(args):
    outdir = ROOT / "runs" / "qys_options" / "head"
    print(f"{args.deck} at dx {args.dx} m, t_end {args.t_end} s, default excavation (sudden); "
          "cave_p in MPa")
    print("| c0 (m/s) | cave | cave_p t=0 | mean 0-0.1 s | min-max 0-0.1 s | cracks at 0.1 s "
          "| head_rebound (matrix E, nu) |")
    print("|---|---|---|---|---|---|---|")
    for c0 in (250.0, 1480.0):
        p_sealed = None
        for cave in ("sealed", "head"):
            tab = run(args.deck, outdir / f"{args.deck}_{cave}_c{int(c0)}",
                      {"dx": args.dx, "t_end": args.t_end, "c0w": c0, "cave": cave})
            t, p = tab["time"], tab["cave_p"]
            f = t <= 0.1 + 1e-9
            i01 = int(np.argmin(abs(t - 0.1)))
            cr = int(tab["cracks_tensile"][i01] + tab["cracks_shear"][i01])
            if cave == "sealed":
                p_sealed, reb = p[0], "-"
            else:
                reb = f"{head_rebound(0.12e6, p_sealed, c0, 12.0e9, 0.25) / 1e6:.3f}"
            print(f"| {c0:.0f} | {cave} | {p[0] / 1e6:.3f} | {p[f].mean() / 1e6:.3f} | "
                  f"{p[f].min() / 1e6:.3f} - {p[f].max() / 1e6:.3f} | {cr} | {reb} |", flush=True)


CAVE_CENTRE = {"roof": (35.0, 47.5), "bottom": (35.0, 22.5), "left": (22.0, 35.0),
               "right": (48.0, 35.0)}
TUNNEL_CENTRE = (35.0, 35.0)
R_FAR = 20.0    # m: the far field is beyond this distance from both centres


def far_cracked(dump, side, times=(0.25, 0.5), t_dump=0.25):
    """Far-field cracking F (docs/qys.md, "Choosing the default excavation"): of the rock
    particles whose position in the first frame is more than R_FAR from the tunnel's and the
    cave's centre, the fraction cracked in the frames at `times`; the count of that rock."""
    frames = io.read_dump(dump)
    f0 = frames[0]
    rock0 = (f0["i_phase"] == 1) | (f0["i_phase"] == 2)
    xc, yc = CAVE_CENTRE[side]
    far0 = (rock0 & (np.hypot(f0["x"] - TUNNEL_CENTRE[0], f0["y"] - TUNNEL_CENTRE[1]) > R_FAR)
            & (np.hypot(f0["x"] - xc, f0["y"] - yc) > R_FAR))
    ids = f0["id"][far0].astype(int)
    out = []
    for t in times:
        f = frames[int(round(t / t_dump))]
        cracked = set(f["id"][f["i_crack"] != 0].astype(int))
        out.append(float(np.mean([i in cracked for i in ids])))
    return out, len(ids)


def cmd_default(args):
    """The measure and rule of docs/qys.md, "Choosing the default excavation"."""
    outdir = ROOT / "runs" / "qys_options" / "default"
    runs = [("qys_roof_0", {"dx": 1.0}), ("qys_roof_45", {"dx": 1.0}),
            ("qys_bottom_60", {"dx": 1.0}), ("qys_roof_0", {"dx": 1.0, "dx_fine": 0.35})]
    options = [("sudden", {"excavation": "sudden"}), ("insitu", {"excavation": "insitu"}),
               ("gradual 0.1 s", {"excavation": "gradual", "t_release": 0.1})]
    print(f"far-field cracking F: rock more than {R_FAR:g} m from the tunnel's and the cave's "
          f"centre, cracked fraction at 0.25 s (0.5 s); t_end {args.t_end} s, seed 20151")
    print("| deck | spacing | excavation | far rock particles | F at 0.25 s | F at 0.5 s "
          "| cracks at 0.25 s (all rock) | stage at 0.5 s |")
    print("|---|---|---|---|---|---|---|---|")
    worst = {label: 0.0 for label, _ in options}
    for deck, spacing in runs:
        for label, extra in options:
            sp = f"dx {spacing['dx']:g}" + (f", windows {spacing['dx_fine']:g}"
                                             if "dx_fine" in spacing else "")
            tag = f"{deck}_{label.replace(' ', '_')}_" + "_".join(f"{k}{v:g}"
                                                                  for k, v in spacing.items())
            out = outdir / tag
            tab = run(deck, out, {**spacing, "t_end": args.t_end, "t_dump": 0.25, **extra})
            (f25, f50), n = far_cracked(f"{out}.dump", deck.split("_")[1])
            worst[label] = max(worst[label], f25)
            i25 = int(np.argmin(abs(tab["time"] - 0.25)))
            cr = int(tab["cracks_tensile"][i25] + tab["cracks_shear"][i25])
            stage = qys.analyse(f"{out}.dat").stages.stage
            print(f"| {deck} | {sp} | {label} | {n} | {f25:.2%} | {f50:.2%} | {cr} | {stage} |",
                  flush=True)
    ok = [label for label, _ in options if worst[label] <= 0.01]
    print("qualify (F <= 1% in every run): " + (", ".join(ok) if ok else "none"))
    for choice in ("insitu", "gradual 0.1 s"):
        if choice in ok:
            print(f"rule: the default becomes {choice}")
            break
    else:
        print("rule: sudden stays; no option removes the far-field cracking")


def cracked_area(dump, t, t_dump=0.25, rho_rock=2500.0):
    """Rock area (m^2 per m) with a crack in the dump frame at time t."""
    f = io.read_dump(dump)[int(round(t / t_dump))]
    rock = (f["i_phase"] == 1) | (f["i_phase"] == 2)
    return float((f["mass"][rock & (f["i_crack"] != 0)] / rho_rock).sum())


def cmd_softening(args):
    """docs/qys.md, "Does the crack extent depend on the spacing?"."""
    from qys_grid import finished, wall_time  # noqa: E402  (qys_grid imports this module)
    outdir = ROOT / "runs" / "qys_options" / "softening"
    print(f"{args.deck}, sudden, seed 20151, to 0.25 s: cracked area (m^2) and far-field "
          "cracking F at 0.25 s")
    print("| fracture | spacing | cracked area | F | wall s (1 rank) |")
    print("|---|---|---|---|---|")
    areas = {}
    for mode in ("brittle", "softening"):
        for dxf in (0, 0.5, 0.35):
            out = outdir / f"{args.deck}_{mode}_dxf{dxf:g}"
            v = {"dx": 1.0, "t_end": 0.25, "t_dump": 0.25, "fracture": mode,
                 "excavation": "sudden"}
            if dxf:
                v["dx_fine"] = dxf
            if not finished(out):
                run(args.deck, out, v)
            a = cracked_area(f"{out}.dump", 0.25)
            (f25,), _ = far_cracked(f"{out}.dump", args.deck.split("_")[1], times=(0.25,))
            areas[mode, dxf] = a
            w = wall_time(out)
            wall = "-" if w is None else f"{w:.0f} s"
            sp = "dx 1" + (f", windows {dxf:g}" if dxf else "")
            print(f"| {mode} | {sp} | {a:.1f} | {f25:.2%} | {wall} |", flush=True)
    for mode in ("brittle", "softening"):
        a5, a35 = areas[mode, 0.5], areas[mode, 0.35]
        ok = abs(a5 / a35 - 1) <= 0.20 if a35 > 0 else a5 == 0
        print(f"{mode}: 0.5 m against 0.35 m windows {a5 / a35 - 1:+.1%} -> "
              f"{'objective' if ok else 'not objective'} (20%)")


def cmd_cascade(args):
    """docs/qys.md, "What cracks the far field": the in-situ state alone, one DP in it, and F
    against the strength factor (qys_roof_0, dx 1 m, seed 20151, to 0.25 s)."""
    outdir = ROOT / "runs" / "qys_options" / "cascade"
    print("| run | cracks at 0.25 s | F at 0.25 s |")
    print("|---|---|---|")
    base = {"dx": 1.0, "t_end": 0.25, "t_dump": 0.25}
    cases = [("no openings (excavation none, R_cave 0.01)", {"excavation": "none", "R_cave": 0.01}),
             ("no openings, one DP in a bedding band (10.5, 50.5)",
              {"excavation": "none", "R_cave": 0.01, "break_x": 10.5, "break_y": 50.5}),
             ("no openings, one DP in the matrix (10.5, 48.5)",
              {"excavation": "none", "R_cave": 0.01, "break_x": 10.5, "break_y": 48.5})]
    cases += [(f"sudden, sfac {sf:g}", {"excavation": "sudden", "sfac": sf})
              for sf in (0.07, 0.08, 0.09, 0.107329)]
    for label, extra in cases:
        tag = "_".join(f"{k}{v}" for k, v in extra.items())
        out = outdir / f"{args.deck}_{tag}"
        tab = run(args.deck, out, {**base, **extra})
        (f25,), _ = far_cracked(f"{out}.dump", args.deck.split("_")[1], times=(0.25,))
        cr = int(tab["cracks_tensile"][-1] + tab["cracks_shear"][-1])
        print(f"| {label} | {cr} | {f25:.2%} |", flush=True)


def cmd_cracks_map(args):
    """The cracks at 0.25 s of the `default` runs of qys_roof_0 at dx 1 m, on the particles'
    first positions (docs/figures/qys_far_cracks.png; run `default` first)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d = ROOT / "runs" / "qys_options" / "default"
    tags = [("sudden", "sudden"), ("insitu", "insitu"), ("gradual_0.1_s", "gradual 0.1 s")]
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.6))
    for ax, (tag, label) in zip(axs, tags):
        frames = io.read_dump(d / f"qys_roof_0_{tag}_dx1.dump")
        f0, f = frames[0], frames[1]
        c = dict(zip(f["id"].astype(int), f["i_crack"]))
        k = np.array([c.get(int(i), 0) for i in f0["id"]])
        col = np.where(k == 0, "0.85", np.where(k == 1, "tab:red", "tab:blue"))
        ax.scatter(f0["x"], f0["y"], s=1.5, c=col)
        for xc, yc in (TUNNEL_CENTRE, CAVE_CENTRE["roof"]):
            ax.add_patch(plt.Circle((xc, yc), R_FAR, fill=False, ls="--", lw=0.8))
        ax.set_aspect("equal")
        ax.set_xlim(-5, 75)
        ax.set_ylim(-5, 75)
        ax.set_title(f"{label}: cracks at 0.25 s")
    axs[0].set_ylabel("y (m); red tensile, blue shear; dashed: 20 m")
    fig.tight_layout()
    out = ROOT / "docs" / "figures" / "qys_far_cracks.png"
    fig.savefig(out, dpi=80)
    print(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="what", required=True)
    for name in ("cave", "excavation", "path", "head", "far", "default", "softening",
                 "cascade", "cracks-map"):
        s = sub.add_parser(name)
        s.add_argument("--no-cave", action="store_true")
        s.add_argument("--dx", type=float, default=1.0)
        s.add_argument("--deck", default="qys_roof_0")
        s.add_argument("--t-end", type=float, default=0.2)
    args = ap.parse_args(argv)
    {"cave": cmd_cave, "excavation": cmd_excavation, "path": cmd_path,
     "head": cmd_head, "far": cmd_far, "default": cmd_default,
     "softening": cmd_softening, "cascade": cmd_cascade,
     "cracks-map": cmd_cracks_map}[args.what](args)


if __name__ == "__main__":
    main()
