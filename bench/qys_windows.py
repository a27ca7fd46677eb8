"""Cost of the QYS scene with two resolutions against the uniform scene at the windows' spacing
(issue 16, item 4), both in one call.

    .venv/bin/python bench/qys_windows.py [--deck qys_bottom_60] [--dx 1.0] [--dx-fine 0.5]
                                          [--steps 400] [--np 1] [--repeat 3]   # about 2 minutes
    .venv/bin/python bench/qys_windows.py --speedup [--dx 0.8 --dx-fine 0.2] [--water 40000]
                                          [--var loadbalance=shift] [--repeat 3]

Each run does --steps steps of the in-situ phase (strengths off) and --steps of the excavation
(strengths on, the tunnel excavated at its first step); prints particles, loop time per phase,
seconds per step, bytes per particle (LAMMPS' per-rank memory x ranks / particles) and the
two-band run's ratios to the uniform one (medians over --repeat interleaved pairs: single runs
on these machines move by 10-25%). Measures; asserts nothing.

--speedup (issue 16 item 4: "2 ranks at least the stock fluid's 2-rank speed-up, measured in the
same call") runs the two-band scene on 1 and on 2 ranks and the stock dam break
(dam_break_stock.in, pair sph/taitwater, about --water water particles, --steps steps) on 1 and
on 2 ranks, the four interleaved in each of --repeat rounds, and prints each one's 2-rank
speed-up (seconds per step on 1 rank / on 2 ranks; per round, then the median and range) and the
windows' speed-up over the stock one. --var NAME=VALUE goes to the windows runs (e.g.
loadbalance=shift: LAMMPS' static balance before the first run).
"""

from __future__ import annotations

import argparse
import math
import re
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

CP = physics.p_wave_speed(12.0e9, 0.25, 2500.0)    # qys_scene.inc's matrix: 2400 m/s
_MEM = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \| \S+ Mbytes")


def run(work: Path, name: str, deck: str, vars_: dict, spacing: float, steps: int, np_: int):
    dt = 0.25 * 1.2 * spacing / CP          # the finest band's time step
    log = work / f"log.{name}"
    launch.run(f"{deck}.in", launch.QYS, {**vars_, "t_balance": (steps + 0.5) * dt,
                                          "t_end": steps * dt, "out": work / name,
                                          "t_dump": 4 * steps * dt}, log=log, np_=np_).check()
    lg = io.read_log(log)
    mem = [float(m) for m in _MEM.findall(log.read_text())]
    n = lg.atoms[0]
    return {"atoms": n, "insitu": lg.loop_times[0], "dig": lg.loop_times[-1],
            "steps": lg.steps[0], "bytes": mem[0] * 2 ** 20 * np_ / n}


def stock_water(work: Path, np_: int, water: int, steps: int) -> float:
    """Seconds per step of the stock dam break (dam_break_stock.in) with about ``water`` water
    particles for ``steps`` steps on ``np_`` ranks (as bench/water_speed.py sets it up)."""
    a = 0.146
    c0 = 10 * math.sqrt(2 * 9.81 * 2 * a)
    dx = a / math.sqrt(water / 2)
    dt = 0.125 * 2.0 * dx / c0            # the deck's Courant number 0.125 on h = 2 dx
    log = work / f"log.stock.{np_}"
    launch.run("dam_break_stock.in", launch.BENCH, {"dx": dx, "t_end": steps * dt,
                                                   "out": work / "stock", "t_dump": 0},
               log=log, np_=np_).check()
    lg = io.read_log(log)
    return lg.loop_times[-1] / lg.steps[-1]


