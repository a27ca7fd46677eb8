"""The QYS karst tunnel (paper Sec. 4): monitors, stages I-IV and turning points TP1/PP/TP2,
risk ranking, per-scenario figures, a Markdown report, and a sweep runner that runs any subset of
the 20 scenarios under one ``mpirun`` (mpi4py communicator split, one LAMMPS instance per group).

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
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from . import io

SIDES = ("roof", "bottom", "left", "right")
DIPS = (0, 30, 45, 60, 90)
SCENARIOS = tuple(f"qys_{s}_{d}" for s in SIDES for d in DIPS)
DECKS = Path(__file__).resolve().parents[2] / "lammps-inputs" / "qys"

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
        raise ValueError(f"not a QYS scenario name: {name!r} (expected qys_<side>_<dip>)")
    return parts[-2], int(parts[-1])


def smooth(t: np.ndarray, y: np.ndarray, window: float) -> np.ndarray:
    """Centred moving average over ``window`` seconds (edges use the points available)."""
    y = np.asarray(y, dtype=float)
    if len(t) < 3 or window <= 0:
        return y.copy()
    dt = float(np.median(np.diff(t)))
    n = min(max(1, int(round(window / dt))), len(y))   # np.convolve 'same' needs n <= len
    if n <= 1:
        return y.copy()
    k = np.ones(n)
    num = np.convolve(y, k, mode="same")
    den = np.convolve(np.ones_like(y), k, mode="same")
    return num / den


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
        raise ValueError("need at least 5 samples to detect stages")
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
    dip: int
    stages: Stages
    disp_max: float
    cracks_tensile: int
    cracks_shear: int
    t_end: float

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
    raise KeyError("no 'probe x y r R' in the header of the table")


def monitor_stress(tab: io.Table, side: str) -> np.ndarray:
    """The stress along the water-resistant rock, tangential to both openings: sigma_h for roof and
    bottom caves, sigma_v for sidewall caves (docs/qys.md: why not the component across it)."""
    return tab["sigma_h"] if side in ("roof", "bottom") else tab["sigma_v"]


def analyse(dat: str | Path, **kw) -> Result:
    """Stages and summary numbers of one ``qys_<side>_<dip>.dat``."""
    side, dip = parse(dat)
    tab = io.read_dat(dat)
    st = detect(tab["time"], monitor_stress(tab, side), tab["cave_p"], tab["cave_v"],
                disp=tab["disp"], **kw)
    return Result(Path(dat).stem, side, dip, st, float(np.max(tab["disp"])),
                  int(tab["cracks_tensile"][-1]), int(tab["cracks_shear"][-1]),
                  float(tab["time"][-1]))


def rank(results: list[Result]) -> list[Result]:
    return sorted(results, key=lambda r: r.risk)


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


# ------------------------------------------------------------------------------------ figures

def plot_scenario(dat: str | Path, out: str | Path, dump: str | Path | None = None,
                  times=(0.25, 0.5, 1.0, 2.0)) -> Path:
    """Figure like the paper's Figs. 8-16 for one scenario: monitor stress and displacement, crack
    counts, cave pressure and speed with TP1/PP/TP2 and the stages, and particle snapshots."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plots import _save, particle_colours

    side, dip = parse(dat)
    tab = io.read_dat(dat)
    st = detect(tab["time"], monitor_stress(tab, side), tab["cave_p"], tab["cave_v"],
                disp=tab["disp"])
    t = tab["time"]
    frames = []
    if dump is not None and Path(dump).exists():
        allf = io.read_dump(dump)
        dt = tab.header_value("dt")
        for tt in times:
            best = min(allf, key=lambda f: abs(f.step * dt - tt))
            if abs(best.step * dt - tt) < 0.05:
                frames.append((best.step * dt, best))
    frames = frames[:6]
    ncol = max(3, len(frames))
    fig = plt.figure(figsize=(max(3.2 * ncol, 12.0), 6.6 if frames else 3.3))
    gs = fig.add_gridspec(2 if frames else 1, 12, wspace=0.6)
    ax1 = fig.add_subplot(gs[0, 0:3])
    name = "sigma_h" if side in ("roof", "bottom") else "sigma_v"
    ax1.plot(t, monitor_stress(tab, side) / 1e6, "k-", lw=1, label=name)
    ax1.set_xlabel("time (s)")
    ax1.set_ylabel(f"{name} (MPa)")
    ax1b = ax1.twinx()
    ax1b.plot(t, tab["disp"], "g-", lw=1)
    ax1b.set_ylabel("displacement (m)", color="g")
    ax2 = fig.add_subplot(gs[0, 4:7])
    ax2.plot(t, tab["cracks_tensile"], color="#ff8c00", label="tensile")
    ax2.plot(t, tab["cracks_shear"], color="#d62728", label="shear")
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("cracked particles")
    ax2.legend(fontsize=7)
    ax3 = fig.add_subplot(gs[0, 8:11])
    ax3.plot(t, tab["cave_p"] / 1e6, "b-", lw=1)
    ax3.set_xlabel("time (s)")
    ax3.set_ylabel("cave pressure (MPa)", color="b")
    ax3b = ax3.twinx()
    ax3b.plot(t, tab["cave_v"], "r-", lw=1)
    ax3b.set_ylabel("cave water speed (m/s)", color="r")
    for lab, tt, val, ax in (("TP1", st.t_TP1, st.p_TP1, ax3), ("TP2", st.t_TP2, st.p_TP2, ax3)):
        if tt is not None:
            ax.plot([tt], [val / 1e6], "bo")
            ax.annotate(lab, (tt, val / 1e6), fontsize=7)
    if st.t_PP is not None:
        ax3b.plot([st.t_PP], [st.v_PP], "ro")
        ax3b.annotate("PP", (st.t_PP, st.v_PP), fontsize=7)
    bounds = [0.0, st.t_II, st.t_III, st.t_IV]
    shades = ["#ffffff", "#f0f0f0", "#e0e0ff", "#ffe0e0"]
    for ax in (ax1, ax2, ax3):
        for k in range(4):
            if bounds[k] is None:
                continue
            nxt = [b for b in bounds[k + 1:] if b is not None]
            ax.axvspan(bounds[k], nxt[0] if nxt else t[-1], color=shades[k], zorder=0)
            ax.text(bounds[k], ax.get_ylim()[1], " " + "I II III IV".split()[k], fontsize=7,
                    va="top")
    for i, (tt, fr) in enumerate(frames):
        w12 = 12 // max(len(frames), 1) if 12 % max(len(frames), 1) == 0 else 2
        ax = fig.add_subplot(gs[1, i * w12:(i + 1) * w12])
        x, y = fr["x"], fr["y"]
        col = np.array(particle_colours(fr), dtype=object)
        w = (np.abs(x - 35) < 20) & (np.abs(y - 35) < 20)
        ax.scatter(x[w], y[w], c=list(col[w]), s=3.0, marker="s", linewidths=0)
        ax.set_aspect("equal")
        ax.set_xlim(15, 55)
        ax.set_ylim(15, 55)
        ax.set_title(f"t = {tt:.2f} s", fontsize=8)
        ax.tick_params(labelsize=6)
    fig.suptitle(f"{Path(dat).stem}: stage {'I II III IV'.split()[st.stage - 1]} reached", fontsize=9)
    return _save(fig, out)


