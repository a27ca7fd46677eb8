"""Command-line entry point: ``cdsph <command> ...`` (``python -m cdsph.qys`` runs it too).

Input that is not what a command expects (a missing, empty or other file, a LAMMPS run that
failed) ends the command with one line, ``<prog> <command>: <what was expected, what was
found>``, and exit status 2 (1 for a failed LAMMPS run, with its ERROR line); warnings (a file
read up to its last complete row) are one line too.
"""

from __future__ import annotations

import argparse
import re
import sys
import warnings
from pathlib import Path

import numpy as np

from . import __version__, io, launch, metrics, sweep

# the columns each command reads, for the message when a table lacks them
COLUMNS = {
    "dam-break": ("a dam-break table", ("time", "front")),
    "hydrostatic": ("a hydrostatic table", ("p_bottom", "p_mid")),
    "ucs": ("a UCS table", ("strain", "stress", "cracks_tensile", "cracks_shear")),
    "plate": ("an oscillating-plate table", ("time", "tip_y")),
    "slide": ("a sliding-block table", ("time", "s_block", "v_block")),
    "drop": ("a drop table", ("time", "y_cm", "v_cm", "ke", "pe")),
    "hydrofrac": ("a UCS table", ("strain", "stress", "cracks_tensile", "cracks_shear")),
    "flume": ("an impulse-wave table", ("time", "v_block", "tongue_height", "tongue_x")),
}


def _table(path, cmd: str) -> io.Table:
    """The table of ``path`` with the columns command ``cmd`` reads (MissingError otherwise)."""
    what, cols = COLUMNS[cmd]
    return io.read_dat(path).require(cols, what)


class _HelpFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """--help with each option's default, where it has one (not None, off or an empty list)."""

    def _get_help_string(self, action):
        d = action.default
        if action.required or d is None or d is False or (isinstance(d, list) and not d):
            return action.help
        return super()._get_help_string(action)


class _Parser(argparse.ArgumentParser):
    """The parser of cdsph and of each of its commands (the subparsers take the parent's class):
    --help shows the defaults."""

    def __init__(self, *args, **kw):
        kw.setdefault("formatter_class", _HelpFormatter)
        super().__init__(*args, **kw)


def _dam_break(args) -> int:
    from . import plots

    ours = _table(args.dat, "dam-break")
    a = args.a
    e = metrics.front_error(ours["time"], ours["front"], a)
    print(f"dam break {args.dat}: front vs Koshizuka & Oka (1996) over {e.npoints} points: "
          f"RMS {100 * e.rms:.2f}%; best time shift T0 = {e.shift:+.3f} gives {100 * e.rms_shifted:.2f}%")
    stock = None
    if args.stock:
        stock = _table(args.stock, "dam-break")
        s = metrics.front_error(stock["time"], stock["front"], a)
        print(f"stock     {args.stock}: RMS {100 * s.rms:.2f}%; shifted {100 * s.rms_shifted:.2f}%")
    for dump in args.final_dump or []:
        fr = io.read_dump(dump)[-1]
        w = fr["type"] == 1
        x, y = fr["x"][w], fr["y"][w]
        out = int(((x <= 0) | (x >= 4 * a) | (y <= 0) | (y >= 3 * a)).sum())
        print(f"{dump}: {int(w.sum())} water particles, {out} outside the tank 4a x 3a")
    if args.output:
        print("wrote", plots.dam_break(ours, a, args.output, stock))
    return 0


def _hydrostatic(args) -> int:
    from . import plots

    ours = _table(args.dat, "hydrostatic")
    tabs = [(ours, args.dat)]
    stock = _table(args.stock, "hydrostatic") if args.stock else None
    if stock is not None:
        tabs.append((stock, args.stock))
    for tab, name in tabs:
        pb, pm = tab.header_value("p_bottom"), tab.header_value("p_mid")
        mb, sb = metrics.settled(tab["p_bottom"])
        mm, sm = metrics.settled(tab["p_mid"])
        print(f"hydrostatic {name}: p_bottom {mb:.1f} Pa ({100 * (mb / pb - 1):+.2f}% of {pb:.1f}, "
              f"std {sb:.1f}), p_mid {mm:.1f} Pa ({100 * (mm / pm - 1):+.2f}% of {pm:.1f}, std {sm:.1f})")
    if args.output:
        print("wrote", plots.hydrostatic(ours, args.output, stock))
    return 0


