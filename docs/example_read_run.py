"""Load a CDSPH run, plot it, and open it in OVITO: an example of the cdsph Python package.

Every deck writes a table ``<out>.dat`` (columns named in its last comment line) and a particle
dump ``<out>.dump`` (docs/decks.md#the-particle-dump). Run one, e.g. the sliding block (about
2 s on one core):

    mkdir -p runs && cd lammps-inputs/benchmarks
    ../../build/lmp -in sliding_block.in -var out ../../runs/slide
    cd ../..
    .venv/bin/python docs/example_read_run.py runs/slide -o runs/slide.png

It prints what the run holds and writes one figure: each column of the table against time, and
the particles of the dump's last frame coloured by their von Mises stress (``sigma_vm``), drawn
at their ``radius``. The same dump through MDAnalysis: ``cdsph.io.universe(dump, extra=[...])``
(below).

OVITO: open ``<out>.dump`` as it is (File > Load File; OVITO detects a LAMMPS text dump). The
``radius`` column sets the particle size, every other column becomes a particle property: colour
by stress with the Color coding modifier on ``sigma_vm`` (or ``pressure``, ``damage``,
``i_crack``), and play the frames with the animation slider. Run the deck with ``-var dump_time 1``
to give each frame its time (OVITO's ``Time`` attribute). From OVITO's Python module (the
``ovito`` package, not installed by scripts/setup.sh):

    from ovito.io import import_file
    pipeline = import_file("runs/slide.dump")
    data = pipeline.compute(pipeline.source.num_frames - 1)
    print(data.particles["sigma_vm"][:5])

ParaView: ``cdsph vtk runs/slide.dump -o runs/vtk`` writes a .vtu per frame and a .pvd series.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from cdsph import io  # noqa: E402


def load(prefix: str | Path):
    """The run's table and the frames of its dump (``<prefix>.dat``, ``<prefix>.dump``)."""
    prefix = Path(prefix)
    table = io.read_dat(prefix.with_name(prefix.name + ".dat"))
    frames = io.read_dump(prefix.with_name(prefix.name + ".dump"))
    return table, frames


def plot(table, frame, path: str | Path) -> Path:
    """Each column of ``table`` against time (left) and the particles of ``frame`` coloured by
    von Mises stress (right); written to ``path``."""
    cols = [c for c in table.names if c != "time"]
    fig = plt.figure(figsize=(10, 1.6 + 1.4 * len(cols)), layout="constrained")
    left, right = fig.subfigures(1, 2, width_ratios=[1, 1.2])
    axes = np.atleast_1d(left.subplots(len(cols), 1, sharex=True))
    for ax, c in zip(axes, cols):
        ax.plot(table["time"], table[c])
        ax.set_ylabel(c)
    axes[-1].set_xlabel("time (s)")
    ax = right.subplots()
    x, y = frame["x"], frame["y"]
    # marker area in points^2 from the radius in metres, at the axes' scale
    span = max(np.ptp(x), np.ptp(y), 1e-12)
    size = (frame["radius"] / span * 300.0) ** 2 if "radius" in frame.data else 4.0
    sc = ax.scatter(x, y, c=frame["sigma_vm"], s=size, cmap="viridis", linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"step {frame.step}: {len(x)} particles")
    right.colorbar(sc, ax=ax, label="von Mises stress sigma_vm (Pa)")
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Load a CDSPH run's .dat and .dump, print what they "
                                 "hold, plot them")
    ap.add_argument("prefix", help="the run's out prefix (reads PREFIX.dat and PREFIX.dump)")
    ap.add_argument("-o", "--output", default="run.png", help="figure to write")
    args = ap.parse_args(argv)
    table, frames = load(args.prefix)
    last = frames[-1]
    print(f"table: {table.nrows} rows, columns {' '.join(table.names)}")
    print(f"dump: {len(frames)} frames, steps {frames[0].step}..{last.step}, "
          f"{len(last['id'])} particles, columns {' '.join(last.data)}")
    for c in ("sigma_vm", "pressure", "damage"):
        if c in last.data:
            print(f"last frame {c}: min {last[c].min():.4g} max {last[c].max():.4g}")
    # the same dump through MDAnalysis (positions shifted by the box's lower corner)
    # (a dump has no time step: MDAnalysis warns that it takes 1 ps)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Reader has no dt information")
        u = io.universe(args.prefix + ".dump", extra=["sigma_vm"])
        ts = u.trajectory[-1]
        print(f"MDAnalysis: {len(u.atoms)} atoms, {len(u.trajectory)} frames, "
              f"max sigma_vm {ts.data['sigma_vm'].max():.4g}")
    print("wrote", plot(table, last, args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main())
