"""Figures (matplotlib, Agg backend): the water, rock, contact and water-rock benchmarks, the QYS
tunnel (qys_*), and error against cost of a speed-accuracy sweep."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import io, metrics, physics, reference  # noqa: E402


def _save(fig, out: str | Path) -> Path:
    if fig.get_layout_engine() is None:    # a figure made with layout="constrained" keeps it
        fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def dam_break(ours, a: float, out: str | Path, stock=None, title: str | None = None) -> Path:
    """Surge front Z = x/a against T = t sqrt(2g/a): ours, stock and the experiments."""
    fig, (ax, axh) = plt.subplots(1, 2, figsize=(10, 4))
    k = np.sqrt(2 * reference.G / a)
    ko, mm = reference.KOSHIZUKA_OKA_1996, reference.MARTIN_MOYCE_1952
    ax.plot(ko[:, 0], ko[:, 1], "ks", mfc="none", label="Koshizuka & Oka 1996")
    ax.plot(mm[:, 0], mm[:, 1], "k^", mfc="none", label="Martin & Moyce 1952")
    for tab, lab, st in [(ours, "sph/fluid-lj", "C0-"), (stock, "stock sph/taitwater", "C3--")]:
        if tab is None:
            continue
        e = metrics.front_error(tab["time"], tab["front"], a)
        ax.plot(tab["time"] * k, tab["front"] / a, st, label=f"{lab} (RMS {100 * e.rms:.1f}%)")
        axh.plot(tab["time"] * k, tab["height"] / (2 * a), st, label=lab)
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.2)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = front / a")
    ax.legend(fontsize=8)
    axh.set_xlabel("T = t sqrt(2g/a)")
    axh.set_ylabel("height at left wall / 2a")
    axh.set_xlim(0, 3.5)
    axh.legend(fontsize=8)
    if title:
        fig.suptitle(title)
    return _save(fig, out)


def hydrostatic(ours, out: str | Path, stock=None, dumps=None, params=None) -> Path:
    """Probe pressures against time with the exact values; optional per-particle P(depth)."""
    ncol = 2 if dumps else 1
    fig, axes = plt.subplots(1, ncol, figsize=(5 * ncol, 4))
    axes = np.atleast_1d(axes)
    ax = axes[0]
    for tab, lab, st in [(ours, "sph/fluid-lj", "-"), (stock, "stock", "--")]:
        if tab is None:
            continue
        pb = tab.header_value("p_bottom")
        pm = tab.header_value("p_mid")
        ax.plot(tab["time"], tab["p_bottom"] / pb, "C0" + st, label=f"{lab}: bottom probe")
        ax.plot(tab["time"], tab["p_mid"] / pm, "C1" + st, label=f"{lab}: mid-depth probe")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axhspan(0.99, 1.01, color="0.9", label="1% band")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("probe pressure / exact")
    ax.set_ylim(0.95, 1.05)
    ax.legend(fontsize=7)
    if dumps:
        ax2 = axes[1]
        rho0, c0, surface = params["rho0"], params["c0"], params["surface"]
        for (frame, lab), c in zip(dumps, ["C0", "C3"]):
            w = frame["type"] == 1
            d = surface - frame["y"][w]
            p = physics.tait_pressure(frame["c_rho"][w], rho0, c0)
            ax2.plot(d, p - reference.hydrostatic_pressure(d, rho0, c0), ".", ms=1.5, color=c,
                     label=lab)
        ax2.set_xlabel("depth (m)")
        ax2.set_ylabel("P - P_exact (Pa), water particles")
        ax2.legend(fontsize=8, markerscale=6)
    return _save(fig, out)


def stress_strain(tables, out: str | Path, labels=None, title: str | None = None) -> Path:
    """Stress-strain curves (MPa against %) with the apparent-modulus fit and crack counts."""
    from . import rock

    fig, (ax, axc) = plt.subplots(1, 2, figsize=(10, 4))
    labels = labels or [f"run {k + 1}" for k in range(len(tables))]
    for k, (tab, lab) in enumerate(zip(tables, labels)):
        r = rock.stress_strain(tab)
        col = f"C{k}"
        ax.plot(100 * tab["strain"], tab["stress"] / 1e6, col + "-",
                label=f"{lab}: E_app {r.modulus / 1e9:.3g} GPa, UCS {r.ucs / 1e6:.4g} MPa")
        e = np.linspace(0, r.strain_at_peak, 20)
        ax.plot(100 * e, r.modulus * e / 1e6 + 0 * e, col + ":", lw=0.8)
        axc.plot(100 * tab["strain"], tab["cracks_tensile"], col + "-", label=f"{lab} tensile")
        axc.plot(100 * tab["strain"], tab["cracks_shear"], col + "--", label=f"{lab} shear")
    ax.set_xlabel("axial strain (%)")
    ax.set_ylabel("axial stress (MPa)")
    ax.legend(fontsize=7)
    axc.set_xlabel("axial strain (%)")
    axc.set_ylabel("cracked particles")
    axc.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    return _save(fig, out)


def plate(tables, out: str | Path, labels=None, period: float | None = None) -> Path:
    """Tip displacement of the oscillating plate against t / (theoretical period)."""
    fig, ax = plt.subplots(figsize=(6, 4))
    labels = labels or [f"run {k + 1}" for k in range(len(tables))]
    for tab, lab in zip(tables, labels):
        t = tab["time"] / period if period else tab["time"]
        ax.plot(t, 1e3 * (tab["tip_y"] - tab["tip_y"][0]), label=lab)
    ax.set_xlabel("t / T_theory" if period else "t (s)")
    ax.set_ylabel("tip displacement (mm)")
    ax.legend(fontsize=8)
    return _save(fig, out)


def slide(tables, out: str | Path, angle_deg: float = 60.0, mu: float = 0.2, labels=None,
          t_min: float = 0.05) -> Path:
    """Sliding block: speed along the slope against Coulomb's v = g (sin - mu cos) t, and the
    relative error of v after t_min."""
    from . import contact

    a = contact.coulomb_acceleration(angle_deg, mu)
    fig, (ax, axe) = plt.subplots(1, 2, figsize=(10, 4))
    tmax = max(float(np.asarray(t["time"])[-1]) for t in tables)
    tt = np.linspace(0, tmax, 50)
    ax.plot(tt, a * tt, "k-", lw=3, alpha=0.3, label=f"Coulomb: a = {a:.4g} m/s$^2$")
    for k, tab in enumerate(tables):
        lab = labels[k] if labels else f"run {k}"
        t, v = np.asarray(tab["time"]), np.asarray(tab["v_block"])
        ax.plot(t, v, label=lab)
        m = t >= t_min
        axe.plot(t[m], 100 * (v[m] - a * t[m]) / (a * t[m]), label=lab)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("v along the slope (m/s)")
    ax.set_title(f"block on a {angle_deg:g} degree plate, mu = {mu:g}")
    ax.legend(fontsize=8)
    axe.axhline(1, color="k", ls=":")
    axe.axhline(-1, color="k", ls=":")
    axe.set_xlabel("t (s)")
    axe.set_ylabel("(v - a t)/(a t) (%)")
    axe.set_title("error (the 1% target dotted)")
    axe.legend(fontsize=8)
    return _save(fig, out)


def drop(tab, out: str | Path, title: str | None = None) -> Path:
    """Dropped body: height of the centre of mass and kinetic + potential energy."""
    fig, (ax, axe) = plt.subplots(1, 2, figsize=(10, 4))
    t = np.asarray(tab["time"])
    ax.plot(t, 1e3 * np.asarray(tab["y_cm"]))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("centre of mass above contact (mm)")
    E = np.asarray(tab["ke"]) + np.asarray(tab["pe"])
    axe.plot(t, E / E[0])
    axe.set_xlabel("t (s)")
    axe.set_ylabel("(ke + pe) / start (dips: energy in the springs)")
    if title:
        ax.set_title(title)
    return _save(fig, out)


def ucs_dip(result: dict, out: str | Path, paper: dict | None = None) -> Path:
    """UCS against bedding dip (first peak), as a fraction of the intact double-flaw sample, beside
    the paper's two printed ratios (60 deg 41%, 90 deg 97%)."""
    from . import fsi

    paper = fsi.PAPER_UCS if paper is None else paper
    ratio = result["ratio"]
    dips = [d for d in fsi.DIPS if d in ratio]
    fig, (ax, axa) = plt.subplots(1, 2, figsize=(10, 4))
    ax.plot(dips, [ratio[d] for d in dips], "o:", label="ours, first peak")
    if "damage_ratio" in result:
        dr = result["damage_ratio"]
        ax.plot(dips, [dr[d] for d in dips], "o-", label=f"ours, damage onset ({fsi.DAMAGE_FRACTION:.0%} cracked)")
    pd = [d for d in dips if d in paper]
    ax.plot(pd, [paper[d] / paper["intact"] for d in pd], "ks", mfc="none", ms=9, label="paper (Sec. 3.1)")
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xlabel("bedding dip (deg)")
    ax.set_ylabel("UCS / UCS(no bedding)")
    ax.set_ylim(0, 1.1)
    ax.set_xticks(list(fsi.DIPS))
    ax.legend()
    st = result["strength"]
    keys = [str(k) for k in st]
    xs = np.arange(len(keys))
    axa.bar(xs - 0.2, [v.ucs / 1e6 for v in st.values()], 0.4, label="first peak")
    if "damage" in result:
        axa.bar(xs + 0.2, [v.ucs / 1e6 for v in result["damage"].values()], 0.4, label="damage onset")
    axa.set_xticks(xs, keys)
    axa.legend(fontsize=8)
    axa.set_ylabel("strength (MPa)")
    axa.set_xlabel("sample")
    return _save(fig, out)


