#!/usr/bin/env python3
"""The QYS convergence protocol (issue 17 item 7): fine-window spacing and Weibull seed, on the
scenarios whose answers the docs quote.

    .venv/bin/python bench/qys_convergence.py [--spacings 0.5 0.35 0.25] [--seeds 20151 20152]
        [--names qys_roof_0 qys_roof_45 qys_bottom_60] [--reference 0.2] [--dips]
        [--jobs 2] [--t-end 2] [--outdir runs/qys_convergence] [--table-only] [--var k=v ...]
        [--moved-profile] [--crack-profile] [--record FILE]

Each run is one deck on one rank (`nice lmp`, --jobs at once) with -var dx 1 -var dx_fine <s>
-var seed <seed> -var t_dump <t_end/2> and the decks' other defaults (--var adds more); a run
whose log ends with LAMMPS' "Total wall time" is not run again, so the grid can be filled over
several calls; the finest windows run first (the longest runs first: the shortest wall time).
--reference 0.2 adds one run of each scenario at dx_fine 0.2 (dx 0.8, the paper's spacing,
seed 20151); --dips adds roof_30, roof_60 and roof_90 at the two finest spacings (seed
20151), for the ranking.

The measures, fixed before the runs (docs/speed_accuracy.md, "QYS convergence"):
- stage: the last stage reached in t_end (cdsph.qys.analyse);
- breakthrough: t_III, the start of stage III (the barrier has lost its load and the measuring
  point has moved 0.1 m); PP: t_PP, the time of the largest cave water speed;
- collapsed area: the rock (i_phase 1 or 2) whose particles moved more than 0.1 m (the stage-III
  displacement) between the first and the last frame of <out>.dump, each particle's area its
  mass / 2500 kg/m^3 (per metre of tunnel); cracked area: the rock with i_crack != 0 at the end;
- between the two finest spacings, per scenario and seed: times within 15% of the finer one's (a
  time not reached at both: agrees; at one only: disagrees), collapsed areas within 20% of the
  finer one's (both under 1 m^2, one coarse particle: agrees), the same stage for both seeds;
- the dip ranking of the five roof cases (cdsph.qys.rank, seed 20151) at the two finest
  spacings: Kendall tau >= 0.8 (scipy.stats.kendalltau).
Prints the table and the checks; asserts nothing (a benchmark, not a test). --moved-profile also
prints, per finished run, the rock area that moved more than 0.02, 0.05, 0.1, 0.2, 0.5, 1 and 2 m
between the first and the last frame (a diagnostic of how sharply the collapsed area's 0.1 m
threshold separates moved from resting rock, added 2026-12-22: not a measure of the protocol),
and how much of the collapsed area is still intact (IP, with its mean damage) or DP (added
2026-12-25).
--crack-profile prints, per finished run, the fraction of the rock that has cracked at the end in
the fine windows and in bands of distance beyond them (the largest of the four distances to a
window's faces, the windows' boxes read from the run's log), a diagnostic of where the rock
cracks (2026-12-22: not a measure of the protocol).

--record FILE (added 2026-12-24) keeps the measures of finished runs in a JSON file: each run
measured in this call is written to it (with the commit of the checkout and the date when it
is measured, which a later --table-only call renews, and the run's -var values), and a row
whose run is not in --outdir is taken from the file, marked "recorded" in the table; a recorded row is not run again unless --rerun-recorded is given
(2026-12-25). The runs of a grid take hours and their directories are not kept in
the repository; bench/qys_convergence_record.json holds the rows the docs quote, each one
remade by running the bench without it.
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "bench"))
from cdsph import io, qys  # noqa: E402
from qys_grid import add_grid_arguments, finished, run_grid, wall_time  # noqa: E402

ROOF = [f"qys_roof_{d}" for d in (0, 30, 45, 60, 90)]
D_SLIDE = 0.1      # m, the stage-III displacement (cdsph.qys.detect's d_slide)
RHO_ROCK = 2500.0  # kg/m^3, the scene's rho_r
T_TOL, A_TOL, A_MIN, TAU_MIN = 0.15, 0.20, 1.0, 0.8




PROFILE = (0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0)    # m, --moved-profile's thresholds


def start_positions(f0, f1) -> tuple[np.ndarray, np.ndarray]:
    """x, y in frame f0 of each particle of frame f1 (by id; NaN for one not in f0)."""
    pos0 = dict(zip(f0["id"].astype(int), zip(f0["x"], f0["y"])))
    ids = f1["id"].astype(int)
    return (np.array([pos0.get(i, (np.nan, np.nan))[0] for i in ids]),
            np.array([pos0.get(i, (np.nan, np.nan))[1] for i in ids]))


def moved_profile(dump: Path) -> tuple[list[float], tuple[float, float, float]]:
    """Rock area (m^2) that moved more than each of PROFILE between the first and last frame,
    and of the rock that moved more than D_SLIDE (the collapsed area): the area still intact (IP,
    i_phase 1), the area of DPs (2), and the moved IPs' area-weighted mean damage (NaN without
    any)."""
    frames = io.read_dump(dump)
    f0, f1 = frames[0], frames[-1]
    x0, y0 = start_positions(f0, f1)
    rock = ((f1["i_phase"] == 1) | (f1["i_phase"] == 2)) & ~np.isnan(x0)
    disp = np.hypot(f1["x"] - x0, f1["y"] - y0)
    area = f1["mass"] / RHO_ROCK
    prof = [float(area[rock & (disp > t)].sum()) for t in PROFILE]
    moved = rock & (disp > D_SLIDE)
    ip, dp = moved & (f1["i_phase"] == 1), moved & (f1["i_phase"] == 2)
    dmg = float(np.average(f1["damage"][ip], weights=area[ip])) if ip.any() else float("nan")
    return prof, (float(area[ip].sum()), float(area[dp].sum()), dmg)


CRACK_BANDS = ((0, 2), (2, 4), (4, 6), (6, 9), (9, 13), (13, 20))    # m beyond the windows
_WINDOW = re.compile(r"\[([-0-9.e+]+), ([-0-9.e+]+)\] x \[([-0-9.e+]+), ([-0-9.e+]+)\]")


def window_boxes(log: Path) -> list[tuple[float, ...]]:
    """The fine windows' boxes (xlo, xhi, ylo, yhi) from the run's log: cdsph/bands' line, or
    the line of the deck's former hand-built windows ("QYS resolutions: ...")."""
    text = log.read_text(errors="replace")
    lines = [ln for ln in text.splitlines() if ln.startswith("cdsph/bands: band edges")
             or ln.startswith("QYS resolutions: band edges")]
    if not lines:
        return []
    line = lines[-1].split("windows", 1)[1].split(", 0.", 1)[0] if "QYS" in lines[-1] \
        else lines[-1].split("windows", 1)[1]
    return [tuple(float(v) for v in m.groups()) for m in _WINDOW.finditer(line)][:2]


