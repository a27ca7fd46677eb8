"""Speed against accuracy: run a deck over a grid of ``-var`` settings, measure cost and error.

A *scene* is a deck (and, where the stock LAMMPS SPH package can run the same scene, its stock
twin), a list of particle spacings, a list of method variants (``-var`` overrides such as
``kernel wendland`` or ``delta 0``) and an *error function* that turns the run's ``.dat`` table
into one relative error against the scene's analytic or experimental reference. Every run records
its wall time, LAMMPS's loop time, particle-steps per second, whether it finished (a failed run
keeps the last ERROR line of its log), and its error. ``bench/speed_accuracy.py`` drives this for
the benchmark scenes and charts error against cost; any later deck can add a scene.

    from cdsph import tradeoff
    runs = tradeoff.sweep(tradeoff.SCENES["hydrostatic"], workdir="tradeoff_runs")
    print(tradeoff.table(runs))
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

from . import contact, io, metrics, rock

ROOT = Path(__file__).resolve().parents[2]
BENCH = ROOT / "lammps-inputs" / "benchmarks"
QYS = ROOT / "lammps-inputs" / "qys"
A_DAM = 0.146                                  # dam-break column width (m), dam_break_scene.inc
W_UCS = 0.0762                                 # UCS sample width (m), ucs_scene.inc
MC_UCS = 2 * 50e6 * math.cos(math.radians(45)) / (1 - math.sin(math.radians(45)))  # 241.4 MPa


@dataclass
class Variant:
    """One method: a deck and its ``-var`` overrides. ``stock`` marks the stock LAMMPS twin."""

    name: str
    deck: str
    vars: dict = field(default_factory=dict)
    stock: bool = False


@dataclass
class Scene:
    name: str
    title: str
    folder: Path
    dxs: list[float]                    # default sweep, coarse to fine; each divides the
                                        # scene's lengths (else the body is cut short)
    fine: list[float]                   # added with fine=True
    variants: list[Variant]
    error: Callable                     # (output prefix, dx) -> relative error (signed)
    error_label: str
    reference: str                      # what the error is measured against
    common: dict = field(default_factory=dict)   # -var for every run (t_end ...)
    default_dx: float = 0.0             # the deck's default, marked on the chart
    self_reference: bool = False        # error() gives a value; the error is its change against
                                        # the finest run of the same method


@dataclass
class Run:
    scene: str
    variant: str
    stock: bool
    dx: float
    vars: dict
    ok: bool
    message: str
    wall: float                         # seconds, the whole lmp process
    loop: float                         # seconds, LAMMPS's loop times summed
    atoms: int
    steps: int
    psteps: float                       # particle-steps per second (loop time)
    error: float                        # signed relative error (nan if the run failed)
    value: float = float("nan")         # what error() returned (the metric itself)

    @property
    def abs_error(self) -> float:
        return abs(self.error)


# ---------------------------------------------------------------- error functions

def _dat(out: Path) -> io.Table:
    return io.read_dat(out.with_suffix(".dat"))


def _dam_front(out, dx):
    """RMS of the front against Koshizuka & Oka (1996) (raw, no time shift), Z < 4."""
    tab = _dat(out)
    return metrics.front_error(tab["time"], tab["front"], A_DAM).rms


def _hydro_bottom(out, dx):
    """Settled bottom-probe pressure against the exact compressible hydrostatic value."""
    tab = _dat(out)
    mean, _ = metrics.settled(tab["p_bottom"])
    return mean / tab.header_value("p_bottom") - 1


def _ucs_mc(out, dx):
    """Peak stress of the homogeneous sample against Mohr-Coulomb's 2 c cos(phi)/(1 - sin(phi))."""
    return rock.stress_strain(_dat(out)).ucs / MC_UCS - 1


def _slide_coulomb(out, dx):
    """Acceleration of the block against g (sin 60 - 0.2 cos 60)."""
    return contact.slide(_dat(out), 60.0, 0.2).acceleration_error


