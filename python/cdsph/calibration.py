"""Calibration of a UCS deck: the Young's modulus and strength factor with which the intact sample
gives target values of its apparent modulus and UCS (``cdsph calibrate``)."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import launch, physics, rock


@dataclass
class Calibration:
    """The calibrated parameters, what the deck gave with them, the targets, and every run."""

    E: float
    c: float
    sigt: float
    phi: float
    modulus: float
    ucs: float
    target_modulus: float
    target_ucs: float
    iterations: int
    converged: bool
    history: list = field(default_factory=list)

    @property
    def modulus_error(self) -> float:
        return self.modulus / self.target_modulus - 1

    @property
    def ucs_error(self) -> float:
        return self.ucs / self.target_ucs - 1


def calibrate(deck, target_modulus: float, target_ucs: float, workdir, E0: float = 6.0e9,
              c0: float = 50.0e6, sigt0: float = 23.0e6, phi: float = 45.0, tol: float = 0.01,
              max_iter: int = 8, extra: dict | None = None, np_: int = 1, log=print,
              metric: str = "max", progress: bool = False) -> Calibration:
    """Find Young's modulus E and a strength factor s (c = s c0, sigma_t = s sigt0, phi kept) with
    which ``deck`` gives the target apparent modulus and UCS.

    The elastic response is linear in E, so E is rescaled by target/measured each iteration. With
    the elastic response fixed and the failure criterion homogeneous of degree one in (c, sigma_t),
    the peak stress would be proportional to s if the loading were quasi-static; the platens' rate
    makes it only nearly so (see the update below). The load duration follows the expected peak
    strain.

    ``metric`` "max": the modulus over 20-60% of the largest stress and that stress, the table
    written every 1e-6 s (the brittle decks' calibration); "first-peak": issue 15's fixed
    measures (cdsph.rock.progressive: the first peak, the modulus over 20-50% of it) as the deck's
    default output samples them. ``progress``: a tqdm bar over the runs (at most ``max_iter``)
    with the time left if all were needed, on a terminal; ``log`` then writes through it."""
    with launch.progress_bar(max_iter, f"calibrate {Path(deck).name}", "run", progress,
                             "at most") as bar:
        return _calibrate(deck, target_modulus, target_ucs, workdir, E0, c0, sigt0, phi, tol,
                          max_iter, extra, np_, bar.write if progress else log, metric, bar)


def _calibrate(deck, target_modulus, target_ucs, workdir, E0, c0, sigt0, phi, tol, max_iter,
               extra, np_, log, metric, bar) -> Calibration:
    """The iterations of ``calibrate``; ``bar``: its progress bar, one step per run."""
    extra = dict(extra or {})
    if metric not in ("max", "first-peak"):
        raise ValueError(f"metric {metric!r}: expected 'max' or 'first-peak'")
    if metric == "max":
        extra.setdefault("dt_out", 1.0e-6)    # peak resolved to about 0.1% of its value
    E, s = E0, target_ucs / physics.mohr_coulomb_ucs(c0, phi)
    hist = []
    lo = hi = None    # strength factors known to give a UCS below / above the target
    v_load = float(extra.get("v_load", 0.5))
    H = 0.1524
    for it in range(1, max_iter + 1):
        # load to 1.6 times the expected elastic peak strain (the peak and the drop after it,
        # bounded cost); the first-peak metric, 3 times: a progressively failing sample goes on
        # rising past its elastic estimate (hydrofrac_intact.in in mode softening peaks at 1.4x
        # it), and a table cut before the drop gives its last stress as the peak
        t_end = (1.6 if metric == "max" else 3.0) * target_ucs / target_modulus * H / v_load
        vars = {**extra, "E": E, "c": s * c0, "sigt": s * sigt0, "phi": phi, "t_end": t_end}
        tab = launch.run_deck(deck, Path(workdir) / f"iter{it}", vars, np_)
        if metric == "max":
            r = rock.stress_strain(tab)
        else:
            p = rock.progressive(tab, 1)
            if not p.reaches_1p5:
                raise RuntimeError(f"calibrate {it}: the run ends before 1.5x the peak strain "
                                   f"({p.strain_at_peak:.4g}): its first peak is not measured")
            r = rock.StressStrain(ucs=p.peak, strain_at_peak=p.strain_at_peak, modulus=p.modulus,
                                  window=rock.PROGRESSIVE_WINDOW)
        hist.append({"iteration": it, "E": E, "s": s, "c": s * c0, "sigt": s * sigt0,
                     "modulus": r.modulus, "ucs": r.ucs})
        log(f"calibrate {it}: E = {E:.5g} Pa, c = {s * c0:.5g} Pa, sigma_t = {s * sigt0:.5g} Pa -> "
            f"modulus {r.modulus:.5g} Pa ({100 * (r.modulus / target_modulus - 1):+.2f}%), "
            f"UCS {r.ucs:.5g} Pa ({100 * (r.ucs / target_ucs - 1):+.2f}%)")
        bar.update()
        if abs(r.modulus / target_modulus - 1) < tol and abs(r.ucs / target_ucs - 1) < tol:
            return Calibration(E, s * c0, s * sigt0, phi, r.modulus, r.ucs, target_modulus,
                               target_ucs, it, True, hist)
        # E: the response is linear elastic, rescale by target/measured. s: UCS ~ s^b with b
        # fitted (log-log least squares) to the runs so far, clamped to [0.5, 2], b = 1 to start,
        # kept inside the bracket [s_lo, s_hi] of runs below and above the target UCS (bisection
        # when the step leaves its middle 80%). The UCS of a dynamically loaded brittle sample
        # jumps where the crack cascade moves from one stress-wave crest to the next; bisection
        # then closes in on the jump and the result says how close it got.
        E = E * target_modulus / r.modulus
        if r.ucs < target_ucs:
            lo = s if lo is None else max(lo, s)
        else:
            hi = s if hi is None else min(hi, s)
        b = 1.0
        ls = np.log([h["s"] for h in hist])
        if np.ptp(ls) > 1e-3:
            b = float(np.polyfit(ls, np.log([h["ucs"] for h in hist]), 1)[0])
            b = min(max(b, 0.5), 2.0)
        s_new = s * (target_ucs / r.ucs) ** (1.0 / b)
        if lo is not None and hi is not None:
            if hi / lo - 1 < 1e-4:
                break
            if not (lo + 0.1 * (hi - lo) < s_new < hi - 0.1 * (hi - lo)):
                s_new = 0.5 * (lo + hi)
        s = s_new
    best = min(hist, key=lambda h: abs(h["ucs"] / target_ucs - 1) + abs(h["modulus"] / target_modulus - 1))
    return Calibration(best["E"], best["c"], best["sigt"], phi, best["modulus"], best["ucs"],
                       target_modulus, target_ucs, len(hist), False, hist)


def write_calibration(cal: Calibration, path: str | Path) -> Path:
    d = asdict(cal)
    d["modulus_error"] = cal.modulus_error
    d["ucs_error"] = cal.ucs_error
    Path(path).write_text(json.dumps(d, indent=2) + "\n")
    return Path(path)