def _log(args) -> int:
    lg = io.read_log(args.log)
    if not lg.loop_times:
        raise io.CdsphInputError(f"{args.log}: expected a finished run (a 'Loop time of ...' "
                                 "line), found none (a run in progress, or stopped by an error?)")
    print(f"{args.log}: {sum(lg.steps)} steps, {lg.atoms[-1] if lg.atoms else 0} atoms, "
          f"loop time {sum(lg.loop_times):.3f} s, {lg.particle_steps_per_second():.4g} particle-steps/s")
    return 0


def _ucs(args) -> int:
    from . import rock

    tabs = [_table(f, "ucs") for f in args.dat]
    for f, tab in zip(args.dat, tabs):
        r = rock.stress_strain(tab)
        lo, hi = r.window
        print(f"ucs {f}: UCS {r.ucs / 1e6:.4g} MPa at strain {100 * r.strain_at_peak:.4g}%; "
              f"apparent modulus {r.modulus / 1e9:.4g} GPa (slope over {lo:g}-{hi:g} of the peak, "
              f"{r.npoints} points); cracks at peak {r.cracks_at_peak[0]} tensile "
              f"{r.cracks_at_peak[1]} shear, at the end {r.cracks_tensile} tensile "
              f"{r.cracks_shear} shear; stress drop after the peak {100 * r.post_peak_drop:.0f}%")
    if args.output:
        from . import plots

        print("wrote", plots.stress_strain(tabs, args.output, labels=args.dat))
    return 0


def _plate(args) -> int:
    from . import rock

    tabs = [_table(f, "plate") for f in args.dat]
    for f, tab in zip(args.dat, tabs):
        T = tab.header_value("period")
        o = rock.oscillation(tab["time"], tab["tip_y"])
        print(f"plate {f}: period {o.period:.5g} s over {o.nperiods:.1f} periods, "
              f"{100 * (o.period / T - 1):+.2f}% of thin-plate theory {T:.5g} s; tip amplitude "
              f"{1e3 * o.amplitude:.3g} mm; last/first swing {o.decay:.3f}")
    if args.output:
        from . import plots

        print("wrote", plots.plate(tabs, args.output, labels=args.dat,
                                   period=tabs[0].header_value("period")))
    return 0


def _calibrate(args) -> int:
    from . import calibration

    if not Path(args.deck).is_file():
        raise io.CdsphInputError(f"--deck {args.deck}: no such file (expected a UCS deck, e.g. "
                                 "lammps-inputs/benchmarks/ucs_intact.in)")
    extra = dict(args.var)
    cal = calibration.calibrate(args.deck, args.target_modulus, args.target_ucs, args.workdir,
                                E0=args.E0, c0=args.c0, sigt0=args.sigt0, phi=args.phi,
                                tol=args.tol, max_iter=args.max_iter, extra=extra, np_=args.np,
                                metric=args.metric, progress=not args.no_progress)
    print(f"calibrated {args.deck} in {cal.iterations} runs ({'converged' if cal.converged else 'NOT converged'}): "
          f"E = {cal.E:.6g} Pa, c = {cal.c:.6g} Pa, sigma_t = {cal.sigt:.6g} Pa, phi = {cal.phi:g} deg "
          f"-> apparent modulus {cal.modulus:.5g} Pa ({100 * cal.modulus_error:+.2f}%), "
          f"UCS {cal.ucs:.5g} Pa ({100 * cal.ucs_error:+.2f}%)")
    print(f"  use: -var E {cal.E:.6g} -var c {cal.c:.6g} -var sigt {cal.sigt:.6g}")
    if args.json:
        print("wrote", calibration.write_calibration(cal, args.json))
    return 0 if cal.converged else 1