def _qys_peak(out, dx):
    """Peak of the monitor stress (sigma_h for a roof cave, smoothed over 4 ms as cdsph.qys
    does) during the excavation: the rise and drop of stage II."""
    from . import qys

    tab = _dat(out)
    st = qys.detect(tab["time"], qys.monitor_stress(tab, "roof"), tab["cave_p"], tab["cave_v"],
                    disp=tab["disp"])
    return st.s_peak


SCENES: dict[str, Scene] = {
    "dam_break": Scene(
        "dam_break", "Dam break (Koshizuka & Oka 1996)", BENCH,
        dxs=[A_DAM / 20, A_DAM / 30, A_DAM / 40], fine=[A_DAM / 60],
        variants=[Variant("ours wendland", "dam_break.in"),
                  Variant("ours cubic", "dam_break.in", {"kernel": "cubic"}),
                  Variant("ours no delta", "dam_break.in", {"delta": 0}),
                  Variant("stock taitwater", "dam_break_stock.in", stock=True)],
        error=_dam_front, error_label="front RMS against experiment",
        reference="Koshizuka & Oka (1996) front, Z < 4, no time shift",
        common={"t_end": 0.3}, default_dx=0.00365),
    "hydrostatic": Scene(
        "hydrostatic", "Hydrostatic column", BENCH,
        dxs=[1 / 10, 1 / 15, 1 / 20, 1 / 25], fine=[1 / 40],
        variants=[Variant("ours wendland", "hydrostatic.in"),
                  Variant("ours cubic", "hydrostatic.in", {"kernel": "cubic"}),
                  Variant("ours no delta", "hydrostatic.in", {"delta": 0}),
                  Variant("stock taitwater", "hydrostatic_stock.in", stock=True)],
        error=_hydro_bottom, error_label="bottom pressure error",
        reference="exact compressible hydrostatic pressure at the bottom probe",
        common={"t_end": 2.0}, default_dx=1 / 15),
    "ucs": Scene(
        "ucs", "Homogeneous UCS (Mohr-Coulomb)", BENCH,
        dxs=[W_UCS / 15, W_UCS / 20, W_UCS / 25], fine=[W_UCS / 38],
        variants=[Variant("ours cubic, art. stress", "ucs_homogeneous.in"),
                  Variant("ours wendland, art. stress", "ucs_homogeneous.in", {"kernel": "wendland"}),
                  Variant("ours cubic, no art. stress", "ucs_homogeneous.in", {"art_eps": 0})],
        error=_ucs_mc, error_label="UCS error",
        reference="Mohr-Coulomb UCS 2c cos(phi)/(1 - sin(phi)) = 241.4 MPa",
        default_dx=0.002),
    "sliding": Scene(
        "sliding", "Block sliding on a 60 deg plate (Coulomb)", BENCH,
        dxs=[0.1 / 5, 0.1 / 10, 0.1 / 14], fine=[0.1 / 20],
        variants=[Variant("ours cubic", "sliding_block.in"),
                  Variant("ours wendland", "sliding_block.in", {"kernel": "wendland"})],
        error=_slide_coulomb, error_label="acceleration error",
        reference="g (sin 60 - 0.2 cos 60) = 7.515 m/s2",
        default_dx=0.01),
    "qys": Scene(
        "qys", "QYS roof 45 deg: peak monitor stress to 0.2 s", QYS,
        dxs=[2.0, 1.4, 1.0], fine=[0.7],
        variants=[Variant("ours cubic", "qys_roof_45.in"),
                  Variant("ours wendland", "qys_roof_45.in", {"kernel": "wendland"})],
        error=_qys_peak, error_label="peak stress change against the finest run",
        reference="no analytic or measured value: the finest run of the sweep (self-convergence)",
        common={"t_end": 0.2, "t_dump": 1.0}, default_dx=1.0, self_reference=True),
}


# ---------------------------------------------------------------- running