def crack_profile(out: Path) -> list[tuple[str, float, int]]:
    """(band, cracked fraction of the rock, particles) in the windows and at CRACK_BANDS beyond
    them, each particle placed by its position in the first frame."""
    frames = io.read_dump(Path(f"{out}.dump"))
    f0, f = frames[0], frames[-1]
    x, y = start_positions(f0, f)    # the distance from where each particle started
    boxes = window_boxes(Path(f"{out}.log"))
    dist = np.full(len(x), np.inf)
    for x0, x1, y0, y1 in boxes:
        dist = np.minimum(dist, np.maximum.reduce([x0 - x, x - x1, y0 - y, y - y1,
                                                   np.zeros_like(x)]))
    dist[np.isnan(x)] = np.inf
    rock = (f["i_phase"] == 1) | (f["i_phase"] == 2)
    cracked = f["i_crack"] != 0
    res = [("windows", rock & (f["type"] <= 3))]
    res += [(f"{lo}-{hi} m", rock & (f["type"] >= 4) & (dist > lo) & (dist <= hi))
            for lo, hi in CRACK_BANDS]
    return [(name, float(cracked[sel].mean()) if sel.any() else float("nan"), int(sel.sum()))
            for name, sel in res]


def areas(dump: Path) -> tuple[float, float, float, float]:
    """(collapsed, cracked) rock area in m^2 from the first and last frame of the dump, the
    median displacement (m) of the rock that started more than 25 m from the domain's centre (a
    diagnostic of the far field's creep, added after the first rows had run: not a measure of
    the protocol), and the cracked area beyond the fine windows (the shell's and the outside's
    types 4-7 of qys_scene.inc: a diagnostic of cracks that reach the coarser bands, added
    2026-12-22 while the 0.35 m rows were rerun: not a measure of the protocol)."""
    frames = io.read_dump(dump)
    f0, f1 = frames[0], frames[-1]
    rock = (f1["i_phase"] == 1) | (f1["i_phase"] == 2)
    area = f1["mass"] / RHO_ROCK
    pos0 = dict(zip(f0["id"].astype(int), zip(f0["x"], f0["y"])))
    moved = np.array([np.hypot(x - pos0[i][0], y - pos0[i][1]) > D_SLIDE if i in pos0 else False
                      for i, x, y in zip(f1["id"].astype(int), f1["x"], f1["y"])])
    far = np.array([np.hypot(pos0[i][0] - 35.0, pos0[i][1] - 35.0) > 25.0 if i in pos0 else False
                    for i in f1["id"].astype(int)])
    disp = np.array([np.hypot(x - pos0[i][0], y - pos0[i][1]) if i in pos0 else 0.0
                     for i, x, y in zip(f1["id"].astype(int), f1["x"], f1["y"])])
    creep = float(np.median(disp[rock & far])) if np.any(rock & far) else 0.0
    cracked = rock & (f1["i_crack"] != 0)
    return (float(area[rock & moved].sum()), float(area[cracked].sum()), creep,
            float(area[cracked & (f1["type"] >= 4)].sum()))




