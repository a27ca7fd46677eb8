"""The QYS karst tunnel (paper Sec. 4), analysis of its runs: monitors, stages I-IV and turning
points TP1/PP/TP2, risk ranking. The figures are cdsph.plots.qys_*, the Markdown report
cdsph.report.qys_report (``cdsph qys``), the sweep runner cdsph.sweep (``cdsph sweep``, also
``python -m cdsph.qys sweep``).

Stage and turning-point definitions (docs/qys.md; all thresholds are arguments):

- monitors are smoothed by a centred moving average over ``window`` seconds;
- the *monitor stress* is ``sigma_h`` for roof and bottom caves, ``sigma_v`` for sidewall caves:
  the stress along the water-resistant rock, tangential to both openings, which starts near the
  paper's "about 5 MPa" and rises to a peak before the rock breaks (the component across it is
  near zero at the free faces by equilibrium); the monitor stress is smoothed over
  ``stress_window`` (4 ms: the rock between cave and tunnel fails within about 10 ms at dx 1 m);
- PP: the time of the largest cave water speed;
- TP1: the pressure turning point, the time of the largest cave pressure before PP (the pressure
  rises while the cave is squeezed and turns when the water breaks out);
- TP2: the time of the smallest cave pressure after PP (after which it recovers);
- stage II (fracturing of the water-resistant rock) starts when the monitor stress has risen from
  its initial value by ``rise`` of its largest rise (to the peak), stage III (block sliding, local
  inrush) when, past the peak, it has fallen ``drop`` of the way to the lowest value after it (the
  rock between cave and tunnel has lost its load; a fall smaller than ``rise`` of the rise does
  not count); a stress that only falls (no rise) starts II when it has fallen ``rise`` and III
  when it has fallen ``drop`` of the way to its lowest value; and stage III also needs the
  measuring point to have moved ``d_slide`` (0.1 m: blocks slide; an order of magnitude above the
  elastic convergence of the openings, sigma a / E = 4 mm, and the 1-4 cm that cracking alone
  gives in the sweep), stage IV (collapse, overall inrush) when the pressure passes TP1 or the
  cave speed enters fast propagation (first exceeds ``v_fast``), whichever is first and not before
  stage III, if the speed does reach ``v_fast``; otherwise not at all (local inrush only);
  a stage that does not follow from the curves is reported as not reached (None).

Monitors (issue 17 item 5; docs/qys.md#the-rock-probe-issue-17-item-5): besides the monitor
stress (the tangential component) the report and figures show the component the paper names
(``paper_stress``: sigma_v for roof and bottom caves, sigma_h for sidewall caves) and, in the
tables that have them (``ROCK_COLUMNS``; older 8-column tables do not), the rock probe: the mean
over all rock particles of the probe disc, DPs with the stress their contacts carry, which does
not read 0 once the disc's IPs have cracked. The stage detection stays on the IP-only monitor
stress.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import io

SIDES = ("roof", "bottom", "left", "right")
DIPS = (0, 30, 45, 60, 90)
SCENARIOS = tuple(f"qys_{s}_{d}" for s in SIDES for d in DIPS)
STAGE_NAMES = ("I", "II", "III", "IV")

# The paper's findings (Sec. 4, paper-notes.md) that the report sets beside ours.
PAPER = {
    "roof": "45 and 60 deg collapse fully by 1.25 s (overall inrush); 0 and 90 deg only local "
            "inrush; peak stress 46 MPa (0), 41 (90), 36 (30), lower at 45/60; tensile cracks "
            "outnumber shear; 45 deg most cracks; 0 deg: TP1 2.75-2.82 MPa, PP 23.5 m/s, TP2 1.25 MPa",
    "bottom": "least stable for dips 60-90 deg; displacement grows with dip; 0 deg: PP 12.9 m/s",
    "left": "0 deg: shear slip, punching failure and local inrush near 1.35 s; 30-90 deg stable",
    "right": "as the left side (the paper treats the sidewall cave once)",
}
# Paper's risk order by dip, most dangerous first (where it states one).
PAPER_ORDER = {
    "roof": [[45, 60], [30], [0, 90]],
    "bottom": [[60, 90], [45], [30], [0]],
    "left": [[0], [30, 45, 60, 90]],
    "right": [[0], [30, 45, 60, 90]],
}


def parse(name: str) -> tuple[str, int]:
    """('bottom', 60) from 'qys_bottom_60' (or a path ending in it)."""
    stem = Path(str(name)).name
    for suf in (".dat", ".in"):
        stem = stem[:-len(suf)] if stem.endswith(suf) else stem
    parts = stem.split("_")
    if len(parts) < 2 or parts[-2] not in SIDES or not parts[-1].isdigit() or int(parts[-1]) not in DIPS:
        raise io.CdsphInputError(f"not a QYS scenario name: {name!r} (expected qys_<side>_<dip>)")
    return parts[-2], int(parts[-1])


_IDENTITY = re.compile(r"side (\w+), dip ([-+0-9.eE]+) deg")
COLUMNS = ("time", "sigma_v", "sigma_h", "disp", "cracks_tensile", "cracks_shear", "cave_p",
           "cave_v")
# the rock probe's columns after COLUMNS (qys_scene.inc since issue 17 item 5): the mean stress
# (compression positive) over the IPs and DPs of the probe disc, the DPs' from their contacts
# (compute cdsph/atom dp contact), and the numbers of IPs and DPs in the disc
ROCK_COLUMNS = ("sigma_v_rock", "sigma_h_rock", "n_ip", "n_dp")


def identify(dat: str | Path, tab: io.Table | None = None) -> tuple[str, int | float]:
    """(side, dip) of a QYS run: from the header line qys_scene.inc writes ("# <out>: side
    bottom, dip 60 deg, ..."), else from a file name qys_<side>_<dip>.dat. ``tab``: the run's
    table, if read already."""
    tab = io.read_dat(dat) if tab is None else tab
    for line in tab.header:
        m = _IDENTITY.search(line)
        if m and m.group(1) in SIDES:
            dip = float(m.group(2))
            return m.group(1), int(dip) if dip.is_integer() else dip
    try:
        return parse(dat)
    except io.CdsphInputError:
        raise io.CdsphInputError(
            f"{dat}: expected a QYS run (a header line 'side <roof|bottom|left|right>, dip <deg> "
            f"deg' as qys_scene.inc writes, or a file name qys_<side>_<dip>.dat), found neither"
        ) from None


def smooth(t: np.ndarray, y: np.ndarray, window: float) -> np.ndarray:
    """Centred moving average over ``window`` seconds (edges use the points available):
    scipy.ndimage.uniform_filter1d of the values over that of ones, zero outside (the window of n
    samples at i spans i - n//2 .. i + (n-1)//2, as np.convolve's 'same' did before; the running
    sum differs from the direct one by round-off, 2.5e-15 of the largest value)."""
    from scipy.ndimage import uniform_filter1d

    y = np.asarray(y, dtype=float)
    if len(t) < 3 or window <= 0:
        return y.copy()
    dt = float(np.median(np.diff(t)))
    n = min(max(1, int(round(window / dt))), len(y))
    if n <= 1:
        return y.copy()
    num = uniform_filter1d(y, n, mode="constant", cval=0.0)
    return num / uniform_filter1d(np.ones_like(y), n, mode="constant", cval=0.0)


@dataclass
class Stages:
    """Stage starts (s; None: not reached) and turning points of one run."""

    t_II: float | None
    t_III: float | None
    t_IV: float | None
    t_TP1: float | None
    p_TP1: float | None
    t_PP: float | None
    v_PP: float | None
    t_TP2: float | None
    p_TP2: float | None
    t_peak: float         # the largest monitor stress (compression positive): the peak
    s_peak: float
    stage: int            # the last stage reached (1-4)

    @property
    def overall(self) -> bool:
        """True when the inrush turned from local to overall (stage IV)."""
        return self.t_IV is not None


def detect(t, stress, cave_p, cave_v, window: float = 0.02, rise: float = 0.1, drop: float = 0.5,
           v_fast: float = 5.0, stress_window: float = 0.004, disp=None,
           d_slide: float = 0.1) -> Stages:
    """Stages I-IV and TP1/PP/TP2 from the monitor stress (compression positive), the cave's mean
    water pressure and its mean water speed, sampled at times ``t`` (see the module docstring);
    with ``disp`` (displacement at the measuring point), stage III also needs it to reach
    ``d_slide``."""
    t = np.asarray(t, dtype=float)
    if len(t) < 5:
        raise io.CdsphInputError(f"need at least 5 samples to detect stages, found {len(t)}")
    s = smooth(t, stress, stress_window)
    p = smooth(t, cave_p, window)
    v = smooth(t, cave_v, window)
    s0 = s[0]
    k_peak = int(np.argmax(s))
    t_II = t_III = t_IV = None
    t_peak, s_peak = float(t[k_peak]), float(s[k_peak])
    amp = s_peak - s0                          # the elastic rise
    s_low = float(np.min(s[k_peak:]))          # the bottom of the drop after the peak
    tiny = 1e-3 * max(abs(s0), 1.0)
    if amp > tiny:
        t_II = float(t[int(np.argmax(s - s0 >= rise * amp))])
        if s_peak - s_low > rise * amp:
            after = np.nonzero(s[k_peak:] <= s_peak - drop * (s_peak - s_low))[0]
            t_III = float(t[k_peak + after[0]])
    elif s0 - s_low > tiny:
        # no rise: the rock unloads from the start (a floor that heaves); II when the fall has
        # begun (rise of it), III when it is drop of the way down
        t_II = float(t[int(np.argmax(s <= s0 - rise * (s0 - s_low)))])
        t_III = float(t[int(np.argmax(s <= s0 - drop * (s0 - s_low)))])
    if t_III is not None and disp is not None:
        moved = np.nonzero(np.asarray(disp, dtype=float) >= d_slide)[0]
        t_III = max(t_III, float(t[moved[0]])) if len(moved) else None
    k_pp = int(np.argmax(v))
    t_PP, v_PP = float(t[k_pp]), float(v[k_pp])
    k_tp1 = int(np.argmax(p[:k_pp + 1]))
    t_TP1, p_TP1 = float(t[k_tp1]), float(p[k_tp1])
    k_tp2 = k_pp + int(np.argmin(p[k_pp:]))
    t_TP2, p_TP2 = float(t[k_tp2]), float(p[k_tp2])
    # a turning point needs the curve to turn: TP1 is not the first sample, TP2 not the last
    if k_tp1 == 0:
        t_TP1 = p_TP1 = None
    if k_tp2 == len(t) - 1 or k_tp2 == k_pp:
        t_TP2 = p_TP2 = None
    if t_III is not None and v_PP >= v_fast:
        t_fast = float(t[int(np.argmax(v >= v_fast))])
        cand = min(t_TP1, t_fast) if t_TP1 is not None else t_fast
        t_IV = max(cand, t_III)
    stage = 1 + (t_II is not None) + (t_III is not None) + (t_IV is not None)
    return Stages(t_II, t_III, t_IV, t_TP1, p_TP1, t_PP, v_PP, t_TP2, p_TP2, t_peak, s_peak, stage)


@dataclass
class Result:
    name: str
    side: str
    dip: int | float
    stages: Stages
    disp_max: float
    cracks_tensile: int
    cracks_shear: int
    t_end: float
    # the other monitors (None where the table lacks them): the peak of the component the paper
    # names (smoothed as the monitor stress), the peak of the rock probe's monitor component, the
    # first time the probe disc holds no IP and the rock probe's mean monitor stress from then on
    s_peak_paper: float | None = None
    s_peak_rock: float | None = None
    t_no_ip: float | None = None
    s_rock_no_ip: float | None = None

    @property
    def risk(self) -> tuple:
        """Sort key, most dangerous first: stage reached, earlier overall inrush, then larger
        displacement at the measuring point, faster cave water (PP), more cracks. (Not the time
        of stage III: at dx 1 m the excavation breaks the rock within milliseconds in every
        scenario, and those milliseconds say nothing about the risk.)"""
        st = self.stages
        return (-st.stage, st.t_IV if st.t_IV is not None else np.inf, -self.disp_max,
                -st.v_PP, -(self.cracks_tensile + self.cracks_shear))


def probe(tab: io.Table) -> tuple[float, float, float]:
    """Measuring point (x, y) and radius of a run, from the header line the deck writes
    ("... probe x y r radius")."""
    for line in tab.header:
        m = re.search(r"probe ([-+0-9.eE]+) ([-+0-9.eE]+) r ([-+0-9.eE]+)", line)
        if m:
            return float(m.group(1)), float(m.group(2)), float(m.group(3))
    raise io.MissingError(f"{tab.path or 'table'}: expected 'probe x y r R' in the header, "
                          "found none")


def monitor_name(side: str) -> str:
    """The column of the monitor stress: sigma_h for roof and bottom caves, sigma_v for sidewall
    caves."""
    return "sigma_h" if side in ("roof", "bottom") else "sigma_v"


def paper_name(side: str) -> str:
    """The column of the component the paper names (paper-notes.md "Monitors"): vertical stress
    for roof and bottom caves, horizontal for sidewall caves (across the water-resistant rock)."""
    return "sigma_v" if side in ("roof", "bottom") else "sigma_h"


def monitor_stress(tab: io.Table, side: str) -> np.ndarray:
    """The stress along the water-resistant rock, tangential to both openings: sigma_h for roof and
    bottom caves, sigma_v for sidewall caves (docs/qys.md: why not the component across it)."""
    return tab[monitor_name(side)]


def paper_stress(tab: io.Table, side: str) -> np.ndarray:
    """The component the paper names (``paper_name``), IP-only as the monitor stress."""
    return tab[paper_name(side)]


def has_rock_probe(tab: io.Table) -> bool:
    """True when the table has the rock probe's columns (ROCK_COLUMNS); 8-column tables from
    before issue 17 item 5 do not."""
    return all(c in tab for c in ROCK_COLUMNS)


def rock_stress(tab: io.Table, name: str) -> np.ndarray | None:
    """The rock probe's column of component ``name`` (sigma_v or sigma_h): the mean over the IPs
    and DPs of the probe disc; None for a table without it."""
    return tab[f"{name}_rock"] if has_rock_probe(tab) else None


def analyse(dat: str | Path, **kw) -> Result:
    """Stages and summary numbers of one QYS run's ``.dat`` (identified by its header:
    ``identify``)."""
    tab = io.read_dat(dat)
    side, dip = identify(dat, tab)
    tab.require(COLUMNS, "a QYS run's table")
    t = tab["time"]
    st = detect(t, monitor_stress(tab, side), tab["cave_p"], tab["cave_v"],
                disp=tab["disp"], **kw)
    sw = kw.get("stress_window", 0.004)
    others = {"s_peak_paper": float(np.max(smooth(t, paper_stress(tab, side), sw)))}
    rock = rock_stress(tab, monitor_name(side))
    if rock is not None:
        others["s_peak_rock"] = float(np.max(smooth(t, rock, sw)))
        gone = np.nonzero(tab["n_ip"] == 0)[0]
        if len(gone):
            others["t_no_ip"] = float(t[gone[0]])
            others["s_rock_no_ip"] = float(np.mean(rock[gone[0]:]))
    return Result(Path(dat).stem, side, dip, st, float(np.max(tab["disp"])),
                  int(tab["cracks_tensile"][-1]), int(tab["cracks_shear"][-1]),
                  float(t[-1]), **others)


def rank(results: list[Result]) -> list[Result]:
    return sorted(results, key=lambda r: r.risk)


# How near its thresholds a stage lies (docs/speed_accuracy.md, "How near its thresholds each
# stage lies"): a criterion is marginal when its ratio to its threshold lies within this factor
# of 1 (the convergence protocol's 20% tolerance on the collapsed area, as a ratio: 1 / 0.8).
MARGIN_BAND = 1.25


def margins(r: Result, d_slide: float = 0.1, v_fast: float = 5.0) -> dict[str, float]:
    """The ratios of a run's deciding quantities to detect()'s thresholds: ``slide`` =
    disp_max / d_slide (stage III), ``speed`` = v_PP / v_fast (stage IV)."""
    return {"slide": r.disp_max / d_slide, "speed": (r.stages.v_PP or 0.0) / v_fast}


def _marginal(ratio: float, band: float) -> bool:
    return 1.0 / band <= ratio <= band


# the criteria that decide a stage kept by both runs: II (not III: the slide), III (the slide
# passed, the speed not), IV (the speed)
_DECIDING = {1: (), 2: ("slide",), 3: ("slide", "speed"), 4: ("speed",)}


def stage_change(a: Result, b: Result, band: float = MARGIN_BAND, **thresholds) -> str:
    """What separates the stages of two runs of one scenario: 'kept', 'kept, marginal' (the
    deciding criterion within ``band`` of its threshold in either run), 'slide-threshold flip'
    (II against III, disp_max marginal in both), 'speed-threshold flip' (III against IV, v_PP
    marginal in both) or 'change of outcome' (any other change). ``thresholds``: d_slide,
    v_fast as in detect(). A diagnostic: the stage itself is detect()'s."""
    ma, mb = margins(a, **thresholds), margins(b, **thresholds)
    sa, sb = a.stages.stage, b.stages.stage
    if sa == sb:
        near = any(_marginal(m[c], band) for c in _DECIDING[sa] for m in (ma, mb))
        return "kept, marginal" if near else "kept"
    crit = {(2, 3): "slide", (3, 4): "speed"}.get((min(sa, sb), max(sa, sb)))
    if crit and _marginal(ma[crit], band) and _marginal(mb[crit], band):
        return f"{crit}-threshold flip"
    return "change of outcome"


def order_agreement(results: list[Result], side: str) -> float | None:
    """Fraction of the pairs of dips that the paper orders (PAPER_ORDER) which our risk ranking
    orders the same way (1: same order; None: fewer than two dips of that side)."""
    ours = [r for r in rank(results) if r.side == side]
    if len(ours) < 2:
        return None
    pos = {r.dip: i for i, r in enumerate(ours)}
    groups = PAPER_ORDER[side]
    good = tot = 0
    for gi, g in enumerate(groups):
        for h in groups[gi + 1:]:
            for a in g:
                for b in h:
                    if a in pos and b in pos:
                        tot += 1
                        good += pos[a] < pos[b]
    return good / tot if tot else None


if __name__ == "__main__":    # ``python -m cdsph.qys sweep ...``: the cdsph command, old name
    from .cli import main

    sys.exit(main(prog="python -m cdsph.qys"))
