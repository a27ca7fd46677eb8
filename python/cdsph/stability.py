"""Stability map: run a deck over Courant number, h/dx and stabiliser settings; classify each run.

A run is **stable** when all of these hold (each failure is named in ``Outcome.reason``):

- LAMMPS finished: no ERROR (``fix cdsph/integrate`` stops a diverging run: NaN or a particle
  faster than the sound speed; LAMMPS stops on lost atoms);
- the kinetic energy stayed bounded: max KE over the thermo output <= ``ke_bound`` (a physical
  ceiling the scene supplies: the potential energy the dam-break column can release, or the plate's
  initial kinetic energy -- an undamped elastic body cannot gain energy);
- no tensile clumping (in scenes at rest or in smooth motion, ``clump=True``): the fraction of particles whose nearest neighbour is closer than
  ``CLUMP_RATIO`` dx is at most ``CLUMP_FRACTION``. On the initial lattice every nearest-neighbour
  distance is dx; compression in these scenes shortens it by a few percent (the Tait EOS at Mach
  0.1 allows 1% density change); pairing from the tensile instability pulls particles to a fraction
  of dx. In a breaking wave the particles disorder whatever the method (dam break at t = 0.6 s,
  bench/stability_map.py: ours 27-30% of particles closer than 0.5 dx, stock 71-90%), so there
  the statistic is reported but not judged (``clump=False``).

``bench/stability_map.py`` drives this for the water (dam break, ours and stock) and the rock
(oscillating plate, artificial stress on and off).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import io, launch

CLUMP_RATIO = 0.5
CLUMP_FRACTION = 0.01


@dataclass
class Outcome:
    label: str
    vars: dict
    stable: bool
    reason: str                 # '' when stable, else what failed
    warned: bool                # the style printed its Courant WARNING
    ke_max: float
    ke_bound: float
    nn_p01: float               # 1st percentile of nearest-neighbour distance / dx (final state)
    clump_fraction: float       # fraction with nearest neighbour < CLUMP_RATIO dx
    wall: float
    t_reached: float            # simulated time at the last thermo line


def nearest_neighbour(points: np.ndarray, dx: float) -> tuple[float, float]:
    """(1st percentile of nearest-neighbour distance / dx, fraction closer than CLUMP_RATIO dx)."""
    from scipy.spatial import cKDTree

    if len(points) < 2:
        return float("nan"), float("nan")
    d, _ = cKDTree(points).query(points, k=2)
    nn = d[:, 1] / dx
    return float(np.percentile(nn, 1)), float(np.mean(nn < CLUMP_RATIO))


def run(deck: str | Path, folder: str | Path, vars_: dict, dx: float, workdir: str | Path,
        label: str, ke_bound, group_types: list[int], dim: int = 2,
        warning: str = "exceeds the Courant limit", lmp: str | None = None,
        timeout: float | None = None, clump: bool = True) -> Outcome:
    """Run ``deck`` (from ``folder``, so that its includes resolve) through a driver that adds a
    final dump, and classify the run (``clump=False``: report the nearest-neighbour statistic but
    do not judge by it, for scenes whose flow disorders the particles, such as a breaking wave).
    ``group_types``: atom types whose nearest-neighbour
    distances count (the moving material, not fixed walls). ``ke_bound``: a number, or a function
    of the kinetic-energy series (thermo output, first entry at step 0) that returns the bound."""
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    tag = re.sub(r"[^A-Za-z0-9.]+", "_", label).strip("_")
    out = workdir / tag
    driver = workdir / f"{tag}.driver.in"
    driver.write_text(f"include {Path(folder).resolve() / deck}\n"
                      f"write_dump all custom {out}.stab.dump id type x y z "
                      f"modify format float %.10g\n")
    log = workdir / f"{tag}.log"
    run = launch.run(driver, folder, {**vars_, "dx": dx, "out": out}, log, timeout=timeout,
                     lmp=lmp)
    warned = warning in run.logtext
    reason = ""
    if not run.ok:
        reason = run.message if run.errors else (f"exit {run.returncode}: "
                                                 f"{run.output.strip()[-200:]}")
    ke_max, t_reached = float("nan"), float("nan")
    if log.exists():
        try:    # an empty log (LAMMPS stopped before writing) is a CdsphInputError, a ValueError
            lg = io.read_log(log)
            ke = lg.thermo("KinEng")
            tt = lg.thermo("Time")
            ke_max = float(np.nanmax(ke)) if len(ke) else float("nan")
            if callable(ke_bound):
                ke_bound = float(ke_bound(ke))
            t_reached = float(tt[-1]) if len(tt) else float("nan")
            if len(ke) and not np.all(np.isfinite(ke)) and not reason:
                reason = "kinetic energy not finite"
        except (KeyError, ValueError):
            pass
    if callable(ke_bound):                  # no thermo output to take it from
        ke_bound = float("nan")
    if not reason and math.isfinite(ke_max) and ke_max > ke_bound:
        reason = f"kinetic energy {ke_max:.4g} above its bound {ke_bound:.4g}"
    p01, frac = float("nan"), float("nan")
    dump = Path(f"{out}.stab.dump")
    if dump.exists():
        fr = io.read_dump(dump)[-1]
        m = np.isin(fr["type"].astype(int), group_types)
        pts = np.column_stack([fr["x"][m], fr["y"][m]] + ([fr["z"][m]] if dim == 3 else []))
        p01, frac = nearest_neighbour(pts, dx)
        if clump and not reason and frac > CLUMP_FRACTION:
            reason = (f"tensile clumping: {100 * frac:.1f}% of particles have a neighbour closer "
                      f"than {CLUMP_RATIO} dx")
    elif not reason:
        reason = "no final state written"
    return Outcome(label, {k: str(v) for k, v in vars_.items()}, not reason, reason, warned,
                   ke_max, ke_bound, p01, frac, run.wall, t_reached)
