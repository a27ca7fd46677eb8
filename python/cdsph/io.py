"""Readers for what the CDSPH decks write: ``.dat`` tables, LAMMPS logs and dumps."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Table:
    """A ``.dat`` table: columns by name (from the last comment line) and the header comments."""

    columns: dict[str, np.ndarray]
    header: list[str] = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    @property
    def names(self) -> list[str]:
        return list(self.columns)

    def header_value(self, key: str) -> float:
        """Number written as ``key = value`` in the header comments."""
        pat = re.compile(re.escape(key) + r"\s*=\s*([-+0-9.eE]+)")
        for line in self.header:
            m = pat.search(line)
            if m:
                return float(m.group(1))
        raise KeyError(f"no '{key} = value' in the header of the table")


def read_dat(path: str | Path) -> Table:
    """Read a table whose last comment line names the columns (``# time front height``)."""
    header: list[str] = []
    rows: list[list[float]] = []
    for line in Path(path).read_text().splitlines():
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            header.append(s.lstrip("#").strip())
            continue
        rows.append([float(v) for v in s.split()])
    if not header:
        raise ValueError(f"{path}: no comment line naming the columns")
    names = header[-1].split()
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return Table({n: data[:, k] for k, n in enumerate(names)}, header[:-1])


@dataclass
class Log:
    """Thermo blocks (one per ``run``) and the performance lines of a LAMMPS log."""

    runs: list[dict[str, np.ndarray]]
    loop_times: list[float]
    steps: list[int]
    atoms: list[int]
    performance: list[dict[str, float]]

    def thermo(self, name: str) -> np.ndarray:
        """One thermo column over all runs."""
        return np.concatenate([r[name] for r in self.runs if name in r])

    def particle_steps_per_second(self) -> float:
        """Atom-steps per second over all runs (from the Loop time lines)."""
        work = sum(n * s for n, s in zip(self.atoms, self.steps))
        t = sum(self.loop_times)
        return work / t if t > 0 else float("nan")


_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_PERF = re.compile(r"^Performance:(.*)")


def read_log(path: str | Path) -> Log:
    runs: list[dict[str, np.ndarray]] = []
    loops, steps, atoms, perf = [], [], [], []
    names: list[str] | None = None
    rows: list[list[float]] = []
    for line in Path(path).read_text().splitlines():
        s = line.strip()
        m = _LOOP.match(s)
        if m:
            if names is not None:
                arr = np.array(rows, dtype=float).reshape(-1, len(names))
                runs.append({n: arr[:, k] for k, n in enumerate(names)})
            names, rows = None, []
            loops.append(float(m.group(1)))
            steps.append(int(m.group(3)))
            atoms.append(int(m.group(4)))
            continue
        m = _PERF.match(s)
        if m:
            d = {}
            for val, unit in re.findall(r"([0-9.eE+-]+) ([A-Za-z/%-]+)", m.group(1)):
                d[unit.rstrip(",")] = float(val)
            perf.append(d)
            continue
        if s.startswith("Step ") or s.split()[:1] == ["Step"]:
            names, rows = s.split(), []
            continue
        if names is not None:
            parts = s.split()
            if len(parts) == len(names):
                try:
                    rows.append([float(v) for v in parts])
                except ValueError:
                    pass
    return Log(runs, loops, steps, atoms, perf)


@dataclass
class Frame:
    step: int
    box: np.ndarray
    data: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[name]


def read_dump(path: str | Path) -> list[Frame]:
    """Read every frame of a LAMMPS ``dump custom`` text file into numpy arrays by column name."""
    frames: list[Frame] = []
    lines = Path(path).read_text().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            box = np.array([[float(v) for v in lines[i + 5 + k].split()[:2]] for k in range(3)])
            cols = lines[i + 8].split()[2:]
            arr = np.array([[float(v) for v in lines[i + 9 + k].split()] for k in range(n)])
            arr = arr.reshape(n, len(cols))
            frames.append(Frame(step, box, {c: arr[:, k] for k, c in enumerate(cols)}))
            i += 9 + n
        else:
            i += 1
    return frames


def universe(path: str | Path, extra: list[str] | None = None):
    """MDAnalysis Universe of a dump (needs x y z columns); ``extra`` columns go to ts.data.
    MDAnalysis puts the box origin at 0: its positions are the dump's minus the box's lower bounds."""
    import MDAnalysis as mda

    kw = {"format": "LAMMPSDUMP"}
    if extra:
        kw["additional_columns"] = extra
    return mda.Universe(str(path), **kw)
