"""Rock benchmarks: stress-strain curves of the UCS decks, the oscillating plate's period, and the
calibration of the intact sample's stiffness and strength against target values."""

from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import io

# Apparent-modulus fit window: stress between these fractions of the peak, on the rising branch
# before the peak. The lower bound skips the start-up transient of the platens (the first stress
# waves crossing the sample), the upper one the softening from the first cracks.
MODULUS_WINDOW = (0.2, 0.6)


@dataclass
class StressStrain:
    """Summary of one ``time strain stress cracks_tensile cracks_shear`` table."""

    ucs: float                 # peak axial stress (Pa)
    strain_at_peak: float
    modulus: float             # apparent modulus: least-squares slope over MODULUS_WINDOW (Pa)
    window: tuple = MODULUS_WINDOW
    npoints: int = 0           # points in the fit window
    cracks_tensile: int = 0    # at the end of the table
    cracks_shear: int = 0
    cracks_at_peak: tuple = (0, 0)
    post_peak_drop: float = 0.0   # 1 - (last stress / peak): > 0 once the sample has failed


def stress_strain(tab: io.Table, window=MODULUS_WINDOW) -> StressStrain:
    """Apparent modulus (slope of stress against strain over ``window`` of the peak stress, before
    the peak), UCS (peak stress) and crack counts of a UCS deck's table."""
    e, s = np.asarray(tab["strain"]), np.asarray(tab["stress"])
    k = int(np.argmax(s))
    peak = float(s[k])
    lo, hi = window
    w = np.zeros(len(s), bool)
    w[: k + 1] = (s[: k + 1] >= lo * peak) & (s[: k + 1] <= hi * peak)
    if w.sum() < 3:
        raise ValueError(f"only {int(w.sum())} points between {lo} and {hi} of the peak: "
                         "write the table more often or load longer")
    slope = float(np.polyfit(e[w], s[w], 1)[0])
    nt, ns = tab["cracks_tensile"], tab["cracks_shear"]
    return StressStrain(ucs=peak, strain_at_peak=float(e[k]), modulus=slope, window=tuple(window),
                        npoints=int(w.sum()), cracks_tensile=int(nt[-1]), cracks_shear=int(ns[-1]),
                        cracks_at_peak=(int(nt[k]), int(ns[k])),
                        post_peak_drop=float(1.0 - s[-1] / peak))


# ------------------------------------------------------------------------------ plate

def plate_theory(L=0.2, H=0.02, rho=1000.0, E=2.0e6, nu=0.3975, kL=1.875) -> float:
    """Thin-plate period of the first mode of a clamped plate (s): omega^2 = E H^2 k^4 /
    (12 rho (1 - nu^2)), k L = 1.875."""
    k = kL / L
    return 2 * math.pi / math.sqrt(E * H ** 2 * k ** 4 / (12 * rho * (1 - nu ** 2)))


def _cubic_shape(q: float) -> tuple[float, float]:
    """Cubic B-spline shape w(q) and w'(q) (src/cdsph_kernel.h, without normalisation)."""
    if q < 1.0:
        return 1 - 1.5 * q * q + 0.75 * q ** 3, -3 * q + 2.25 * q * q
    if q < 2.0:
        return 0.25 * (2 - q) ** 3, -0.75 * (2 - q) ** 2
    return 0.0, 0.0


def artificial_stress_lattice_fraction(hfac: float = 1.2, n: float = 4.0) -> float:
    """phi = sum_b f^n x dW/dx / sum_b x dW/dx over a square lattice of spacing dx, f =
    W(r)/W(dx), cubic kernel, h = hfac dx: the share of a stress gradient that Monaghan's
    artificial stress R (f^n form) feeds back as the extra stress phi R rho^2 on a regular lattice.
    0.504 at h = 1.2 dx."""
    w0 = _cubic_shape(1.0 / hfac)[0]
    num = den = 0.0
    for i in range(-4, 5):
        for j in range(-4, 5):
            r = math.hypot(i, j)
            if r == 0.0:
                continue
            w, dw = _cubic_shape(r / hfac)
            g = dw * i / r
            den += i * g
            num += (w / w0) ** n * i * g
    return num / den


def bimodular_period_shift(tension_factor: float) -> float:
    """Relative period change of a beam whose tension side has tension_factor times the modulus of
    its compression side: the bending stiffness is 4 E_t E_c / (sqrt E_t + sqrt E_c)^2."""
    r = tension_factor
    return 1.0 / math.sqrt(4 * r / (math.sqrt(r) + 1) ** 2) - 1.0


@dataclass
class Oscillation:
    period: float      # mean of the full periods between zero crossings of the same direction (s)
    amplitude: float   # largest |tip displacement| (m)
    nperiods: float    # number of half periods the estimate rests on / 2
    decay: float       # ratio of the last half-swing amplitude to the first