# the colours of particle_colours, for legends
PARTICLE_LEGEND = (("rock matrix", "#b0b0b0"), ("bedding", "#d9c08c"), ("water", "#1f77b4"),
                   ("tensile crack", "#ff8c00"), ("shear crack", "#d62728"))


def particle_colours(fr) -> list:
    """Colours of a dump frame's particles: intact rock grey, bedding (type 2) tan, water blue,
    tensile cracks orange, shear cracks red (the paper's Figs. 4-5 colours for the cracks;
    PARTICLE_LEGEND names them)."""
    ph, cr = fr["i_phase"].astype(int), fr["i_crack"].astype(int)
    col = np.where(fr["type"].astype(int) == 2, "#d9c08c", "#b0b0b0").astype(object)
    col[ph == 0] = "#1f77b4"
    col[cr == 1] = "#ff8c00"
    col[cr == 2] = "#d62728"
    return list(col)


def _particle_legend(where, **kw):
    """A legend of PARTICLE_LEGEND's colours on ``where`` (an axes or a (sub)figure)."""
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=c, edgecolor="none", label=n) for n, c in PARTICLE_LEGEND]
    return where.legend(handles=handles, fontsize=7, frameon=False, **kw)


def crack_pattern(frames: dict, out: str | Path, ncol: int = 3) -> Path:
    """Final crack patterns: intact rock grey, bedding tan, tensile cracks orange, shear cracks red,
    water blue (the paper's Figs. 4-5 colours for the cracks). ``frames``: {title: dump Frame}."""
    n = len(frames)
    nrow = (n + ncol - 1) // ncol
    fig, axs = plt.subplots(nrow, ncol, figsize=(3.0 * ncol, 5.2 * nrow), squeeze=False)
    for ax in axs.flat:
        ax.axis("off")
    for ax, (title, fr) in zip(axs.flat, frames.items()):
        x, y, cr = fr["x"], fr["y"], fr["i_crack"].astype(int)
        ax.scatter(x, y, c=particle_colours(fr), s=2.0, marker="s", linewidths=0)
        ax.set_aspect("equal")
        ax.set_title(f"{title}: {int((cr == 1).sum())} tensile, {int((cr == 2).sum())} shear", fontsize=8)
    return _save(fig, out)