def _slide(args) -> int:
    from . import contact

    tabs = [_table(f, "slide") for f in args.dat]
    for f, tab in zip(args.dat, tabs):
        a = contact.coulomb_acceleration(args.angle, args.mu)
        if a <= 0.0:
            st = contact.stick(tab)
            print(f"slide {f}: sticks (tan {args.angle:g} <= mu {args.mu:g}): total slip "
                  f"{1e3 * st.travel:.3g} mm, after {st.t_settle:g} s {1e6 * st.late_travel:.3g} um, "
                  f"max speed {1e3 * st.late_speed:.3g} mm/s")
            continue
        s = contact.slide(tab, args.angle, args.mu)
        print(f"slide {f}: acceleration {s.acceleration:.5g} m/s2 ({100 * s.acceleration_error:+.2f}% "
              f"of Coulomb {s.analytic:.5g}); max |v - a t|/(a t) {100 * s.max_rel_error:.2f}% "
              f"after {s.t_min:g} s; travel {s.travel:.4g} m")
    if args.output and contact.coulomb_acceleration(args.angle, args.mu) > 0:
        from . import plots

        print("wrote", plots.slide(tabs, args.output, args.angle, args.mu, labels=args.dat))
    return 0


def _drop(args) -> int:
    from . import contact

    tab = _table(args.dat, "drop")
    r = contact.rebound(tab)
    print(f"drop {args.dat}: apex {1e3 * r.apex:.4g} mm of {1e3 * r.drop:.4g} mm, restitution "
          f"{r.restitution:.4f}; (ke + pe) never above its start by more than "
          f"{r.energy_max_gain:.2g}")
    if args.zeta is not None:
        ref = contact.restitution_linear_dashpot(args.zeta)
        print(f"  linear spring-dashpot (no pull) at zeta {args.zeta:g}: {ref:.4f} "
              f"({100 * (r.restitution / ref - 1):+.2f}%)")
    if args.output:
        from . import plots

        print("wrote", plots.drop(tab, args.output))
    return 0


def _hydrofrac(args) -> int:
    from . import fsi

    tables, n_rock, frames = {}, {}, {}
    for path in args.dat:
        tab = _table(path, "hydrofrac")
        key = _hydrofrac_key(path, tab)
        tables[key] = tab
        dump = Path(path).with_suffix(".dump")
        if dump.exists():
            frames[key] = io.read_dump(dump)[-1]
            n_rock[key] = fsi.rock_count(frames[key])
    res = fsi.ucs_against_dip(tables, n_rock if len(n_rock) == len(tables) else None)
    for k, v in res["strength"].items():
        paper = fsi.PAPER_UCS.get(k)
        ref = f"  paper {paper / 1e6:.2f} MPa ({paper / fsi.PAPER_UCS['intact']:.0%})" if paper else ""
        line = (f"{str(k):>7}: first peak {v.ucs / 1e6:6.2f} MPa = {res['ratio'][k]:5.1%} at strain "
                f"{v.strain_at_peak:.5f}")
        if "damage" in res:
            d = res["damage"][k]
            line += (f"; damage onset ({fsi.DAMAGE_FRACTION:.0%} cracked) {d.ucs / 1e6:6.2f} MPa = "
                     f"{res['damage_ratio'][k]:5.1%}")
        print(line + ref)
    if args.output:
        from . import plots

        print("wrote", plots.ucs_dip(res, args.output))
    if args.cracks:
        from . import plots

        print("wrote", plots.crack_pattern({f"hydrofrac_{k}": f for k, f in frames.items()}, args.cracks))
    return 0


def _hydrofrac_key(path, tab: io.Table):
    """'intact' or the dip (deg) of a hydrofrac run: from the label its deck writes first in the
    header ('# hydrofrac_60: ...'), else from the file name hydrofrac_<dip>.dat."""
    for text in tab.header[:1] + [Path(path).stem]:
        m = re.search(r"hydrofrac_(intact|\d+)\b", text)
        if m:
            return "intact" if m.group(1) == "intact" else int(m.group(1))
    raise io.CdsphInputError(f"{path}: expected a hydrofrac run (a header label hydrofrac_<dip> "
                             "or hydrofrac_intact, or such a file name), found neither")