def lammps_errors(logtext: str, output: str) -> list[str]:
    """LAMMPS's ERROR lines (they start the line), from the log first (``-screen none``), then
    from the output. Not: the echo of an input line that contains the word, or Open MPI's
    ORTE_ERROR_LOG (printed when a singleton calls MPI_Abort after a LAMMPS error)."""
    errs = [ln.strip() for ln in logtext.splitlines() if ln.startswith("ERROR")]
    if not errs:
        errs = [ln.strip() for ln in output.splitlines() if ln.startswith("ERROR")]
    return errs


lmp_binary = rock.lmp_binary


@dataclass
class Launch:
    """What one LAMMPS process left: exit status, its output, wall time, and its log's text."""

    rc: int
    output: str
    wall: float
    logtext: str
    errors: list[str]


def run_lammps(input_: str | Path, folder: str | Path, vars_: dict, log: Path, np_: int = 1,
               timeout: float | None = None, lmp: str | None = None) -> Launch:
    """Run ``lmp -in input_`` from ``folder`` (so that a deck's includes resolve) with ``-var``
    overrides, its log in ``log`` and no screen output, under mpirun for ``np_`` > 1. A start-up
    failure of Open MPI's singleton launcher (ORTE_ERROR_LOG before LAMMPS wrote a log, seen when
    several start at once) is the launcher's, not the run's: tried again, up to three times."""
    cmd = [lmp or lmp_binary(), "-log", str(log), "-screen", "none", "-in", str(input_)]
    for k, v in vars_.items():
        cmd += ["-var", k, str(v)]
    if np_ > 1:
        cmd = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(np_)] + cmd
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    for _ in range(3):
        t0 = time.perf_counter()
        try:
            p = subprocess.run(cmd, cwd=folder, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, timeout=timeout)
            rc, text = p.returncode, p.stdout
        except subprocess.TimeoutExpired:
            rc, text = -1, f"timed out after {timeout} s"
        wall = time.perf_counter() - t0
        if not ("ORTE_ERROR_LOG" in text and not log.exists()):
            break
    logtext = log.read_text(errors="replace") if log.exists() else ""
    return Launch(rc, text, wall, logtext, lammps_errors(logtext, text))


def run_one(scene: Scene, variant: Variant, dx: float, workdir: str | Path, np_: int = 1,
            extra: dict | None = None, timeout: float | None = None) -> Run:
    """Run one deck; a run LAMMPS stops (ERROR, NaN guard, lost atoms) is kept with its message."""
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    tag = re.sub(r"[^A-Za-z0-9]+", "_", f"{scene.name}_{variant.name}_{dx:.6g}").strip("_")
    out = workdir / tag
    log = workdir / f"{tag}.log"
    vars_ = {**scene.common, **variant.vars, **(extra or {}), "dx": dx, "out": out}
    run = run_lammps(variant.deck, scene.folder, vars_, log, np_=np_, timeout=timeout)
    rc, text, wall, errs = run.rc, run.output, run.wall, run.errors
    message = errs[-1] if errs else ("" if rc == 0 else text.strip()[-300:])
    lg = io.read_log(log) if log.exists() else None
    loop = sum(lg.loop_times) if lg else float("nan")
    atoms = lg.atoms[-1] if lg and lg.atoms else 0
    steps = sum(lg.steps) if lg else 0
    psteps = lg.particle_steps_per_second() if lg else float("nan")
    ok = rc == 0 and not errs
    error = value = float("nan")
    if ok:
        try:
            value = float(scene.error(out, dx))
            error = value
            if not math.isfinite(error):
                ok, message = False, "error function gave a non-finite value"
        except Exception as exc:                        # noqa: BLE001 (reported, not hidden)
            ok, message = False, f"could not evaluate: {exc}"
    return Run(scene.name, variant.name, variant.stock, float(dx),
               {k: str(v) for k, v in vars_.items() if k != "out"}, ok, message, wall, loop,
               atoms, steps, psteps, error, value)