def speedup(a) -> int:
    """The windows' and the stock water's 2-rank speed-ups, interleaved (--speedup)."""
    extra = dict(a.var)
    rounds = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for _ in range(a.repeat):
            r = {}
            for n in (1, 2):
                w = run(work, f"windows{n}", a.deck, {"dx": a.dx, "dx_fine": a.dx_fine, **extra},
                        a.dx_fine, a.steps, n)
                r["insitu", n] = w["insitu"] / w["steps"]
                r["dig", n] = w["dig"] / a.steps
                r["stock", n] = stock_water(work, n, a.water, a.steps)
                atoms = w["atoms"]
            rounds.append({k: r[k, 1] / r[k, 2] for k in ("insitu", "dig", "stock")})
            print("round: 2-rank speed-up " + ", ".join(f"{k} {v:.3f}" for k, v in
                                                       rounds[-1].items()), flush=True)
    print(f"{a.deck} with dx {a.dx} m and {a.dx_fine} m windows ({atoms} particles"
          + (f", --var {extra}" if extra else "") + f"), {a.steps} steps per phase; stock dam "
          f"break about {a.water} water particles, {a.steps} steps; {a.repeat} interleaved rounds")
    for k, label in (("insitu", "windows, in-situ"), ("dig", "windows, excavation"),
                     ("stock", "stock water")):
        v = sorted(r[k] for r in rounds)
        print(f"2-rank speed-up, {label}: median {statistics.median(v):.3f} (range {v[0]:.3f}-"
              f"{v[-1]:.3f})")
    for k, label in (("insitu", "in-situ"), ("dig", "excavation")):
        v = sorted(r[k] / r["stock"] for r in rounds)
        print(f"windows / stock speed-up, {label}: median {statistics.median(v):.3f} (range "
              f"{v[0]:.3f}-{v[-1]:.3f}; >= 1: the windows scale at least as well)")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--deck", default="qys_bottom_60")
    ap.add_argument("--dx", type=float, default=1.0, help="spacing outside the windows (m)")
    ap.add_argument("--dx-fine", type=float, default=0.5, help="spacing in the windows (m)")
    ap.add_argument("--steps", type=int, default=400, help="steps of each phase")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--repeat", type=int, default=3,
                    help="pairs of runs, interleaved (uniform, windows, uniform, ...); the ratios "
                    "are the medians over the pairs, with their range")
    ap.add_argument("--speedup", action="store_true",
                    help="2-rank speed-ups of the windows and of the stock water (docstring)")
    ap.add_argument("--water", type=int, default=40000, help="--speedup: stock water particles")
    ap.add_argument("--var", action="append", default=[], type=launch.name_value,
                    metavar="NAME=VALUE", help="--speedup: -var NAME VALUE for the windows runs")
    a = ap.parse_args()
    if a.speedup:
        return speedup(a)
    pairs = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for _ in range(a.repeat):
            uni = run(work, "uniform", a.deck, {"dx": a.dx_fine}, a.dx_fine, a.steps, a.np)
            two = run(work, "windows", a.deck, {"dx": a.dx, "dx_fine": a.dx_fine}, a.dx_fine,
                      a.steps, a.np)
            pairs.append((uni, two))
    print(f"{a.deck}, {a.np} rank(s), {a.steps} steps per phase: uniform dx {a.dx_fine} m "
          f"against dx {a.dx} m with {a.dx_fine} m windows")
    print(f"{'':9s} {'particles':>9s} {'in-situ (s)':>11s} {'excavation (s)':>14s} "
          f"{'B/particle':>10s}")
    for name, r in (("uniform", uni), ("windows", two)):    # the last pair
        print(f"{name:9s} {r['atoms']:9d} {r['insitu']:11.2f} {r['dig']:14.2f} {r['bytes']:10.0f}")
    for key, label in (("insitu", "in-situ"), ("dig", "excavation")):
        r = sorted(t[key] / u[key] for u, t in pairs)
        print(f"windows / uniform, {label} seconds per step: median {statistics.median(r):.3f} "
              f"(range {r[0]:.3f}-{r[-1]:.3f} over {len(r)} interleaved pairs)")
    print(f"windows / uniform: particles {two['atoms'] / uni['atoms']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