def measure(out: Path) -> dict:
    r = qys.analyse(f"{out}.dat")
    collapsed, cracked, creep, coarse = areas(Path(f"{out}.dump"))
    return {"result": r, "stage": r.stages.stage, "t_III": r.stages.t_III, "t_PP": r.stages.t_PP,
            "collapsed": collapsed, "cracked": cracked, "creep": creep, "coarse": coarse,
            "wall": wall_time(out)}


def record_key(row, t_end: float, extra: dict) -> str:
    """The record's key of a run: scenario, spacings, seed, t_end and the added -var values."""
    n, s, seed, dx = row
    more = "".join(f" {k}={v}" for k, v in sorted(extra.items()))
    return f"{n} dx{dx:g} fine{s:g} seed{seed} t_end{t_end:g}{more}"


def _plain(v):
    return v.item() if isinstance(v, np.generic) else v


def to_record(m: dict, vars_: dict) -> dict:
    """A JSON-ready copy of measure()'s dict, with the commit, the date and the run's -var."""
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    res = {k: _plain(v) for k, v in dataclasses.asdict(m["result"]).items()}
    res["stages"] = {k: _plain(v) for k, v in res["stages"].items()}
    return {**{k: _plain(v) for k, v in m.items() if k != "result"}, "result": res,
            "commit": commit, "date": datetime.date.today().isoformat(),
            "vars": {k: str(v) for k, v in vars_.items()}}


def from_record(d: dict) -> dict:
    """measure()'s dict from a record (its "result" a qys.Result again), marked recorded."""
    res = dict(d["result"])
    res["stages"] = qys.Stages(**res["stages"])
    return {**d, "result": qys.Result(**res), "recorded": f"{d['date']}, {d['commit']}"}


