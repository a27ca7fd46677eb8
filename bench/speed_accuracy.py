#!/usr/bin/env python3
"""Speed against accuracy: error against cost for each benchmark scene, ours and stock together.

    .venv/bin/python bench/speed_accuracy.py [--scenes dam_break hydrostatic ucs sliding qys]
        [--fine] [--jobs 1] [--figures docs/figures] [--work <tmp>/speed_accuracy]

For each scene (``cdsph.tradeoff.SCENES``) runs every method variant (kernel cubic/Wendland,
delta-SPH on/off, artificial stress on/off, the stock LAMMPS twin where there is one) at each
particle spacing, prints one Markdown table per scene (particles, steps, particle-steps/s, wall
time, signed error against the scene's reference, failures with LAMMPS's message), the ratios
ours/stock of speed and of |error| at each spacing, and the coarsest spacing whose answer moves
by less than --tol when refined. Writes ``<figures>/tradeoff_<scene>.png`` (|error| against wall
time) and ``<figures>/tradeoff.json`` (every run). ``--fine`` adds one finer spacing per scene (the
evidence that the default is converged; slow). ``--jobs 2`` runs two decks at once on 2 cores
(half the time; costs are then those of a loaded machine, the same for ours and stock).
Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import plots, tradeoff  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", nargs="+", default=list(tradeoff.SCENES),
                    choices=list(tradeoff.SCENES))
    ap.add_argument("--fine", action="store_true", help="add the finer spacing of each scene")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--tol", type=float, default=0.01,
                    help="convergence: |error change| below this (relative units) on refinement")
    ap.add_argument("--figures", default=str(ROOT / "docs" / "figures"))
    ap.add_argument("--work", default=str(Path(tempfile.gettempdir()) / "speed_accuracy"))
    ap.add_argument("--replot", action="store_true",
                    help="no runs: redraw the charts and tables from <figures>/tradeoff.json")
    args = ap.parse_args()
    if args.replot:
        figs = Path(args.figures)
        for name in args.scenes:
            scene = tradeoff.SCENES[name]
            try:
                runs = tradeoff.load(figs / "tradeoff.json", name)
            except KeyError:
                continue
            print(f"\n## {scene.title}\n\nreference: {scene.reference}\n")
            print(tradeoff.table(runs))
            print("wrote", plots.error_cost(scene, runs, figs / f"tradeoff_{name}.png"))
        return 0

    figs = Path(args.figures)
    figs.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    for name in args.scenes:
        scene = tradeoff.SCENES[name]

        def progress(r):
            if not r.ok:
                st = "FAILED " + r.message[:80]
            elif scene.self_reference:
                st = f"value {r.value:.6g} (error against the finest run: after the sweep)"
            else:
                st = f"{100 * r.error:+.2f}%"
            print(f"  {name:12s} {r.variant:28s} dx {r.dx:<8.4g} {r.atoms:6d} particles "
                  f"{r.wall:7.1f} s {r.psteps:9.3g} p-steps/s  {st}", flush=True)

        runs = tradeoff.sweep(scene, Path(args.work) / name, fine=args.fine, jobs=args.jobs,
                              progress=progress)
        print(f"\n## {scene.title}\n\nreference: {scene.reference}\n")
        print(tradeoff.table(runs))
        rat = tradeoff.ratios(runs)
        if rat:
            print("\nours / stock at the same dx (speed: particle-steps/s; error: |error|):")
            for dx, v, sp, er in rat:
                print(f"  dx {dx:.4g}  {v:28s} speed {sp:.3f}  error {er:.3f}")
        for v in scene.variants:
            c = tradeoff.converged_dx(runs, v.name, args.tol)
            print(f"  {v.name:28s} coarsest dx within {100 * args.tol:g}% of every finer run: "
                  f"{c if c is not None else 'none in this sweep'}")
        tradeoff.save(runs, figs / "tradeoff.json")
        print("wrote", plots.error_cost(scene, runs, figs / f"tradeoff_{name}.png"), "\n",
              flush=True)
    print(f"total {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