def plot_geometry(dumps: dict, out: str | Path) -> Path:
    """The scene as built at t = 0 (first frame of each dump, ``dumps`` = {title: path}): rock
    matrix grey, bedding tan, water blue, boundary faces dark, the measuring circle red (from the
    .dat beside the dump)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plots import _save, particle_colours

    n = len(dumps)
    fig, axs = plt.subplots(1, n, figsize=(4.2 * n, 4.4), squeeze=False)
    for ax, (title, path) in zip(axs.flat, dumps.items()):
        fr = io.read_dump(path)[0]
        x, y = fr["x"], fr["y"]
        col = np.array(particle_colours(fr), dtype=object)
        col[(x < 0) | (x > 70) | (y < 0) | (y > 70)] = "#404040"
        ax.scatter(x, y, c=list(col), s=2.2, marker="s", linewidths=0)
        dat = Path(path).with_suffix(".dat")
        if dat.exists():
            xp, yp, rp = probe(io.read_dat(dat))
            ax.add_patch(plt.Circle((xp, yp), rp, fill=False, color="r", lw=1))
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=8)
        ax.tick_params(labelsize=6)
    return _save(fig, out)


def plot_summary(results: list[Result], out: str | Path) -> Path:
    """Peak monitor stress, largest displacement and cracks against dip, one line per side."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plots import _save

    fig, axs = plt.subplots(1, 3, figsize=(10, 3.2))
    for side in SIDES:
        rs = sorted([r for r in results if r.side == side], key=lambda r: r.dip)
        if not rs:
            continue
        d = [r.dip for r in rs]
        axs[0].plot(d, [r.stages.s_peak / 1e6 for r in rs], "o-", label=side)
        axs[1].plot(d, [r.disp_max for r in rs], "o-", label=side)
        axs[2].plot(d, [r.cracks_tensile + r.cracks_shear for r in rs], "o-", label=side)
    for ax, lab in zip(axs, ("peak monitor stress (MPa)", "largest displacement (m)",
                             "cracked particles at the end")):
        ax.set_xlabel("bedding dip (deg)")
        ax.set_ylabel(lab)
        ax.set_xticks(DIPS)
    axs[0].legend(fontsize=7)
    return _save(fig, out)