def times_agree(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= T_TOL * abs(b)


def areas_agree(a, b) -> bool:
    return (a < A_MIN and b < A_MIN) or abs(a - b) <= A_TOL * b


def fmt_t(t):
    return "-" if t is None else f"{t:.3f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spacings", type=float, nargs="+", default=[0.5, 0.35, 0.25])
    ap.add_argument("--seeds", type=int, nargs="+", default=[20151, 20152])
    ap.add_argument("--names", nargs="+", default=["qys_roof_0", "qys_roof_45", "qys_bottom_60"])
    ap.add_argument("--reference", type=float, help="one run of each name at this dx_fine (dx 0.8)")
    ap.add_argument("--dips", action="store_true", help="roof_30/60/90 at the two finest spacings")
    ap.add_argument("--moved-profile", action="store_true",
                    help="the area moved beyond 0.02 ... 2 m per run (a diagnostic)")
    ap.add_argument("--crack-profile", action="store_true",
                    help="cracked fraction in the windows and beyond them per run (a diagnostic)")
    ap.add_argument("--record", metavar="FILE",
                    help="keep the measures in FILE (JSON); rows without a run are read from it")
    ap.add_argument("--rerun-recorded", action="store_true",
                    help="with --record: run the rows the record holds too (default: not rerun)")
    add_grid_arguments(ap, "qys_convergence")
    a = ap.parse_args()
    base, extra = Path(a.outdir), dict(a.var)
    sp = sorted(a.spacings, reverse=True)
    fine2 = sp[-2:] if len(sp) >= 2 else sp
    rows = [(n, s, seed, 1.0) for s in sp for seed in a.seeds for n in a.names]
    if a.dips:
        rows += [(n, s, a.seeds[0], 1.0) for s in fine2 for n in ROOF if n not in a.names]
    if a.reference:
        rows += [(n, a.reference, a.seeds[0], 0.8) for n in a.names]

    def out_of(n, s, seed, dx):
        return base / f"dx{dx:g}_fine{s:g}_s{seed}" / n

    jobs = [(out_of(*row), row[0], {"dx": row[3], "dx_fine": row[1], "seed": row[2],
                                   "t_end": a.t_end, "t_dump": a.t_end / 2, **extra})
            for row in rows]
    rec_path = Path(a.record) if a.record else None
    rec = json.loads(rec_path.read_text()) if rec_path and rec_path.is_file() else {}
    if not a.table_only:    # the finest (longest) runs first: the grid's wall time is the shortest
        todo = [j for row, j in zip(rows, jobs)
                if a.rerun_recorded or record_key(row, a.t_end, extra) not in rec]
        run_grid(sorted(todo, key=lambda j: j[2]["dx_fine"]), a.jobs)
    got = {row: measure(out_of(*row)) for row in rows if finished(out_of(*row))}
    if rec_path:    # read again: another call may have recorded runs while this one ran
        rec = json.loads(rec_path.read_text()) if rec_path.is_file() else {}
        for row, (_, _, vars_) in zip(rows, jobs):
            key = record_key(row, a.t_end, extra)
            if row in got:
                rec[key] = to_record(got[row], vars_)
            elif key in rec:
                got[row] = from_record(rec[key])
        rec_path.write_text(json.dumps(dict(sorted(rec.items())), indent=1) + "\n")
    print(f"QYS convergence, {a.t_end} s (times in s, areas in m^2 per m of tunnel)"
          + (f", --var {extra}" if extra else ""))
    print("| scenario | dx / dx_fine (m) | seed | stage | breakthrough t_III | PP t_PP | "
          "collapsed area | cracked area | of it beyond the windows | far-field creep m | "
          "wall s (1 rank) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        m = got.get(row)
        if m is None:
            print(f"| {row[0]} | {row[3]:g} / {row[1]:g} | {row[2]} | not run |||||||")
            continue
        print(f"| {row[0]} | {row[3]:g} / {row[1]:g} | {row[2]} | "
              f"{qys.STAGE_NAMES[m['stage'] - 1]} | {fmt_t(m['t_III'])} | {fmt_t(m['t_PP'])} | "
              f"{m['collapsed']:.1f} | {m['cracked']:.1f} | {m['coarse']:.1f} | "
              f"{m['creep']:.3f} | {m['wall']:.0f}"
              + (f" (recorded {m['recorded']})" if "recorded" in m else "") + " |")
    print("\ncracks at the end, tensile / shear (the paper: tensile outnumber shear): " + "; ".join(
        f"{row[0].replace('qys_', '')} {row[1]:g} s{row[2]} {got[row]['result'].cracks_tensile}"
        f" / {got[row]['result'].cracks_shear}" for row in rows if row in got))
    if a.moved_profile:
        print("\nrock area (m^2) moved more than " + ", ".join(f"{t:g}" for t in PROFILE) + " m:")
        for row in rows:
            if row in got and "recorded" not in got[row]:
                prof, (ip, dp, dmg) = moved_profile(Path(f"{out_of(*row)}.dump"))
                print(f"- {row[0]} {row[3]:g} / {row[1]:g} seed {row[2]}: "
                      + " ".join(f"{v:.0f}" for v in prof)
                      + f"; of the collapsed area IP {ip:.1f}, DP {dp:.1f} (the moved IPs' mean "
                      f"damage {dmg:.2f})")
    if a.crack_profile:
        print("\ncracked fraction of the rock at the end: in the windows, then by distance beyond "
              "them (particles):")
        for row in rows:
            if row in got and "recorded" not in got[row]:
                print(f"- {row[0]} {row[3]:g} / {row[1]:g} seed {row[2]}: " + "; ".join(
                    f"{b} {fr:.2f} ({n})" for b, fr, n in crack_profile(out_of(*row))))
    if len(fine2) < 2:
        return
    c, f = fine2
    print(f"\nchecks between dx_fine {c:g} and {f:g} (the finer one the reference):")
    for n in a.names:
        stages = {}
        for seed in a.seeds:
            mc, mf = got.get((n, c, seed, 1.0)), got.get((n, f, seed, 1.0))
            if mc is None or mf is None:
                print(f"- {n} seed {seed}: incomplete")
                continue
            stages[seed] = (mc["stage"], mf["stage"])
            ok = [times_agree(mc["t_III"], mf["t_III"]), times_agree(mc["t_PP"], mf["t_PP"]),
                  areas_agree(mc["collapsed"], mf["collapsed"])]
            print(f"- {n} seed {seed}: breakthrough {'agrees' if ok[0] else 'disagrees'} "
                  f"({fmt_t(mc['t_III'])} / {fmt_t(mf['t_III'])}), PP "
                  f"{'agrees' if ok[1] else 'disagrees'} ({fmt_t(mc['t_PP'])} / "
                  f"{fmt_t(mf['t_PP'])}), collapsed area {'agrees' if ok[2] else 'disagrees'} "
                  f"({mc['collapsed']:.1f} / {mf['collapsed']:.1f})")
        if len(stages) == len(a.seeds) and len(stages) > 1:
            # the protocol's stage check: the seeds agree at each of the two spacings
            same = all(len({st[k] for st in stages.values()}) == 1 for k in (0, 1))
            print(f"- {n}: the same stage for every seed at each spacing: "
                  f"{'yes' if same else 'no'} ({stages})")
        if stages:
            kept = all(c == f for c, f in stages.values())
            print(f"- {n}: the same stage at both spacings: {'yes' if kept else 'no'} "
                  f"(seed: (stage at {c}, at {f}) {stages})")
    if a.dips:
        from scipy.stats import kendalltau

        ranks = []
        for s in fine2:
            res = [got.get((n, s, a.seeds[0], 1.0)) for n in ROOF]
            if any(m is None for m in res):
                print(f"- roof ranking at {s:g}: incomplete")
                return
            ranked = qys.rank([m["result"] for m in res])
            order = [r.name for r in ranked]
            ranks.append([order.index(Path(n).name) for n in ROOF])
            # each with what decided its place: the stage, then t_IV or the largest displacement
            print(f"- roof ranking at {s:g} (most dangerous first): " + ", ".join(
                f"{r.name.replace('qys_', '')} ({qys.STAGE_NAMES[r.stages.stage - 1]}, "
                + (f"t_IV {r.stages.t_IV:.3f} s" if r.stages.t_IV is not None
                   else f"disp {1e3 * r.disp_max:.1f} mm") + ")" for r in ranked))
        tau = kendalltau(*ranks).statistic
        print(f"- Kendall tau {tau:.2f} (target >= {TAU_MIN}): "
              f"{'met' if tau >= TAU_MIN else 'missed'}")


if __name__ == "__main__":
    main()
