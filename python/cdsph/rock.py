"""Rock benchmarks: stress-strain curves of the UCS decks and the oscillating plate's period
against thin-plate theory (the calibration against target values: cdsph.calibration)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import io, physics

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
        raise io.CdsphInputError(f"only {int(w.sum())} points between {lo} and {hi} of the peak: "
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


def artificial_stress_lattice_fraction(hfac: float = 1.2, n: float = 4.0) -> float:
    """phi = sum_b f^n x dW/dx / sum_b x dW/dx over a square lattice of spacing dx, f =
    W(r)/W(dx), cubic kernel, h = hfac dx: the share of a stress gradient that Monaghan's
    artificial stress R (f^n form) feeds back as the extra stress phi R rho^2 on a regular lattice.
    0.504 at h = 1.2 dx."""
    i, j = np.meshgrid(np.arange(-4, 5), np.arange(-4, 5), indexing="ij")
    r = np.hypot(i, j)
    near = r > 0
    x, r = i[near], r[near]
    w, dw = physics.kernel_shape("cubic", r / hfac)
    w0 = physics.kernel_shape("cubic", 1.0 / hfac)[0]
    xg = x * dw * x / r                        # x dW/dx, without the kernel's constant factor
    return float(np.sum((w / w0) ** n * xg) / np.sum(xg))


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
        raise io.CdsphInputError(f"{len(cross)} zero crossings: run longer than one period")
    halves = len(cross) - 1
    period = 2 * (cross[-1] - cross[0]) / halves
    swings = [np.abs(d[(t >= a) & (t <= b)]).max() for a, b in zip(cross[:-1], cross[1:])]
    return Oscillation(period=period, amplitude=float(np.abs(d).max()), nperiods=halves / 2,
                       decay=float(swings[-1] / swings[0]) if swings else 1.0)


# ------------------------------------------------------------------------------ progressive failure
# Definitions fixed by issue 15 before the runs (docs/validation_rock.md, "Progressive failure"):
#   cracked      particles with damage begun (cracks_tensile + cracks_shear, each particle once)
#   first peak   the largest stress before the stress first falls below 70% of its running maximum
#   onset        the first output row with at least 0.5% of the sample cracked
#   modulus      least-squares slope over 20-50% of the first peak, on the rising branch
#   energy       fracture energy dissipated (column fracture_energy) at 1.5 x the peak strain
FIRST_PEAK_DROP = 0.7
ONSET_FRACTION = 0.005
PROGRESSIVE_WINDOW = (0.2, 0.5)


@dataclass
class Progressive:
    peak: float                 # first-peak stress (Pa, > 0 in the loading direction)
    strain_at_peak: float
    modulus: float              # apparent modulus over PROGRESSIVE_WINDOW of the first peak (Pa)
    onset_ratio: float          # stress at onset / first peak (nan: no onset before the table ends)
    onset_before_peak: bool
    cracked_at_peak: float      # fraction of the sample
    cracked_at_1p2: float       # fraction at 1.2 x the peak strain (nan: table too short)
    energy_at_1p5: float        # fracture energy at 1.5 x the peak strain (J; nan: too short)
    reaches_1p5: bool


def first_peak_index(stress) -> int:
    """Index of the first peak: the largest stress before the stress first falls below
    FIRST_PEAK_DROP of its running maximum (the whole table if it never does)."""
    s = np.asarray(stress, float)
    rm = np.maximum.accumulate(s)
    below = np.nonzero((rm > 0) & (s < FIRST_PEAK_DROP * rm))[0]
    end = int(below[0]) if len(below) else len(s)
    return int(np.argmax(s[:end]))


def progressive(tab: io.Table, n_sample: int, sign: float = 1.0) -> Progressive:
    """Issue 15's measures of one UCS-type table (sign -1 for a tension test, whose stress is
    negative in the table's compression-positive convention)."""
    e = sign * np.asarray(tab["strain"], float)
    s = sign * np.asarray(tab["stress"], float)
    n = (np.asarray(tab["cracks_tensile"], float) + np.asarray(tab["cracks_shear"], float)) / n_sample
    k = first_peak_index(s)
    peak, ep = float(s[k]), float(e[k])
    lo, hi = PROGRESSIVE_WINDOW
    w = np.zeros(len(s), bool)
    w[: k + 1] = (s[: k + 1] >= lo * peak) & (s[: k + 1] <= hi * peak)
    modulus = float(np.polyfit(e[w], s[w], 1)[0]) if w.sum() >= 3 else float("nan")
    on = np.nonzero(n >= ONSET_FRACTION)[0]
    onset = float(s[on[0]] / peak) if len(on) else float("nan")

    def at(strain_factor, col):
        j = np.nonzero(e >= strain_factor * ep)[0]
        return float(col[j[0]]) if len(j) else float("nan")

    energy = (np.asarray(tab["fracture_energy"], float) if "fracture_energy" in tab.names
              else np.zeros(len(s)))
    return Progressive(peak=peak, strain_at_peak=ep, modulus=modulus, onset_ratio=onset,
                       onset_before_peak=bool(len(on) and on[0] <= k),
                       cracked_at_peak=float(n[k]), cracked_at_1p2=at(1.2, n),
                       energy_at_1p5=at(1.5, energy), reaches_1p5=bool(e[-1] >= 1.5 * ep))
