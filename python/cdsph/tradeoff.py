"""Speed against accuracy: run a deck over a grid of ``-var`` settings, measure cost and error.

A *scene* is a deck (and, where the stock LAMMPS SPH package can run the same scene, its stock
twin), a list of particle spacings, a list of method variants (``-var`` overrides such as
``kernel wendland`` or ``delta 0``) and an *error function* that turns the run's ``.dat`` table
into one relative error against the scene's analytic or experimental reference. Every run records
its wall time, LAMMPS's loop time, particle-steps per second, whether it finished (a failed run
keeps the last ERROR line of its log), and its error. ``bench/speed_accuracy.py`` drives this for
the benchmark scenes and charts error against cost (cdsph.plots.error_cost); any later deck can
add a scene.

    from cdsph import tradeoff
    runs = tradeoff.sweep(tradeoff.SCENES["hydrostatic"], workdir="tradeoff_runs")
    print(tradeoff.table(runs))
"""

from __future__ import annotations

import json
import math
import re
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

from . import contact, io, launch, metrics, physics, rock

BENCH = launch.BENCH
QYS = launch.QYS
A_DAM = 0.146                                  # dam-break column width (m), dam_break_scene.inc
W_UCS = 0.0762                                 # UCS sample width (m), ucs_scene.inc
MC_UCS = physics.mohr_coulomb_ucs(50e6, 45.0)    # 241.4 MPa, ucs_homogeneous.in's strengths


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

def run_one(scene: Scene, variant: Variant, dx: float, workdir: str | Path, np_: int = 1,
            extra: dict | None = None, timeout: float | None = None) -> Run:
    """Run one deck; a run LAMMPS stops (ERROR, NaN guard, lost atoms) is kept with its message."""
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    tag = re.sub(r"[^A-Za-z0-9]+", "_", f"{scene.name}_{variant.name}_{dx:.6g}").strip("_")
    out = workdir / tag
    log = workdir / f"{tag}.log"
    vars_ = {**scene.common, **variant.vars, **(extra or {}), "dx": dx, "out": out}
    run = launch.run(variant.deck, scene.folder, vars_, log, np_=np_, timeout=timeout)
    ok, message = run.ok, run.message
    lg = io.read_log(log) if log.exists() else None
    loop = sum(lg.loop_times) if lg else float("nan")
    atoms = lg.atoms[-1] if lg and lg.atoms else 0
    steps = sum(lg.steps) if lg else 0
    psteps = lg.particle_steps_per_second() if lg else float("nan")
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
               {k: str(v) for k, v in vars_.items() if k != "out"}, ok, message, run.wall, loop,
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