def _flume(args) -> int:
    from . import fsi

    tab = _table(args.dat, "flume")
    s_front = args.drop / np.sin(np.radians(args.angle))
    f = fsi.flume(tab, s_front, args.angle, args.mu)
    print(f"block on the plate: a = {f.accel:.4f} m/s2 (Coulomb {f.accel_coulomb:.4f}, "
          f"{f.accel / f.accel_coulomb - 1:+.2%}), max |v - at|/(at) = {f.slide_max_rel_err:.2%} "
          f"until the water (t = {f.t_entry:.3f} s, v = {f.v_entry:.3f} m/s)")
    print(f"after entry: along-slope acceleration {f.decel_after:.3f} m/s2 over 0.05 s; tongue "
          f"highest {f.tongue_max:.4f} m above the still water at x = {f.tongue_x_at_max:.3f} m, "
          f"t = {f.t_tongue_max:.3f} s")
    if args.output:
        from . import plots

        dump = Path(args.dat).with_suffix(".dump")
        frames = io.read_dump(dump) if dump.exists() else []
        m = re.search(r"dt = ([0-9.eE+-]+) s", Path(args.dat).read_text())
        print("wrote", plots.flume(tab, frames, args.output, s_front, args.angle, args.mu,
                                   times=args.times, dt=float(m.group(1)) if m else None))
    return 0


def _eps_plot(args) -> int:
    from . import plots

    print("wrote", plots.eps_contours(io.read_dump(args.dump)[-1], args.output))
    return 0


def _vtk(args) -> int:
    from . import vtk

    print("wrote", vtk.write(args.dump, args.output, dt=args.dt))
    return 0


def _qys(args) -> int:
    from . import qys
    from .report import qys_report

    path = qys_report(args.dat, args.outdir, figures=not args.no_plots, command=args.command,
                      wall=args.wall)
    for r in qys.rank([qys.analyse(d) for d in args.dat]):
        s = r.stages
        print(f"{r.name}: stage {'I II III IV'.split()[s.stage - 1]}"
              + (f", overall inrush from {s.t_IV:.3f} s" if s.t_IV is not None else
                 ", no turn to overall inrush")
              + f"; PP {s.v_PP:.2f} m/s at {s.t_PP:.3f} s; max displacement {r.disp_max:.3f} m; "
              f"cracks {r.cracks_tensile} tensile, {r.cracks_shear} shear")
    print("wrote", path)
    return 0


def _sweep(args) -> int:
    return sweep.main(args, prog=args.prog)


