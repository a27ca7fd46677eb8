"""Figures and the results table of docs/qys.md from a finished QYS sweep.

    mpirun -np 2 .venv/bin/cdsph sweep --outdir out/qys_sweep      # all 20
    .venv/bin/python bench/qys_figures.py out/qys_sweep [docs/figures]

Writes qys_geometry.png (the scene of four scenarios at t = 0), qys_summary.png (peak stress,
displacement, cracks against dip), qys_<name>.png for the paper's showcase scenarios, and prints
the Markdown results table (risk order) with the sweep's command and wall time from report.md.
"""

from __future__ import annotations

import sys
from pathlib import Path

from cdsph import plots, qys


def main(argv: list[str]) -> int:
    runs = Path(argv[0])
    figs = Path(argv[1]) if len(argv) > 1 else Path("docs/figures")
    figs.mkdir(parents=True, exist_ok=True)
    dats = [runs / f"{n}.dat" for n in qys.SCENARIOS if (runs / f"{n}.dat").exists()]
    geo = {n: runs / f"{n}.dump" for n in ("qys_roof_0", "qys_bottom_30", "qys_left_60",
                                           "qys_right_90") if (runs / f"{n}.dump").exists()}
    if geo:
        print("wrote", plots.qys_geometry(geo, figs / "qys_geometry.png"))
    results = [qys.analyse(d) for d in dats]
    print("wrote", plots.qys_summary(results, figs / "qys_summary.png"))
    for n in ("qys_roof_0", "qys_roof_45", "qys_bottom_0", "qys_bottom_60", "qys_left_0"):
        if (runs / f"{n}.dat").exists():
            print("wrote", plots.qys_scenario(runs / f"{n}.dat", figs / f"{n}.png",
                                              runs / f"{n}.dump"))
    rep = (runs / "report.md").read_text().splitlines() if (runs / "report.md").exists() else []
    for line in rep:
        if line.startswith("Command:") or line.startswith("|"):
            print(line)
    print()
    for side in qys.SIDES:
        a = qys.order_agreement(results, side)
        print(f"{side}: pairs ordered as the paper {'-' if a is None else f'{100 * a:.0f}%'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