def plot_resolution(dats: dict, out: str | Path) -> Path:
    """Monitors of one scenario at several spacings, ``dats`` = {dx: path}: the resolution study
    behind the decks' default dx (docs/qys.md)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plots import _save

    fig, axs = plt.subplots(1, 4, figsize=(13, 3.0))
    for dx, d in sorted(dats.items(), reverse=True):
        side, _ = parse(d)
        tab = io.read_dat(d)
        t = tab["time"]
        lab = f"dx {dx} m"
        axs[0].plot(t, monitor_stress(tab, side) / 1e6, lw=1, label=lab)
        axs[1].plot(t, tab["disp"], lw=1, label=lab)
        axs[2].plot(t, (tab["cracks_tensile"] + tab["cracks_shear"]) * float(dx) ** 2, lw=1,
                    label=lab)
        axs[3].plot(t, smooth(t, tab["cave_v"], 0.02), lw=1, label=lab)
    for ax, yl in zip(axs, ("monitor stress (MPa)", "displacement (m)", "cracked area (m^2)",
                            "cave water speed (m/s)")):
        ax.set_xlabel("time (s)")
        ax.set_ylabel(yl)
    axs[0].legend(fontsize=7)
    return _save(fig, out)


def _f(v, fmt="{:.3f}"):
    return "-" if v is None else fmt.format(v)


def report(dats: list[str | Path], outdir: str | Path, plots: bool = True,
           command: str | None = None, wall: float | None = None) -> Path:
    """Markdown report (report.md) with one PNG per scenario and a summary PNG: stages, turning
    points, the risk ranking by side and overall, and the paper's findings beside ours."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    results = [analyse(d) for d in dats]
    lines = ["# QYS karst tunnel: stages, turning points and risk", ""]
    if command:
        lines += [f"Command: `{command}`" + (f" (wall time {wall:.0f} s)" if wall else ""), ""]
    lines += ["Stages (docs/qys.md): I cave hydraulic fracturing, II fracturing of the "
              "water-resistant rock, III block sliding and local inrush, IV collapse and overall "
              "inrush (the turn from local to overall is the start of IV).", "",
              "| scenario | stage | t_II | t_III | t_IV (overall) | TP1 s / MPa | PP s / m/s | "
              "TP2 s / MPa | peak stress MPa | max disp m | cracks t/s |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rank(results):
        s = r.stages
        lines.append(
            f"| {r.name} | {'I II III IV'.split()[s.stage - 1]} | {_f(s.t_II)} | {_f(s.t_III)} | "
            f"{_f(s.t_IV)} | {_f(s.t_TP1)} / {_f(s.p_TP1 and s.p_TP1 / 1e6, '{:.2f}')} | "
            f"{_f(s.t_PP)} / {_f(s.v_PP, '{:.2f}')} | {_f(s.t_TP2)} / "
            f"{_f(s.p_TP2 and s.p_TP2 / 1e6, '{:.2f}')} | {s.s_peak / 1e6:.1f} | "
            f"{r.disp_max:.3f} | {r.cracks_tensile}/{r.cracks_shear} |")
    lines += ["", "Rows are in risk order, most dangerous first (stage reached, then earlier "
              "overall inrush, larger displacement, faster cave water, more cracks).", "",
              "## By cave position, beside the paper", ""]
    for side in SIDES:
        rs = [r for r in rank(results) if r.side == side]
        if not rs:
            continue
        agree = order_agreement(results, side)
        lines += [f"- **{side}**: ours, most dangerous first: "
                  + ", ".join(f"{r.dip} deg (stage {'I II III IV'.split()[r.stages.stage - 1]})"
                              for r in rs),
                  f"  - paper: {PAPER[side]}",
                  "  - pairs of dips ordered as the paper: "
                  + ("-" if agree is None else f"{100 * agree:.0f}%")]
    by = {(r.side, r.dip): r for r in results}
    num = []
    if ("roof", 0) in by:
        st = by["roof", 0].stages
        num.append(f"- qys_roof_0 cave: TP1 {_f(st.p_TP1 and st.p_TP1 / 1e6, '{:.2f}')} MPa "
                   f"(paper 2.75-2.82), PP {_f(st.v_PP, '{:.1f}')} m/s (paper 23.5), TP2 "
                   f"{_f(st.p_TP2 and st.p_TP2 / 1e6, '{:.2f}')} MPa (paper 1.25)")
    if ("bottom", 0) in by:
        num.append(f"- qys_bottom_0 cave: PP {_f(by['bottom', 0].stages.v_PP, '{:.1f}')} m/s "
                   "(paper 12.9)")
    roof_peak = {0: 46, 30: 36, 90: 41}
    if any(("roof", d) in by for d in roof_peak):
        num.append("- roof peak monitor stress (MPa), ours / paper: " + ", ".join(
            f"{d} deg {by['roof', d].stages.s_peak / 1e6:.1f}"
            f" / {v}" for d, v in roof_peak.items() if ("roof", d) in by))
    roof = [r for r in results if r.side == "roof"]
    if roof:
        most = max(roof, key=lambda r: r.cracks_tensile + r.cracks_shear)
        nt = sum(r.cracks_tensile for r in roof)
        ns = sum(r.cracks_shear for r in roof)
        num.append(f"- roof cracks: most at {most.dip} deg (paper 45); tensile {nt} against shear "
                   f"{ns} over the roof scenarios (paper: tensile outnumber shear)")
    bottom = sorted([r for r in results if r.side == "bottom"], key=lambda r: r.dip)
    if len(bottom) > 1:
        num.append("- bottom: largest displacement by dip (m) "
                   + ", ".join(f"{r.dip} deg {r.disp_max:.3f}" for r in bottom)
                   + " (paper: grows with dip)")
    if num:
        lines += ["", "## Numbers beside the paper", ""] + num
    if plots:
        lines += ["", "## Figures", ""]
        if len(results) > 1:
            plot_summary(results, outdir / "qys_summary.png")
            lines += ["![summary](qys_summary.png)", ""]
        for d, r in zip(dats, results):
            dump = Path(d).with_suffix(".dump")
            png = plot_scenario(d, outdir / f"{r.name}.png", dump if dump.exists() else None)
            lines += [f"![{r.name}]({png.name})", ""]
    (outdir / "results.json").write_text(json.dumps(
        [{**asdict(r), "risk_rank": i + 1} for i, r in enumerate(rank(results))], indent=1))
    path = outdir / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path


# ------------------------------------------------------------------------------------ sweep

def sweep(names: list[str], groups: int, outdir: str | Path, lmp_vars: dict | None = None,
          comm=None, log=print) -> list[str]:
    """Run the scenarios ``names`` under the current MPI job: the world communicator is split into
    ``groups`` groups (rank r in group r % groups), each runs its share of the scenarios one after
    the other (round robin in the given order) with one LAMMPS instance on its ranks. Returns, on
    world rank 0, the names that finished; a failed scenario is reported and the rest go on."""
    from mpi4py import MPI

    from lammps import lammps

    world = comm or MPI.COMM_WORLD
    rank, size = world.Get_rank(), world.Get_size()
    if groups < 1 or groups > size:
        raise ValueError(f"groups must be in 1..{size} (the number of MPI ranks), got {groups}")
    for n in names:
        parse(n)
    color = rank % groups
    sub = world.Split(color, rank)
    outdir = Path(outdir).resolve()
    outdir.mkdir(parents=True, exist_ok=True)
    mine = [n for i, n in enumerate(names) if i % groups == color]
    done = []
    t0 = time.time()
    cwd = os.getcwd()
    os.chdir(DECKS)
    try:
        for k, name in enumerate(mine):
            args = ["-screen", "none", "-log", str(outdir / f"{name}.log"),
                    "-var", "out", str(outdir / name)]
            for key, val in (lmp_vars or {}).items():
                args += ["-var", str(key), str(val)]
            ts = time.time()
            ok = True
            try:
                lmp = lammps(cmdargs=args, comm=sub)
                lmp.file(f"{name}.in")
                lmp.close()
            except Exception as e:  # noqa: BLE001 - report and go on with the others
                ok = False
                if sub.Get_rank() == 0:
                    log(f"[group {color}] {name} FAILED: {e}")
            if ok:
                done.append(name)
            if sub.Get_rank() == 0:
                log(f"[group {color}, {sub.Get_size()} rank(s)] {name} "
                    f"{'done' if ok else 'failed'} in {time.time() - ts:.0f} s "
                    f"({k + 1}/{len(mine)} of this group, {time.time() - t0:.0f} s elapsed)")
                sys.stdout.flush()
    finally:
        os.chdir(cwd)
    alld = world.gather(done if sub.Get_rank() == 0 else [], root=0)
    sub.Free()
    if rank == 0:
        return [n for n in names if any(n in d for d in alld)]
    return []


def main(argv=None) -> int:
    """``mpirun -np N python -m cdsph.qys sweep ...`` (see --help)."""
    import argparse

    p = argparse.ArgumentParser(prog="python -m cdsph.qys")
    sub = p.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("sweep", help="run QYS scenarios under one mpirun, then the report")
    s.add_argument("names", nargs="*", help="qys_<side>_<dip> ... (default: all 20)")
    s.add_argument("--groups", type=int, help="LAMMPS instances at once (default: one per rank)")
    s.add_argument("--outdir", default="qys_runs")
    s.add_argument("--var", action="append", default=[], help="NAME=VALUE for every deck")
    s.add_argument("--no-report", action="store_true")
    args = p.parse_args(argv)     # the report of finished runs alone: ``cdsph qys``
    from mpi4py import MPI

    world = MPI.COMM_WORLD
    names = args.names or list(SCENARIOS)
    groups = args.groups or min(world.Get_size(), len(names))
    lv = {}
    for kv in args.var:
        if "=" not in kv:
            raise SystemExit(f"--var expects NAME=VALUE, got {kv!r}")
        k, v = kv.split("=", 1)
        lv[k] = v
    t0 = time.time()
    if world.Get_rank() == 0:
        print(f"QYS sweep: {len(names)} scenario(s) in {groups} group(s) of "
              f"{world.Get_size()} rank(s), output in {args.outdir}", flush=True)
    done = sweep(names, groups, args.outdir, lv)
    wall = time.time() - t0
    if world.Get_rank() == 0:
        print(f"QYS sweep: {len(done)}/{len(names)} finished in {wall:.0f} s", flush=True)
        if done and not args.no_report:
            cmd = "mpirun -np {} python -m cdsph.qys sweep {}{}".format(
                world.Get_size(), " ".join(args.names), "".join(f" --var {kv}" for kv in args.var))
            path = report([Path(args.outdir) / f"{n}.dat" for n in done], args.outdir,
                          command=cmd, wall=wall)
            print("wrote", path, flush=True)
    return 0 if world.Get_rank() != 0 or len(done) == len(names) else 1


if __name__ == "__main__":
    sys.exit(main())
