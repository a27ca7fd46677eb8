"""Command-line entry point: ``cdsph <command> ...``."""

from __future__ import annotations

import argparse
import sys

from . import io, metrics


def _dam_break(args) -> int:
    from . import plots

    ours = io.read_dat(args.dat)
    a = args.a
    e = metrics.front_error(ours["time"], ours["front"], a)
    print(f"dam break {args.dat}: front vs Koshizuka & Oka (1996) over {e.npoints} points: "
          f"RMS {100 * e.rms:.2f}%; best time shift T0 = {e.shift:+.3f} gives {100 * e.rms_shifted:.2f}%")
    stock = None
    if args.stock:
        stock = io.read_dat(args.stock)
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

    ours = io.read_dat(args.dat)
    tabs = [(ours, args.dat)]
    stock = io.read_dat(args.stock) if args.stock else None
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
    print(f"{args.log}: {sum(lg.steps)} steps, {lg.atoms[-1] if lg.atoms else 0} atoms, "
          f"loop time {sum(lg.loop_times):.3f} s, {lg.particle_steps_per_second():.4g} particle-steps/s")
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="cdsph", description="CDSPH for LAMMPS post-processing")
    sub = p.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("dam-break", help="front against experiment, optional plot")
    d.add_argument("dat")
    d.add_argument("--stock", help="the stock run's .dat")
    d.add_argument("--a", type=float, default=0.146, help="column width a (m)")
    d.add_argument("-o", "--output", help="PNG to write")
    d.add_argument("--final-dump", nargs="*", help="final dumps: count water outside the tank")
    d.set_defaults(func=_dam_break)
    h = sub.add_parser("hydrostatic", help="settled probe pressures against the exact values")
    h.add_argument("dat")
    h.add_argument("--stock")
    h.add_argument("-o", "--output")
    h.set_defaults(func=_hydrostatic)
    lg = sub.add_parser("log", help="particle-steps per second of a LAMMPS log")
    lg.add_argument("log")
    lg.set_defaults(func=_log)
    args = p.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