def flume(tab, frames, out: str | Path, s_front: float, angle_deg: float = 60.0, mu: float = 0.2,
          times=None, dt: float | None = None) -> Path:
    """Impulse wave: block speed against Coulomb, tongue height and position, and snapshots of the
    dump frames nearest to ``times`` (water coloured by speed, block black, walls grey)."""
    from . import contact

    a = contact.coulomb_acceleration(angle_deg, mu)
    t_entry = np.sqrt(2 * s_front / a)
    times = list(times) if times is not None else []
    nsnap = len(times)
    fig = plt.figure(figsize=(12, 3.6 + 2.6 * ((nsnap + 2) // 3)))
    gs = fig.add_gridspec(1 + (nsnap + 2) // 3, 3)
    ax = fig.add_subplot(gs[0, 0])
    t = np.asarray(tab["time"])
    ax.plot(t, tab["v_block"], label="block")
    tt = t[t <= t_entry]
    ax.plot(tt, a * tt, "k--", label="Coulomb a t")
    ax.axvline(t_entry, color="0.6", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("speed along slope (m/s)")
    ax.legend(fontsize=8)
    ax2 = fig.add_subplot(gs[0, 1])
    ax2.plot(t, tab["tongue_height"])
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("tongue height above still water (m)")
    ax3 = fig.add_subplot(gs[0, 2])
    ax3.plot(t, tab["tongue_x"])
    ax3.set_xlabel("t (s)")
    ax3.set_ylabel("tongue x (m)")
    if frames:
        dt_step = dt
        steps = np.array([f.step for f in frames])
        for k, tm in enumerate(times):
            axs = fig.add_subplot(gs[1 + k // 3, k % 3])
            i = int(np.argmin(np.abs(steps * (dt_step or 0) - tm)))
            fr = frames[i]
            ty = fr["type"].astype(int)
            w = ty == 1
            sp = np.hypot(fr["vx"], fr["vy"])
            axs.scatter(fr["x"][ty >= 3], fr["y"][ty >= 3], s=0.5, c="0.6")
            axs.scatter(fr["x"][ty == 2], fr["y"][ty == 2], s=1.5, c="k")
            sc = axs.scatter(fr["x"][w], fr["y"][w], s=1.5, c=sp[w], cmap="viridis", vmin=0, vmax=3)
            axs.set_aspect("equal")
            axs.set_xlim(-0.1, 1.1)
            axs.set_ylim(-0.05, 0.8)
            axs.set_title(f"t = {fr.step * (dt_step or 0):.2f} s", fontsize=8)
        fig.colorbar(sc, ax=axs, label="water speed (m/s)")
    return _save(fig, out)


def eps_contours(frame, out: str | Path) -> Path:
    """What each fix cdsph/eps contour of lammps-inputs/examples/eps_contours.in selected: the
    particles coloured by type (1 untouched, 2-8 one per contour)."""
    names = {1: "untouched", 2: "segment", 3: "polyline", 4: "circle", 5: "arc", 6: "disc",
             7: "polygon", 8: "layers"}
    fig, ax = plt.subplots(figsize=(9, 6))
    t = frame["type"].astype(int)
    for k, name in names.items():
        m = t == k
        ax.scatter(frame["x"][m], frame["y"][m], s=1.2, marker="s", linewidths=0,
                   c="0.85" if k == 1 else f"C{k - 2}", label=f"{name} ({int(m.sum())})")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(markerscale=6, fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return _save(fig, out)


# ------------------------------------------------------------------------------ QYS tunnel

def _qys_frames(tab, dump, times) -> list:
    """(time, frame) of the dump frames nearest to ``times`` (within 0.05 s), at most six."""
    if dump is None or not Path(dump).exists():
        return []
    allf = io.read_dump(dump)
    dt = tab.header_value("dt")
    frames = []
    for tt in times:
        best = min(allf, key=lambda f: abs(f.step * dt - tt))
        if abs(best.step * dt - tt) < 0.05:
            frames.append((best.step * dt, best))
    return frames[:6]


def _qys_monitors(axes, tab, side: str, st) -> list:
    """The three monitor panels of qys_scenario on ``axes`` (stress and displacement, cracks,
    cave pressure and speed with TP1/PP/TP2); returns them. The stress panel: the monitor stress
    (tangential, IP-only: the stages follow it), the component the paper names (IP-only) and,
    in tables that have it, the rock probe's tangential component (IPs and DPs)."""
    from . import qys

    t = tab["time"]
    ax1, ax2, ax3 = axes
    name = qys.monitor_name(side)
    ax1.plot(t, qys.monitor_stress(tab, side) / 1e6, "k-", lw=1, label=f"{name} (IPs; stages)")
    ax1.plot(t, qys.paper_stress(tab, side) / 1e6, "-", color="0.6", lw=0.8,
             label=f"{qys.paper_name(side)} (IPs; the paper's)")
    rock = qys.rock_stress(tab, name)
    if rock is not None:
        ax1.plot(t, rock / 1e6, ":", color="#1f77b4", lw=1, label=f"{name}_rock (IPs + DPs)")
    ax1.set_xlabel("time (s)")
    ax1.set_ylabel("probe stress (MPa)")
    ax1.legend(fontsize=6, loc="upper right")
    ax1b = ax1.twinx()
    ax1b.plot(t, tab["disp"], "g-", lw=1)
    ax1b.set_ylabel("displacement (m)", color="g")
    ax2.plot(t, tab["cracks_tensile"], color="#ff8c00", label="tensile")
    ax2.plot(t, tab["cracks_shear"], color="#d62728", label="shear")
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("cracked particles")
    ax2.legend(fontsize=7)
    ax3.plot(t, tab["cave_p"] / 1e6, "b-", lw=1)
    ax3.set_xlabel("time (s)")
    ax3.set_ylabel("cave pressure (MPa)", color="b")
    ax3b = ax3.twinx()
    ax3b.plot(t, tab["cave_v"], "r-", lw=1)
    ax3b.set_ylabel("cave water speed (m/s)", color="r")
    for lab, tt, val in (("TP1", st.t_TP1, st.p_TP1), ("TP2", st.t_TP2, st.p_TP2)):
        if tt is not None:
            ax3.plot([tt], [val / 1e6], "bo")
            ax3.annotate(lab, (tt, val / 1e6), fontsize=7)
    if st.t_PP is not None:
        ax3b.plot([st.t_PP], [st.v_PP], "ro")
        ax3b.annotate("PP", (st.t_PP, st.v_PP), fontsize=7)
    return [ax1, ax2, ax3]


def _qys_stage_bands(axes, st, t_end: float) -> None:
    """Shade stages I-IV on each of ``axes`` and name them at the top."""
    from . import qys

    bounds = [0.0, st.t_II, st.t_III, st.t_IV]
    shades = ["#ffffff", "#f0f0f0", "#e0e0ff", "#ffe0e0"]
    for ax in axes:
        for k in range(4):
            if bounds[k] is None:
                continue
            nxt = [b for b in bounds[k + 1:] if b is not None]
            ax.axvspan(bounds[k], nxt[0] if nxt else t_end, color=shades[k], zorder=0)
            ax.text(bounds[k], ax.get_ylim()[1], " " + qys.STAGE_NAMES[k], fontsize=7, va="top")


def qys_scenario(dat: str | Path, out: str | Path, dump: str | Path | None = None,
                 times=(0.25, 0.5, 1.0, 2.0)) -> Path:
    """Figure like the paper's Figs. 8-16 for one QYS scenario: monitor stress and displacement,
    crack counts, cave pressure and speed with TP1/PP/TP2 and the stages, and particle snapshots
    (from ``dump``) near ``times``, with axes in metres and a legend of the particle colours. The
    layout is matplotlib's constrained layout (the twin axes of the monitors are not compatible
    with tight_layout): the monitors in one row, the snapshots in the next."""
    from . import qys

    tab = io.read_dat(dat)
    side, _ = qys.identify(dat, tab)
    st = qys.detect(tab["time"], qys.monitor_stress(tab, side), tab["cave_p"], tab["cave_v"],
                    disp=tab["disp"])
    frames = _qys_frames(tab, dump, times)
    ncol = max(3, len(frames))
    fig = plt.figure(figsize=(max(3.2 * ncol, 12.0), 7.4 if frames else 3.4), layout="constrained")
    top, bottom = fig.subfigures(2, 1, height_ratios=[1.0, 1.25]) if frames else (fig, None)
    axes = top.subplots(1, 3, gridspec_kw={"wspace": 0.15})
    _qys_stage_bands(_qys_monitors(axes, tab, side, st), st, tab["time"][-1])
    if frames:
        snaps = bottom.subplots(1, len(frames), sharey=True, squeeze=False)[0]
        for k, (ax, (tt, fr)) in enumerate(zip(snaps, frames)):
            x, y = fr["x"], fr["y"]
            col = np.array(particle_colours(fr), dtype=object)
            w = (np.abs(x - 35) < 20) & (np.abs(y - 35) < 20)
            ax.scatter(x[w], y[w], c=list(col[w]), s=3.0, marker="s", linewidths=0)
            ax.set_aspect("equal")
            ax.set_xlim(15, 55)
            ax.set_ylim(15, 55)
            ax.set_title(f"t = {tt:.2f} s", fontsize=8)
            ax.set_xlabel("x (m)", fontsize=7)
            if k == 0:
                ax.set_ylabel("y (m)", fontsize=7)
            ax.tick_params(labelsize=6)
        _particle_legend(bottom, loc="outside right center")
    fig.suptitle(f"{Path(dat).stem}: stage {qys.STAGE_NAMES[st.stage - 1]} reached", fontsize=9)
    return _save(fig, out)


def qys_geometry(dumps: dict, out: str | Path) -> Path:
    """The QYS scene as built at t = 0 (first frame of each dump, ``dumps`` = {title: path}): rock
    matrix grey, bedding tan, water blue, boundary faces dark, the measuring circle red (from the
    .dat beside the dump)."""
    from . import qys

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
            xp, yp, rp = qys.probe(io.read_dat(dat))
            ax.add_patch(plt.Circle((xp, yp), rp, fill=False, color="r", lw=1))
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=8)
        ax.tick_params(labelsize=6)
    return _save(fig, out)


def qys_summary(results: list, out: str | Path) -> Path:
    """Peak monitor stress, largest displacement and cracks against dip, one line per side, of
    the QYS runs ``results`` (cdsph.qys.Result)."""
    from . import qys

    fig, axs = plt.subplots(1, 3, figsize=(10, 3.2))
    for side in qys.SIDES:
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
        ax.set_xticks(qys.DIPS)
    axs[0].legend(fontsize=7)
    return _save(fig, out)


def qys_resolution(dats: dict, out: str | Path) -> Path:
    """Monitors of one QYS scenario at several spacings, ``dats`` = {dx: path}: the resolution study
    behind the decks' default dx (docs/qys.md)."""
    from . import qys

    fig, axs = plt.subplots(1, 4, figsize=(13, 3.0))
    for dx, d in sorted(dats.items(), reverse=True):
        tab = io.read_dat(d)
        side, _ = qys.identify(d, tab)
        t = tab["time"]
        lab = f"dx {dx} m"
        axs[0].plot(t, qys.monitor_stress(tab, side) / 1e6, lw=1, label=lab)
        axs[1].plot(t, tab["disp"], lw=1, label=lab)
        axs[2].plot(t, (tab["cracks_tensile"] + tab["cracks_shear"]) * float(dx) ** 2, lw=1,
                    label=lab)
        axs[3].plot(t, qys.smooth(t, tab["cave_v"], 0.02), lw=1, label=lab)
    for ax, yl in zip(axs, ("monitor stress (MPa)", "displacement (m)", "cracked area (m^2)",
                            "cave water speed (m/s)")):
        ax.set_xlabel("time (s)")
        ax.set_ylabel(yl)
    axs[0].legend(fontsize=7)
    return _save(fig, out)


# ------------------------------------------------------------------------------ speed and accuracy

def error_cost(scene, runs, out: str | Path) -> Path:
    """Error against cost of a cdsph.tradeoff sweep (wall seconds per run, log-log), one line per
    method, dx labelled, failed runs drawn as crosses on the top edge."""
    from matplotlib.ticker import NullFormatter

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ok = [r for r in runs if r.ok]
    floor = min([r.abs_error for r in ok if r.abs_error > 0] or [1e-4]) / 3
    top = max([r.abs_error for r in ok] or [1.0]) * 3
    markers = "osD^v<>"
    for k, v in enumerate(scene.variants):
        rs = sorted((r for r in runs if r.variant == v.name), key=lambda r: r.wall)
        good = [r for r in rs if r.ok]
        style = dict(ls="--" if v.stock else "-", marker=markers[k % len(markers)], label=v.name)
        if good:
            line, = ax.plot([r.wall for r in good], [max(r.abs_error, floor) for r in good], **style)
            for r in good:
                lab = f"{r.dx:.3g}" + ("*" if abs(r.dx - scene.default_dx) < 1e-9 else "")
                if scene.self_reference and r.error == 0.0:
                    lab += " (reference)"
                ax.annotate(lab, (r.wall, max(r.abs_error, floor)), textcoords="offset points",
                            xytext=(4, 3), fontsize=7, color=line.get_color())
            color = line.get_color()
        else:
            color = None
        bad = [r for r in rs if not r.ok]
        if bad:
            ax.plot([r.wall for r in bad], [top] * len(bad), "x", ms=9, color=color,
                    label=None if good else v.name + " (failed)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("wall time of the run on 1 core (s)")
    ax.set_ylabel(f"|{scene.error_label}|")
    ax.set_title(f"{scene.title}\nlabels: dx (m), * = deck default; x on top = run failed",
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, out)


def damage_pattern(frames: dict, tab, out: str | Path, sign: float = 1.0) -> Path:
    """Damage D of mode softening (white 0 to black 1; water blue) in dump frames, beside the
    stress-strain curve. ``frames``: {title: Frame} (the titles say which strain each shows);
    ``tab`` the deck's table."""
    n = len(frames)
    fig, axs = plt.subplots(1, n + 1, figsize=(2.6 * n + 4.0, 5.0),
                            gridspec_kw={"width_ratios": [1] * n + [1.6]})
    for ax, (title, fr) in zip(axs[:n], frames.items()):
        d = fr["d_dmg"]
        rock = fr["i_phase"].astype(int) != 0
        order = np.argsort(d[rock])
        ax.scatter(fr["x"][rock][order], fr["y"][rock][order], c=d[rock][order], s=3.0,
                   marker="s", linewidths=0, cmap="Greys", vmin=0.0, vmax=1.0)
        ax.scatter(fr["x"][~rock], fr["y"][~rock], c="#1f77b4", s=3.0, marker="s", linewidths=0)
        cr = fr["i_crack"].astype(int) > 0
        ax.set_title(f"{title}\n{100 * cr.mean():.0f}% cracked, {100 * (d >= 1).mean():.1f}% D = 1",
                     fontsize=8)
        ax.set_aspect("equal")
        ax.axis("off")
    e, s = sign * np.asarray(tab["strain"]), sign * np.asarray(tab["stress"])
    axs[n].plot(100 * e, s / 1e6, "k-")
    axs[n].set(xlabel="axial strain (%)", ylabel="axial stress (MPa)")
    return _save(fig, out)
