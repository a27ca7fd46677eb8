#!/usr/bin/env python3
"""Water validation: every number and figure of docs/validation.md, from one command.

    .venv/bin/python bench/water_validation.py [--fine] [--np 1]

Runs the hydrostatic column at four spacings and the dam break at two (three with --fine),
ours and stock, and writes docs/figures/*.png and docs/figures/water_validation.json; prints a
Markdown table. Takes about 5 minutes on 2 cores (about 15 more with --fine).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
import numpy as np  # noqa: E402

from cdsph import io, launch, metrics, physics, plots, reference  # noqa: E402

HYDRO_DX = (0.1, 1 / 15, 0.04, 0.02)      # spacings that divide the 1 m column (the deck checks)
FIG = ROOT / "docs" / "figures"
A = 0.146
G = 9.81


def run(deck, vars_, work, np_=1):
    """Run a benchmark deck with its log in ``work``; the wall time (s)."""
    work.mkdir(parents=True, exist_ok=True)
    return launch.run(deck, launch.BENCH, vars_, log=work / "log.lammps", np_=np_,
                      lmp=str(ROOT / "build" / "lmp")).check().wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fine", action="store_true", help="also the dam break at a/80")
    ap.add_argument("--np", type=int, default=1)
    args = ap.parse_args()
    FIG.mkdir(parents=True, exist_ok=True)
    res = {"hydrostatic": [], "dam_break": []}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        # ---------------------------------------------------------------- hydrostatic
        hydro_tabs = {}
        for method, deck in [("ours", "hydrostatic.in"), ("stock", "hydrostatic_stock.in")]:
            for dx in HYDRO_DX:
                w = tmp / f"h_{method}_{dx}"
                wall = run(deck, {"dx": dx, "out": w / "h"}, w, args.np)
                tab = io.read_dat(w / "h.dat")
                fr = io.read_dump(w / "h.final.dump")[-1]
                lg = io.read_log(w / "log.lammps")
                wat = fr["type"] == 1
                row = {"method": method, "dx": dx, "wall_s": wall,
                       "psteps_per_s": lg.particle_steps_per_second()}
                for col in ("p_bottom", "p_mid"):
                    ref = tab.header_value(col)
                    row[col + "_err"] = metrics.settled(tab[col])[0] / ref - 1.0
                row["noise"] = metrics.hydrostatic_noise(fr["y"][wat], fr["c_rho"][wat],
                                                         tab.header_value("Hc"), 1000.0, 40.0,
                                                         2 * dx, x=fr["x"][wat], walls=(0, 1, 0))
                res["hydrostatic"].append(row)
                hydro_tabs[(method, dx)] = (tab, fr)
        t_o, f_o = hydro_tabs[("ours", HYDRO_DX[1])]       # the deck default, 1/15 m
        t_s, f_s = hydro_tabs[("stock", HYDRO_DX[1])]
        plots.hydrostatic(t_o, FIG / "hydrostatic.png", t_s,
                          dumps=[(f_o, "sph/fluid-lj"), (f_s, "stock sph/taitwater")],
                          params={"rho0": 1000.0, "c0": 40.0, "surface": t_o.header_value("Hc")})
        # ---------------------------------------------------------------- dam break
        fronts = {}
        spacings = [20, 40] + ([80] if args.fine else [])
        c0 = 10 * math.sqrt(2 * G * 2 * A)
        for method, deck in [("ours", "dam_break.in"), ("stock", "dam_break_stock.in")]:
            for n in spacings:
                if method == "stock" and n == 80:
                    continue
                dx = A / n
                w = tmp / f"d_{method}_{n}"
                wall = run(deck, {"dx": dx, "t_end": 0.3, "out": w / "db"}, w, args.np)
                tab = io.read_dat(w / "db.dat")
                e = metrics.front_error(tab["time"], tab["front"], A)
                e_mm = metrics.front_error(tab["time"], tab["front"], A, reference.MARTIN_MOYCE_1952)
                lg = io.read_log(w / "log.lammps")
                w2 = tmp / f"n_{method}_{n}"
                run(deck, {"dx": dx, "t_end": 0.15, "out": w2 / "db"}, w2, args.np)
                fr = io.read_dump(w2 / "db.final.dump")[-1]
                wat = fr["type"] == 1
                p = physics.tait_pressure(fr["c_rho"][wat], 1000.0, c0)
                noise = metrics.spatial_pressure_noise(fr["x"][wat], fr["y"][wat], p, 4 * dx,
                                                       1000.0 * G * 2 * A)
                res["dam_break"].append({"method": method, "a_over_dx": n, "dx": dx, "wall_s": wall,
                                         "psteps_per_s": lg.particle_steps_per_second(),
                                         "rms_ko": e.rms, "rms_mm": e_mm.rms, "shift": e.shift,
                                         "rms_shifted": e.rms_shifted, "noise_t015": noise})
                fronts[(method, n)] = tab
        plots.dam_break(fronts[("ours", 40)], A, FIG / "dam_break_front.png", fronts[("stock", 40)],
                        title="dam break, dx = a/40")
        # resolution study of the front: largest |Z(a/n) - Z(finest)| over T in [0, 3]
        finest = max(spacings)
        k = math.sqrt(2 * G / A)
        Tg = np.linspace(0.2, 3.0, 57)
        zf = np.interp(Tg, fronts[("ours", finest)]["time"] * k, fronts[("ours", finest)]["front"] / A)
        for row in res["dam_break"]:
            if row["method"] == "ours":
                tab = fronts[("ours", row["a_over_dx"])]
                z = np.interp(Tg, tab["time"] * k, tab["front"] / A)
                row["front_diff_to_finest"] = float(np.max(np.abs(z - zf) / zf))
        # error against cost
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for method, mk in [("ours", "o-"), ("stock", "s--")]:
            rows = [r for r in res["hydrostatic"] if r["method"] == method]
            ax1.loglog([r["wall_s"] for r in rows], [max(abs(r["p_mid_err"]), 1e-5) for r in rows], mk,
                       label=method)
            for r in rows:
                ax1.annotate(f"dx={r['dx']}", (r["wall_s"], max(abs(r["p_mid_err"]), 1e-5)), fontsize=7)
            rows = [r for r in res["dam_break"] if r["method"] == method]
            ax2.semilogx([r["wall_s"] for r in rows], [r["rms_ko"] for r in rows], mk, label=method)
            for r in rows:
                ax2.annotate(f"a/{r['a_over_dx']}", (r["wall_s"], r["rms_ko"]), fontsize=7)
        ax1.set_xlabel("wall time (s)")
        ax1.set_ylabel("|mid-depth pressure error|")
        ax1.set_title("hydrostatic column")
        ax1.legend()
        ax2.set_xlabel("wall time (s, to t = 0.3 s)")
        ax2.set_ylabel("front RMS error vs Koshizuka & Oka")
        ax2.set_title("dam break")
        ax2.legend()
        fig.tight_layout()
        fig.savefig(FIG / "water_error_vs_cost.png", dpi=120)
    (FIG / "water_validation.json").write_text(json.dumps(res, indent=1))
    print("| scene | method | dx | wall (s) | p-steps/s | result |")
    print("|---|---|---|---|---|---|")
    for r in res["hydrostatic"]:
        print(f"| hydrostatic | {r['method']} | {r['dx']} | {r['wall_s']:.1f} | {r['psteps_per_s']:.3g} | "
              f"p_bottom {100 * r['p_bottom_err']:+.2f}%, p_mid {100 * r['p_mid_err']:+.2f}%, "
              f"noise {100 * r['noise']:.2f}% |")
    for r in res["dam_break"]:
        extra = f", diff to finest {100 * r['front_diff_to_finest']:.1f}%" if "front_diff_to_finest" in r else ""
        print(f"| dam break | {r['method']} | a/{r['a_over_dx']} | {r['wall_s']:.1f} | {r['psteps_per_s']:.3g} | "
              f"front RMS {100 * r['rms_ko']:.1f}% (KO), {100 * r['rms_mm']:.1f}% (MM); shift {r['shift']:+.3f}"
              f" -> {100 * r['rms_shifted']:.1f}%; noise {100 * r['noise_t015']:.1f}%{extra} |")


if __name__ == "__main__":
    main()