def oscillation(time, y, y0: float | None = None) -> Oscillation:
    """Period of an oscillation from the zero crossings of y - y0 (linear interpolation between
    samples; y0 = y[0] by default, and then t[0] counts as a crossing): twice the time between the
    first and last crossing divided by the number of half periods between them."""
    t = np.asarray(time, float)
    d = np.asarray(y, float) - (y[0] if y0 is None else y0)
    cross = []
    for i in range(1, len(d)):
        if d[i - 1] == 0.0:
            continue
        if d[i - 1] * d[i] < 0 or d[i] == 0.0:
            cross.append(t[i - 1] + (t[i] - t[i - 1]) * d[i - 1] / (d[i - 1] - d[i]))
    # with y0 = y[0] the start is a crossing too (the plate starts undeformed, moving)
    cross = [c for c in cross if c > t[0]]
    if y0 is None:
        cross = [float(t[0])] + cross
    if len(cross) < 2:
        raise ValueError(f"{len(cross)} zero crossings: run longer than one period")
    halves = len(cross) - 1
    period = 2 * (cross[-1] - cross[0]) / halves
    swings = [np.abs(d[(t >= a) & (t <= b)]).max() for a, b in zip(cross[:-1], cross[1:])]
    return Oscillation(period=period, amplitude=float(np.abs(d).max()), nperiods=halves / 2,
                       decay=float(swings[-1] / swings[0]) if swings else 1.0)


# ------------------------------------------------------------------------------ calibration

ROOT = Path(__file__).resolve().parents[2]


def lmp_binary() -> str:
    """The LAMMPS binary: $CDSPH_LMP, else the repository's build/lmp, else lmp on the PATH."""
    env = os.environ.get("CDSPH_LMP")
    if env:
        return env
    cand = ROOT / "build" / "lmp"
    if cand.exists():
        return str(cand)
    found = shutil.which("lmp")
    if not found:
        raise FileNotFoundError("no LAMMPS binary: set CDSPH_LMP or build build/lmp")
    return found


def run_deck(deck: str | Path, workdir: str | Path, vars: dict, np_: int = 1) -> io.Table:
    """Run a UCS deck (in its own folder, so that its includes resolve) with ``-var`` overrides;
    return its table."""
    deck = Path(deck).resolve()
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    out = workdir / "run"
    cmd = [lmp_binary(), "-log", str(workdir / "log.lammps"), "-screen", "none", "-in", str(deck)]
    for k, v in {**vars, "out": out}.items():
        cmd += ["-var", k, str(v)]
    if np_ > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ)
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    p = subprocess.run(cmd, cwd=str(deck.parent), env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{p.stdout[-3000:]}")
    return io.read_dat(out.with_suffix(".dat"))


@dataclass
class Calibration:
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
              max_iter: int = 8, extra: dict | None = None, np_: int = 1, log=print) -> Calibration:
    """Find Young's modulus E and a strength factor s (c = s c0, sigma_t = s sigt0, phi kept) with
    which ``deck`` gives the target apparent modulus and UCS.

    The elastic response is linear in E, so E is rescaled by target/measured each iteration. With
    the elastic response fixed and the failure criterion homogeneous of degree one in (c, sigma_t),
    the peak stress would be proportional to s if the loading were quasi-static; the platens' rate
    makes it only nearly so (see the update below). The load duration follows the expected peak
    strain."""
    extra = dict(extra or {})
    extra.setdefault("dt_out", 1.0e-6)    # peak resolved to about 0.1% of its value
    E, s = E0, target_ucs / (2 * c0 * math.cos(math.radians(phi)) / (1 - math.sin(math.radians(phi))))
    hist = []
    lo = hi = None    # strength factors known to give a UCS below / above the target
    v_load = float(extra.get("v_load", 0.5))
    H = 0.1524
    for it in range(1, max_iter + 1):
        # load to 1.6 times the expected peak strain (the peak and the drop after it, bounded cost)
        t_end = 1.6 * target_ucs / target_modulus * H / v_load
        vars = {**extra, "E": E, "c": s * c0, "sigt": s * sigt0, "phi": phi, "t_end": t_end}
        tab = run_deck(deck, Path(workdir) / f"iter{it}", vars, np_)
        r = stress_strain(tab)
        hist.append({"iteration": it, "E": E, "s": s, "c": s * c0, "sigt": s * sigt0,
                     "modulus": r.modulus, "ucs": r.ucs})
        log(f"calibrate {it}: E = {E:.5g} Pa, c = {s * c0:.5g} Pa, sigma_t = {s * sigt0:.5g} Pa -> "
            f"modulus {r.modulus:.5g} Pa ({100 * (r.modulus / target_modulus - 1):+.2f}%), "
            f"UCS {r.ucs:.5g} Pa ({100 * (r.ucs / target_ucs - 1):+.2f}%)")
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