def build_parser(prog: str = "cdsph") -> argparse.ArgumentParser:
    """The parser of ``cdsph`` and its commands (``prog``: see ``main``)."""
    p = _Parser(prog=prog, description="CDSPH for LAMMPS post-processing: read the decks' "
                "tables, logs and dumps, compare them with references, run sweeps and calibrations")
    p.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = p.add_subparsers(dest="cmd", required=True, metavar="COMMAND")
    d = sub.add_parser("dam-break", help="front against experiment, optional plot")
    d.add_argument("dat", help="the run's .dat (dam_break.in: time front height)")
    d.add_argument("--stock", help="the stock run's .dat (dam_break_stock.in), shown beside it")
    d.add_argument("--a", type=float, default=0.146, help="column width a (m)")
    d.add_argument("-o", "--output", help="PNG to write")
    d.add_argument("--final-dump", nargs="*", help="final dumps: count water outside the tank")
    d.set_defaults(func=_dam_break)
    h = sub.add_parser("hydrostatic", help="settled probe pressures against the exact values")
    h.add_argument("dat", help="the run's .dat (hydrostatic.in: time p_bottom p_mid ...)")
    h.add_argument("--stock", help="the stock run's .dat (hydrostatic_stock.in), shown beside it")
    h.add_argument("-o", "--output", help="PNG of the probe pressures to write")
    h.set_defaults(func=_hydrostatic)
    lg = sub.add_parser("log", help="particle-steps per second of a LAMMPS log")
    lg.add_argument("log", help="a LAMMPS log (log.lammps) with at least one finished run")
    lg.set_defaults(func=_log)
    u = sub.add_parser("ucs", help="UCS, apparent modulus and crack counts of UCS tables")
    u.add_argument("dat", nargs="+", help="UCS tables (ucs_*.in, hydrofrac_*.in: time strain stress "
                   "cracks_tensile cracks_shear ...)")
    u.add_argument("-o", "--output", help="PNG of the stress-strain and crack curves")
    u.set_defaults(func=_ucs)
    pl = sub.add_parser("plate", help="period of the oscillating plate against thin-plate theory")
    pl.add_argument("dat", nargs="+", help="oscillating_plate.in tables (time tip_y ..., the "
                    "theory's period in the header)")
    pl.add_argument("-o", "--output", help="PNG of the tip displacement to write")
    pl.set_defaults(func=_plate)
    sl = sub.add_parser("slide", help="sliding block against Coulomb's law (or the stick case)")
    sl.add_argument("dat", nargs="+", help="sliding_block*.in tables (time s_block v_block)")
    sl.add_argument("--angle", type=float, default=60.0, help="slope angle of the runs (deg)")
    sl.add_argument("--mu", type=float, default=0.2, help="friction coefficient of the runs")
    sl.add_argument("-o", "--output", help="PNG of v against Coulomb's a t to write")
    sl.set_defaults(func=_slide)
    dr = sub.add_parser("drop", help="rebound and energy of drop_block.in")
    dr.add_argument("dat", help="drop_block.in's table (time y_cm v_cm ke pe)")
    dr.add_argument("--zeta", type=float, help="damping of the run: compare with the spring-dashpot")
    dr.add_argument("-o", "--output", help="PNG of height and energy to write")
    dr.set_defaults(func=_drop)
    hf = sub.add_parser("hydrofrac", help="UCS against bedding dip of the hydrofrac decks")
    hf.add_argument("dat", nargs="+", help="hydrofrac_intact.dat hydrofrac_<dip>.dat ...")
    hf.add_argument("-o", "--output", help="PNG of UCS against dip")
    hf.add_argument("--cracks", help="PNG of the final crack patterns (from the .dump beside each .dat)")
    hf.set_defaults(func=_hydrofrac)
    fl = sub.add_parser("flume", help="impulse wave: block against Coulomb, tongue, snapshots")
    fl.add_argument("dat", help="impulse_wave.in's table (the .dump beside it for snapshots)")
    fl.add_argument("--drop", type=float, default=0.45, help="block height above the water (m)")
    fl.add_argument("--angle", type=float, default=60.0, help="slope angle of the run (deg)")
    fl.add_argument("--mu", type=float, default=0.2, help="friction coefficient of the run")
    fl.add_argument("--times", type=float, nargs="*", default=[0.3, 0.4, 0.5, 0.6, 0.7, 0.8],
                    help="times of the snapshots (s)")
    fl.add_argument("-o", "--output", help="PNG of the block, the tongue and the snapshots")
    fl.set_defaults(func=_flume)
    ep = sub.add_parser("eps-plot", help="picture of what eps_contours.in selected (its dump)")
    ep.add_argument("dump", help="eps_contours.in's dump")
    ep.add_argument("-o", "--output", required=True, help="PNG to write")
    ep.set_defaults(func=_eps_plot)
    vt = sub.add_parser("vtk", help="XML VTK files of a dump for ParaView: a .vtu per frame with "
                        "every per-atom column, and a .pvd time series")
    vt.add_argument("dump", help="a LAMMPS text dump (a deck's <out>.dump)")
    vt.add_argument("-o", "--output", required=True,
                    help="folder to write <stem>_<frame>.vtu and <stem>.pvd into")
    vt.add_argument("--dt", type=float, help="time step (s): the .pvd's times are step x dt for "
                    "a dump without ITEM: TIME (-var dump_time 1 writes it)")
    vt.set_defaults(func=_vtk)
    q = sub.add_parser("qys", help="QYS tunnel report: stages, turning points, risk, figures")
    q.add_argument("dat", nargs="+", help="QYS runs' .dat (side and dip from the header; the "
                   ".dump beside each for pictures)")
    q.add_argument("-o", "--outdir", default="qys_report", help="folder of report.md, "
                   "results.json and the figures")
    q.add_argument("--no-plots", action="store_true", help="the report without figures")
    q.add_argument("--command", help="command that made the runs (written into the report)")
    q.add_argument("--wall", type=float, help="its wall time (s)")
    q.set_defaults(func=_qys)
    sw = sub.add_parser("sweep", help="run QYS scenarios under one mpirun (mpi4py groups), "
                        "then the report: mpirun -np N cdsph sweep ...")
    sweep.add_arguments(sw)
    sw.set_defaults(func=_sweep, prog=prog)
    c = sub.add_parser("calibrate", help="E and strength factor that give a target modulus and UCS")
    c.add_argument("--deck", required=True, help="a UCS deck, e.g. lammps-inputs/benchmarks/ucs_intact.in")
    c.add_argument("--target-modulus", type=float, default=6.12e9, help="Pa (paper: 6.12e9)")
    c.add_argument("--target-ucs", type=float, default=17.6e6, help="Pa (paper: 17.6e6)")
    c.add_argument("--E0", type=float, default=6.0e9, help="starting Young's modulus (Table 1)")
    c.add_argument("--c0", type=float, default=50.0e6, help="Table 1 cohesion, scaled")
    c.add_argument("--sigt0", type=float, default=23.0e6, help="Table 1 tensile strength, scaled")
    c.add_argument("--phi", type=float, default=45.0, help="friction angle, kept (deg)")
    c.add_argument("--tol", type=float, default=0.01, help="relative tolerance on both targets")
    c.add_argument("--max-iter", type=int, default=8, help="runs at most")
    c.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    c.add_argument("--var", action="append", type=launch.name_value, default=[],
                   metavar="NAME=VALUE", help="extra -var NAME VALUE for the deck (e.g. dx=0.001)")
    c.add_argument("--metric", choices=["max", "first-peak"], default="max",
                   help="max: largest stress, modulus over 20-60%% of it, output every 1e-6 s "
                        "(the brittle decks); first-peak: issue 15's first peak and 20-50%% modulus "
                        "at the deck's own output interval")
    c.add_argument("--workdir", default="calibration", help="folder of the runs (iter<k>/)")
    c.add_argument("--json", help="write the result here")
    c.add_argument("--no-progress", action="store_true", help="no progress bar")
    c.set_defaults(func=_calibrate)
    return p


