"""The QYS sweep: any subset of the 20 scenarios under one ``mpirun``, the world communicator split
into groups (mpi4py), one LAMMPS instance per group (cdsph.launch.run_library), then the report.

    mpirun -np 2 .venv/bin/cdsph sweep --outdir out/qys_sweep          # all 20, 2 groups of 1 rank
    mpirun -np 2 .venv/bin/python -m cdsph.qys sweep --outdir out/qys_sweep     # the same
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import launch, qys

DECKS = launch.QYS


def run(names: list[str], groups: int, outdir: str | Path, lmp_vars: dict | None = None,
        comm=None, log=print, progress: bool = False) -> list[str]:
    """Run the scenarios ``names`` under the current MPI job: the world communicator is split into
    ``groups`` groups (rank r in group r % groups), each runs its share of the scenarios one after
    the other (round robin in the given order) with one LAMMPS instance on its ranks. Returns, on
    world rank 0, the names that finished; a failed scenario is reported and the rest go on.
    Each group leader logs each scenario with the time its group has left (the mean so far
    times the scenarios to go). ``progress``: world rank 0 also shows a tqdm bar of its group's
    share with that estimate (the shares are round robin, so its estimate is the sweep's), and
    logs through it."""
    from mpi4py import MPI

    world = comm or MPI.COMM_WORLD
    rank, size = world.Get_rank(), world.Get_size()
    if groups < 1 or groups > size:
        raise ValueError(f"groups must be in 1..{size} (the number of MPI ranks), got {groups}")
    for n in names:
        qys.parse(n)
    color = rank % groups
    sub = world.Split(color, rank)
    outdir = Path(outdir).resolve()
    outdir.mkdir(parents=True, exist_ok=True)
    mine = [n for i, n in enumerate(names) if i % groups == color]
    done = []
    t0 = time.time()
    bar = launch.progress_bar(len(mine), f"QYS sweep, group {color} of 0..{groups - 1}",
                              "scenario", progress and rank == 0)
    log = bar.write if not bar.disable else log
    for k, name in enumerate(mine):
        ts = time.time()
        ok = True
        try:
            launch.run_library(f"{name}.in", DECKS, {"out": outdir / name, **(lmp_vars or {})},
                               log=outdir / f"{name}.log", comm=sub)
        except Exception as e:  # noqa: BLE001 - report and go on with the others
            ok = False
            if sub.Get_rank() == 0:
                log(f"[group {color}] {name} FAILED: {e}")
        if ok:
            done.append(name)
        if sub.Get_rank() == 0:
            el = time.time() - t0
            log(f"[group {color}, {sub.Get_size()} rank(s)] {name} "
                f"{'done' if ok else 'failed'} in {time.time() - ts:.0f} s "
                f"({k + 1}/{len(mine)} of this group, {el:.0f} s elapsed, about "
                f"{el / (k + 1) * (len(mine) - k - 1):.0f} s left)")
            sys.stdout.flush()
        bar.update()
    bar.close()
    alld = world.gather(done if sub.Get_rank() == 0 else [], root=0)
    sub.Free()
    if rank == 0:
        return [n for n in names if any(n in d for d in alld)]
    return []


def add_arguments(p: argparse.ArgumentParser) -> None:
    """The options of ``cdsph sweep`` (and ``python -m cdsph.qys sweep``)."""
    p.add_argument("names", nargs="*", help="qys_<side>_<dip> ... (default: all 20)")
    p.add_argument("--groups", type=int, help="LAMMPS instances at once (default: one per rank)")
    p.add_argument("--outdir", default="qys_runs", help="folder of the runs and the report")
    p.add_argument("--var", action="append", default=[], type=launch.name_value,
                   metavar="NAME=VALUE", help="-var NAME VALUE for every deck")
    p.add_argument("--no-report", action="store_true", help="run only, no report")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def main(args: argparse.Namespace, prog: str = "cdsph") -> int:
    """``mpirun -np N <prog> sweep ...``: run the scenarios, then (on rank 0) the report of those
    that finished; exit status 1 when any failed."""
    names = args.names or list(qys.SCENARIOS)
    lv = dict(args.var)
    # scenario names only: a path or a '..' would run a deck from elsewhere or write outside
    # --outdir
    bad = [n for n in names if n not in qys.SCENARIOS]
    if bad:
        raise SystemExit(f"QYS sweep: {bad[0]!r} is not a QYS scenario name: expected "
                         "qys_<roof|bottom|left|right>_<0|30|45|60|90>, without a folder or suffix")
    missing = [n for n in names if not (DECKS / f"{n}.in").is_file()]
    if missing:
        raise SystemExit(f"QYS sweep: no deck {DECKS / (missing[0] + '.in')}: set CDSPH_INPUTS to "
                         "the lammps-inputs folder (it holds qys/)")
    from mpi4py import MPI

    from .report import qys_report

    world = MPI.COMM_WORLD
    groups = args.groups or min(world.Get_size(), len(names))
    t0 = time.time()
    if world.Get_rank() == 0:
        print(f"QYS sweep: {len(names)} scenario(s) in {groups} group(s) of "
              f"{world.Get_size()} rank(s), output in {args.outdir}", flush=True)
    done = run(names, groups, args.outdir, lv, progress=not args.no_progress)
    wall = time.time() - t0
    if world.Get_rank() == 0:
        print(f"QYS sweep: {len(done)}/{len(names)} finished in {wall:.0f} s", flush=True)
        if done and not args.no_report:
            cmd = "mpirun -np {} {} sweep {}{}".format(
                world.Get_size(), prog, " ".join(args.names),
                "".join(f" --var {k}={v}" for k, v in args.var))
            path = qys_report([Path(args.outdir) / f"{n}.dat" for n in done], args.outdir,
                              command=cmd, wall=wall)
            print("wrote", path, flush=True)
    return 0 if world.Get_rank() != 0 or len(done) == len(names) else 1
