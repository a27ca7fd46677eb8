#!/usr/bin/env python3
"""Stability map: which runs stay stable over Courant number, h/dx and stabilisers, ours and stock.

    .venv/bin/python bench/stability_map.py [--scenes water rock] [--courants 0.1 0.15 ...]
        [--figures docs/figures] [--work <tmp>/stability_map] [--jobs 1]

water: the hydrostatic column at dx = 0.04 m to 2 s (damped for the first second, then free):
       ours with delta-SPH + alpha 0.02 (default), without delta-SPH, without artificial
       viscosity; stock at alpha 0.1 and 0.02. At rest, so clumping and kinetic energy are clean
       signals: KE bound 1% of the column's potential energy rho0 g H^2/2 (measured at rest: ours
       9e-5 J, stock 0.13 J, against 49 J).
dam:   the dam break at dx = a/20 to t = 0.6 s (through the impact on the far wall, where an
       unstable step shows first), ``sph/fluid-lj`` with delta-SPH + alpha 0.02 (the default),
       without delta-SPH, and without either; the stock ``sph/taitwater`` at alpha 0.1 (its
       default here) and 0.02. KE bound: the potential energy of the column above the floor,
       rho0 2a^2 g a. Clumping is reported, not judged: the splash disorders the particles.
rock:  the oscillating plate (Gray et al. 2001) at dx = 2 mm to t = 0.4 s (the deck's test
       window, 1.6 periods: weak artificial stress lets the free tip clump at 0.38 s,
       docs/validation_rock.md), ``sph/rock-damage`` with the deck's artificial
       stress (eps 1, excess form), eps 0.3 excess, Monaghan's form (eps 0.3), and none. No stock twin: the stock
       SPH package has no elastic solid. KE bound: 1.05 x the initial kinetic energy (no energy
       source in the scene).

Each run is classified by ``cdsph.stability`` (LAMMPS error, bounded kinetic energy, tensile
clumping from the nearest-neighbour distance); the script prints the map (S stable, F failed, w
where the style printed its Courant warning), the largest stable Courant number of each method
and h/dx, and writes ``<figures>/stability_<scene>.png`` and ``<figures>/stability.json``.
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import stability  # noqa: E402

BENCH = ROOT / "lammps-inputs" / "benchmarks"
A = 0.146

SCENES = {
    "water": dict(
        title="Hydrostatic column, dx = 0.04 m, to 2 s", dx=0.04, param="cfl",
        limit=0.15, limit_label="sph/fluid-lj warning 0.15 h/c0",
        hfacs=[1.3, 2.0], common={"t_end": 2.0}, clump=True,
        ke_bound=0.01 * 1000.0 * 9.81 * 0.5, types=[1],
        methods={
            "ours: delta 0.1, alpha 0.02": ("hydrostatic.in", {}),
            "ours: no delta, alpha 0.02": ("hydrostatic.in", {"delta": 0}),
            "ours: delta 0.1, no alpha": ("hydrostatic.in", {"alpha": 0}),
            "stock: alpha 0.1": ("hydrostatic_stock.in", {"alpha": 0.1}),
            "stock: alpha 0.02": ("hydrostatic_stock.in", {"alpha": 0.02}),
        }),
    "dam": dict(
        title="Dam break, dx = a/20, to 0.6 s", dx=A / 20, param="cfl",
        limit=0.15, limit_label="sph/fluid-lj warning 0.15 h/c0",
        hfacs=[1.3, 2.0], common={"t_end": 0.6}, clump=False,
        ke_bound=1000.0 * 2 * A * A * 9.81 * A, types=[1],
        methods={
            "ours: delta 0.1, alpha 0.02": ("dam_break.in", {}),
            "ours: no delta, alpha 0.02": ("dam_break.in", {"delta": 0}),
            "ours: no delta, no alpha": ("dam_break.in", {"delta": 0, "alpha": 0}),
            "stock: alpha 0.1": ("dam_break_stock.in", {"alpha": 0.1}),
            "stock: alpha 0.02": ("dam_break_stock.in", {"alpha": 0.02}),
        }),
    "rock": dict(
        title="Oscillating plate, dx = 2 mm, to 0.4 s", dx=0.002, param="cfl",
        limit=lambda hf: min(0.25, 0.3 / hf), limit_label="sph/rock-damage warning min(0.25 h, 0.3 dx)/c_p",
        hfacs=[1.2, 1.5], common={"t_end": 0.4}, clump=True,
        courants=[0.1, 0.2, 0.25, 0.3, 0.5],
        ke_bound=lambda ke: 1.05 * ke[0], types=[1, 2, 3],
        methods={
            "ours: art. stress 1.0 excess": ("oscillating_plate.in", {}),
            "ours: art. stress 0.3 excess": ("oscillating_plate.in", {"art": 0.3}),
            "ours: art. stress 0.3 Monaghan": ("oscillating_plate.in",
                                               {"art": 0.3, "artform": "monaghan"}),
            "ours: no art. stress": ("oscillating_plate.in", {"art": 0}),
        }),
}


def plot(name, sc, outcomes, courants, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = list(sc["methods"])
    fig, axes = plt.subplots(1, len(sc["hfacs"]), figsize=(4.2 * len(sc["hfacs"]), 0.5 * len(methods) + 1.8),
                             sharey=True, squeeze=False)
    for ax, hf in zip(axes[0], sc["hfacs"]):
        for r, m in enumerate(methods):
            for c, cfl in enumerate(courants):
                o = outcomes.get((m, hf, cfl))
                if o is None:
                    continue
                col = "tab:green" if o.stable else "tab:red"
                ax.add_patch(plt.Rectangle((c - 0.45, r - 0.4), 0.9, 0.8, color=col, alpha=0.8))
                if o.warned:
                    ax.text(c, r, "w", ha="center", va="center", fontsize=8, color="white")
                if not o.stable and "clumping" in o.reason:
                    ax.text(c, r, "c", ha="center", va="center", fontsize=8, color="white")
                elif not sc["clump"] and o.clump_fraction == o.clump_fraction:
                    # not judged here: print the clumped fraction (nearest neighbour < 0.5 dx)
                    ax.text(c, r - 0.25, f"{o.clump_fraction:.2f}", ha="center", va="center",
                            fontsize=6, color="black")
        lim = sc["limit"](hf) if callable(sc["limit"]) else sc["limit"]
        xs = [c for c, cfl in enumerate(courants) if cfl > lim * (1 + 1e-9)]
        if xs:
            ax.axvline(xs[0] - 0.5, color="k", ls="--", lw=1)
        ax.set_xlim(-0.6, len(courants) - 0.4)
        ax.set_ylim(-0.6, len(methods) - 0.4)
        ax.set_xticks(range(len(courants)))
        ax.set_xticklabels([f"{c:g}" for c in courants], fontsize=8)
        ax.set_yticks(range(len(methods)))
        ax.set_yticklabels(methods, fontsize=8)
        ax.set_xlabel("Courant number (dt c / h)")
        ax.set_title(f"h/dx = {hf:g}", fontsize=9)
    extra = "" if sc["clump"] else "; numbers: fraction with a neighbour closer than 0.5 dx"
    fig.suptitle(f"{sc['title']}: green stable, red failed (c: clumping), w: Courant warning\n"
                 f"dashed: {sc['limit_label']}{extra}", fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    ap.add_argument("--courants", nargs="+", type=float, default=None,
                    help="default: 0.1 0.15 0.2 0.25 0.3 0.5 0.7 1.0 (rock: up to 0.5)")
    ap.add_argument("--figures", default=str(ROOT / "docs" / "figures"))
    ap.add_argument("--work", default=str(Path(tempfile.gettempdir()) / "stability_map"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--replot", action="store_true",
                    help="no runs: redraw the maps from <figures>/stability.json")
    args = ap.parse_args()
    figs = Path(args.figures)
    figs.mkdir(parents=True, exist_ok=True)
    jpath = figs / "stability.json"
    store = json.loads(jpath.read_text()) if jpath.exists() else {}
    if args.replot:
        fields = set(stability.Outcome.__dataclass_fields__)
        for name in args.scenes:
            if name not in store:
                continue
            outs = {(d["method"], d["hfac"], d["courant"]):
                    stability.Outcome(**{k: v for k, v in d.items() if k in fields})
                    for d in store[name]}
            courants = sorted({k[2] for k in outs})
            print("wrote", plot(name, SCENES[name], outs, courants, figs / f"stability_{name}.png"))
        return 0
    t0 = time.perf_counter()
    for name in args.scenes:
        sc = SCENES[name]
        courants = args.courants or sc.get("courants", [0.1, 0.15, 0.2, 0.25, 0.3, 0.5, 0.7, 1.0])
        tasks = [(m, hf, c) for m in sc["methods"] for hf in sc["hfacs"] for c in courants]

        def one(task):
            m, hf, cfl = task
            deck, mv = sc["methods"][m]
            vars_ = {**sc["common"], **mv, "hfac": hf, sc["param"]: cfl}
            label = f"{name} {m} h{hf:g} c{cfl:g}"
            o = stability.run(deck, BENCH, vars_, sc["dx"], Path(args.work) / name, label,
                              sc["ke_bound"], sc["types"], clump=sc["clump"])
            print(f"  {label:55s} {'stable' if o.stable else 'FAILED'}{' (warned)' if o.warned else ''}"
                  f"  nn p01 {o.nn_p01:.3f} dx  KE {o.ke_max:.3g}/{o.ke_bound:.3g}  t {o.t_reached:.3g}"
                  f"  {o.wall:.1f} s  {o.reason[:90]}", flush=True)
            return task, o

        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
            outcomes = dict(ex.map(one, tasks))
        print(f"\n## {sc['title']}\n")
        for hf in sc["hfacs"]:
            print(f"h/dx = {hf:g}: " + "  ".join(f"{c:g}" for c in courants))
            for m in sc["methods"]:
                row = []
                for c in courants:
                    o = outcomes[(m, hf, c)]
                    row.append(("S" if o.stable else "F") + ("w" if o.warned else ""))
                ok = [c for c in courants if outcomes[(m, hf, c)].stable]
                top = max((c for c in ok if all(outcomes[(m, hf, d)].stable
                                                for d in courants if d <= c)), default=None)
                print(f"  {m:32s} {' '.join(f'{s:3s}' for s in row)}   stable up to {top}")
        store[name] = [dict(method=k[0], hfac=k[1], courant=k[2], **asdict(o))
                       for k, o in outcomes.items()]
        jpath.write_text(json.dumps(store, indent=1, default=float))
        print("wrote", plot(name, sc, outcomes, courants, figs / f"stability_{name}.png"), flush=True)
    print(f"total {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