def self_reference(runs: list[Run]) -> list[Run]:
    """Errors of a self-referenced scene: each run's value against the finest finished run of
    its method (whose error is then 0 by construction)."""
    for name in {r.variant for r in runs}:
        ok = [r for r in runs if r.variant == name and r.ok]
        if not ok:
            continue
        ref = min(ok, key=lambda r: r.dx)
        for r in ok:
            r.error = r.value / ref.value - 1
    return runs


def sweep(scene: Scene, workdir: str | Path, fine: bool = False, jobs: int = 1, np_: int = 1,
          variants: list[str] | None = None, dxs: list[float] | None = None,
          progress: Callable[[Run], None] | None = None) -> list[Run]:
    """Every variant at every spacing. ``jobs`` > 1 runs that many decks at once (each on
    ``np_`` ranks): faster, but all costs are then measured on a shared machine."""
    dxs = list(dxs or (scene.dxs + (scene.fine if fine else [])))
    vs = [v for v in scene.variants if variants is None or v.name in variants]
    tasks = [(v, dx) for dx in dxs for v in vs]

    def one(task):
        r = run_one(scene, task[0], task[1], workdir, np_=np_)
        if progress:
            progress(r)
        return r

    if jobs <= 1:
        runs = [one(t) for t in tasks]
    else:
        with ThreadPoolExecutor(max_workers=jobs) as ex:
            runs = list(ex.map(one, tasks))
    return self_reference(runs) if scene.self_reference else runs


def converged_dx(runs: list[Run], variant: str, tol: float) -> float | None:
    """Coarsest dx whose error differs from the next finer run's by less than ``tol`` (absolute,
    in the error's own relative units) and from every finer run's too."""
    rs = sorted((r for r in runs if r.variant == variant and r.ok), key=lambda r: -r.dx)
    for i, r in enumerate(rs[:-1]):
        if all(abs(r.error - q.error) < tol for q in rs[i + 1:]):
            return r.dx
    return None


def ratios(runs: list[Run]) -> list[tuple[float, str, float, float]]:
    """(dx, variant, speed ours/stock, |error| ours/stock) at each spacing with a stock run."""
    out = []
    for dx in sorted({r.dx for r in runs}):
        st = [r for r in runs if r.dx == dx and r.stock and r.ok]
        if not st:
            continue
        s = st[0]
        for r in runs:
            if r.dx == dx and not r.stock and r.ok:
                out.append((dx, r.variant, r.psteps / s.psteps,
                            r.abs_error / s.abs_error if s.abs_error > 0 else float("inf")))
    return out


def table(runs: list[Run]) -> str:
    """Markdown table of a sweep."""
    rows = ["| method | dx (m) | particles | steps | particle-steps/s | wall (s) | error | status |",
            "|---|---|---|---|---|---|---|---|"]
    for r in runs:
        err = f"{100 * r.error:+.2f}%" if r.ok else "-"
        st = "ok" if r.ok else "FAILED: " + r.message.replace("|", "/")[:90]
        rows.append(f"| {r.variant} | {r.dx:.4g} | {r.atoms} | {r.steps} | {r.psteps:.3g} | "
                    f"{r.wall:.1f} | {err} | {st} |")
    return "\n".join(rows)


def save(runs: list[Run], path: str | Path) -> Path:
    path = Path(path)
    old = json.loads(path.read_text()) if path.exists() else {}
    for name in {r.scene for r in runs}:
        old[name] = [asdict(r) for r in runs if r.scene == name]
    path.write_text(json.dumps(old, indent=1, default=float))
    return path


def load(path: str | Path, scene: str) -> list[Run]:
    return [Run(**d) for d in json.loads(Path(path).read_text())[scene]]


def plot(scene: Scene, runs: list[Run], out: str | Path) -> Path:
    """Error against cost (wall seconds per run, log-log), one line per method, dx labelled,
    failed runs drawn as crosses on the top edge."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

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
    from matplotlib.ticker import NullFormatter

    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("wall time of the run on 1 core (s)")
    ax.set_ylabel(f"|{scene.error_label}|")
    ax.set_title(f"{scene.title}\nlabels: dx (m), * = deck default; x on top = run failed",
                 fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = Path(out)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out