def main(argv=None, prog: str = "cdsph") -> int:
    """``cdsph <command> ...``; ``prog``: the name the command was started by (``python -m
    cdsph.qys`` runs this too), for the usage and for the command the sweep's report records.
    Bad input ends it with one line and exit status 2, a failed LAMMPS run with its ERROR line
    and status 1 (see the module docstring)."""
    p = build_parser(prog)
    args = p.parse_args(argv)
    name = f"{prog} {args.cmd}"
    with warnings.catch_warnings():
        warnings.showwarning = lambda msg, *a, **k: print(f"{name}: warning: {msg}",
                                                           file=sys.stderr)
        try:
            return args.func(args)
        except (io.CdsphInputError, launch.LammpsError, OSError) as e:
            p.exit(1 if isinstance(e, launch.LammpsError) else 2, f"{name}: {_one_line(e)}\n")


def _one_line(e: Exception) -> str:
    """What went wrong, in one line: a LAMMPS run's ERROR line and its log, an OS error's file."""
    if isinstance(e, launch.LammpsError):
        r = e.result
        why = e.error or str(e).splitlines()[0]
        return f"{why.removeprefix('LAMMPS failed: ')} (LAMMPS run, log: {r.log})"
    if isinstance(e, OSError) and e.filename:
        return f"{e.filename}: {e.strerror}"
    return " ".join(str(e).split())


if __name__ == "__main__":
    sys.exit(main())
