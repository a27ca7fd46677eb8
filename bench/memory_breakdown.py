#!/usr/bin/env python3
"""Where the memory of the full CDSPH step goes: the heap of one QYS run by owner, measured with
valgrind's massif (installed by scripts/setup.sh), at two or more spacings, fitted per owner
against the particle count (slope: bytes per particle; intercept: the fixed part).

    .venv/bin/python bench/memory_breakdown.py [--deck qys_roof_45] [--dx 0.6 0.4]
                                                [--steps 30]     # about a minute

Each run is that of bench/qys_scaling.py (20 in-situ steps, then --steps excavation steps, the
deck's dump written at the start and the end), on one rank, under `valgrind --tool=massif`. The
heap at massif's peak snapshot is split by the first frame of each allocation's call stack, seen
from the allocating call, that names an owner (the rock pair's pair records, its per-atom work
arrays, the contact history, neighbour lists, atoms, dumps, ...). Prints one row per owner: bytes
per particle (the slope over the runs) and the fixed MiB. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

CP = physics.p_wave_speed(12.0e9, 0.25, 2500.0)    # qys_scene.inc's matrix: 2400 m/s

# owner: the first frame (from the allocating call outwards) that matches, in this order
OWNERS = [
    ("rock pair: pair records (pass 0)", r"PairSPHRockDamage::collect_pairs"),
    ("rock pair: per-atom work arrays", r"PairSPHRockDamage::grow"),
    ("rock pair: other", r"PairSPHRockDamage::"),
    ("water pair: per-atom arrays", r"PairSPHFluidLJ::"),
    ("contact pair: virial, contact list", r"PairSPHDPContact::"),
    ("contact history (fix neigh/history)", r"FixNeighHistory"),
    ("neighbour lists and bins", r"NeighList::|Neighbor::|NPair|NBin|NStencil"),
    ("atoms: atom style, custom properties", r"AtomVec|Atom::|FixPropertyAtom"),
    ("dump and its per-atom compute", r"Dump|ComputeCDSPHAtom"),
    ("CDSPH fixes", r"FixCDSPH"),
    ("communication, MPI", r"Comm|opal_|ompi_|mca_|pmix"),
]
_NODE = re.compile(r"^( *)n(\d+): (\d+) (.*)$")


def parse_tree(lines: list[str], start: int):
    """The heap tree of a detailed snapshot from line ``start``: (bytes, label, children)."""
    def node(k: int):
        m = _NODE.match(lines[k])
        nchild, nbytes, label = int(m.group(2)), int(m.group(3)), m.group(4)
        kids, k = [], k + 1
        for _ in range(nchild):
            child, k = node(k)
            kids.append(child)
        return (nbytes, label, kids), k
    return node(start)[0]


def peak_tree(path: Path):
    lines = path.read_text().splitlines()
    for k, ln in enumerate(lines):
        if ln == "heap_tree=peak":
            return parse_tree(lines, k + 1)
    raise RuntimeError(f"{path}: no peak snapshot")


def attribute(tree, out: dict) -> None:
    """Bytes of each owner: a node whose frame names an owner takes all its bytes; the rest goes
    down to the children, and what no child accounts for is 'other'."""
    nbytes, label, kids = tree
    for name, pat in OWNERS:
        if re.search(pat, label):
            out[name] = out.get(name, 0) + nbytes
            return
    rest = nbytes
    for child in kids:
        attribute(child, out)
        rest -= child[0]
    if rest:
        out["other"] = out.get("other", 0) + rest


def run(deck: str, dx: float, steps: int, work: Path) -> tuple[int, dict]:
    dt = 0.25 * 1.2 * dx / CP
    log, ms = work / f"log.{dx}", work / f"massif.{dx}"
    cmd = ["valgrind", "--tool=massif", "--depth=12", "--threshold=0.1",
           f"--massif-out-file={ms}", launch.lmp_binary(), "-in", f"{deck}.in",
           "-log", str(log), "-screen", "none"]
    for k, v in {"dx": dx, "t_balance": 20.5 * dt, "t_end": steps * dt, "out": work / "o",
                 "t_dump": 2 * steps * dt}.items():
        cmd += ["-var", k, str(v)]
    subprocess.run(cmd, cwd=launch.QYS, env=launch.mpi_env(), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out: dict = {}
    attribute(peak_tree(ms), out)
    # the root is the whole heap; its own label names no owner
    return io.read_log(log).atoms[-1], out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--deck", default="qys_roof_45")
    ap.add_argument("--dx", type=float, nargs="+", default=[0.6, 0.4])
    ap.add_argument("--steps", type=int, default=30)
    a = ap.parse_args()
    if not shutil.which("valgrind"):
        print("valgrind is missing: bash scripts/setup.sh installs it", file=sys.stderr)
        return 1
    res = []
    with tempfile.TemporaryDirectory() as tmp:
        for dx in a.dx:
            n, owners = run(a.deck, dx, a.steps, Path(tmp))
            res.append((n, owners))
            print(f"dx {dx} m: {n} particles, peak heap {sum(owners.values()) / 2 ** 20:.1f} MiB "
                  f"({sum(owners.values()) / n:.0f} bytes per particle)", flush=True)
    names = [o for o, _ in OWNERS] + ["other"]
    ns = np.array([n for n, _ in res], dtype=float)
    print(f"\n{'owner':40s} {'B/particle':>10s} {'fixed MiB':>9s}   bytes per particle at each run")
    tot = np.zeros(len(res))
    for name in names:
        b = np.array([o.get(name, 0) for _, o in res], dtype=float)
        tot += b
        slope, icpt = np.polyfit(ns, b, 1) if len(res) > 1 else (b[0] / ns[0], 0.0)
        each = " ".join(f"{v / n:6.0f}" for v, n in zip(b, ns))
        print(f"{name:40s} {slope:10.0f} {icpt / 2 ** 20:9.1f}   {each}")
    slope, icpt = np.polyfit(ns, tot, 1) if len(res) > 1 else (tot[0] / ns[0], 0.0)
    print(f"{'all':40s} {slope:10.0f} {icpt / 2 ** 20:9.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
