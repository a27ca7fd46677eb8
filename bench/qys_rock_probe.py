#!/usr/bin/env python3
"""The QYS probe with and without the DPs (issue 17 item 5; docs/qys.md#the-rock-probe-issue-17-item-5).

    .venv/bin/python bench/qys_rock_probe.py [--deck qys_roof_45] [--dx 1] [--t-end 0.6]
    .venv/bin/python bench/qys_rock_probe.py --dat runs/qys_rock_probe/qys_roof_45.dat

Runs the deck (one rank, under `nice`, output under runs/qys_rock_probe/) unless --dat names a
table already written, then prints, for the IP-only probe (sigma_v, sigma_h: the monitor
stress the stages follow) and the rock probe (sigma_v_rock, sigma_h_rock: IPs and DPs, the DPs
with their contact stress): the largest relative difference while no DP is in the disc, the
first time the disc holds no IP, the rock probe's tangential component after that (mean, median,
largest, the fraction of samples that read exactly 0) over three windows, and the stages that
cdsph.qys.detect finds on each probe (with and without the 0.1 m displacement gate of stage III).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, qys  # noqa: E402



def run(deck, out, vars_):
    """bench/qys_options.py's run (nice build/lmp on a QYS deck); the path of its .dat."""
    from qys_options import run as run_table    # bench/ is this script's folder

    run_table(deck, out, vars_)
    return Path(f"{out}.dat")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--deck", default="qys_roof_45")
    ap.add_argument("--dx", type=float, default=1.0)
    ap.add_argument("--t-end", type=float, default=0.6)
    ap.add_argument("--dat", help="a QYS table with the rock probe's columns (no run)")
    a = ap.parse_args(argv)
    dat = Path(a.dat) if a.dat else run(a.deck, ROOT / "runs" / "qys_rock_probe" / a.deck,
                                        {"dx": a.dx, "t_end": a.t_end})
    tab = io.read_dat(dat)
    tab.require(qys.COLUMNS + qys.ROCK_COLUMNS, "a QYS table with the rock probe")
    side, dip = qys.identify(dat, tab)
    t = tab["time"]
    name = qys.monitor_name(side)
    ip, rock = tab[name], tab[f"{name}_rock"]
    print(f"{dat}: side {side}, dip {dip}; monitor component {name}; "
          f"IPs in the disc at t = 0: {int(tab['n_ip'][0])}")
    nodp = tab["n_dp"] == 0
    for c in ("sigma_v", "sigma_h"):
        d = np.abs(tab[f"{c}_rock"][nodp] - tab[c][nodp]) / np.maximum(np.abs(tab[c][nodp]), 1.0)
        print(f"  no DP in the disc ({nodp.sum()} samples, to t = {t[nodp][-1]:.3f} s): "
              f"largest |{c}_rock / {c} - 1| = {d.max():.2e}")
    gone = np.nonzero(tab["n_ip"] == 0)[0]
    if not len(gone):
        print("  the disc keeps an IP to the end")
    else:
        k = gone[0]
        print(f"  no IP in the disc from t = {t[k]:.3f} s (IP-only probe reads 0 from then; "
              f"n_ip 0 to the end: {bool(np.all(tab['n_ip'][k:] == 0))}); DPs in the disc "
              f"since: {sorted(set(int(n) for n in tab['n_dp'][k:]))}")
        edges = [t[k], 0.1, 0.3, t[-1]]
        for lo, hi in zip(edges[:-1], edges[1:]):
            w = (t >= lo) & (t <= hi)
            if not w.any() or hi <= lo:
                continue
            r = rock[w] / 1e6
            print(f"  {lo:.3f}-{hi:.3f} s: {name}_rock mean {r.mean():.3f} MPa, median "
                  f"{np.median(r):.3f}, largest {r.max():.3f}, zero in {np.mean(r == 0):.0%} of "
                  f"{w.sum()} samples; {name} (IP-only) mean {ip[w].mean() / 1e6:.3f}")
    print("| probe | t_II s | t_III s | stage | smoothed peak MPa (at s) | t_III without the "
          "displacement gate s |")
    print("|---|---|---|---|---|---|")
    for lab, y in ((f"{name} (IP-only)", ip), (f"{name}_rock", rock)):
        s = qys.detect(t, y, tab["cave_p"], tab["cave_v"], disp=tab["disp"])
        u = qys.detect(t, y, tab["cave_p"], tab["cave_v"])
        print(f"| {lab} | {s.t_II} | {s.t_III} | {qys.STAGE_NAMES[s.stage - 1]} | "
              f"{s.s_peak / 1e6:.2f} ({s.t_peak}) | {u.t_III} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
