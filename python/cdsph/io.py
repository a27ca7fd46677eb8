"""Readers for what the CDSPH decks write: ``.dat`` tables, LAMMPS logs and dumps.

Input that is not what a reader expects (a missing or empty file, other columns, no thermo) raises
``CdsphInputError`` with one line saying what was expected and what was found; a file cut off or
still being written is read up to its last complete row or frame, with an ``IncompleteWarning``
saying how much was read."""

from __future__ import annotations

import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


class CdsphInputError(ValueError):
    """Input that is not what a reader or command expects; its message is one line (the ``cdsph``
    command prints it without a traceback)."""


class MissingError(CdsphInputError, KeyError):
    """A column or header value that a table does not have (a KeyError too)."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class IncompleteWarning(UserWarning):
    """A file read up to its last complete row or frame (a run in progress or cut off)."""


def read_text(path: str | Path, what: str) -> str:
    """The text of ``path``; CdsphInputError when it is missing, unreadable or empty (``what``:
    what it should have been, for the message)."""
    p = Path(path)
    if not p.is_file():
        raise CdsphInputError(f"{path}: no such file (expected {what})")
    try:
        text = p.read_text(errors="replace")
    except OSError as e:
        raise CdsphInputError(f"{path}: cannot read it ({e.strerror}; expected {what})") from e
    if not text.strip():
        raise CdsphInputError(f"{path}: empty file (expected {what})")
    return text


@dataclass
class Table:
    """A ``.dat`` table: columns by name (from the last comment line) and the header comments;
    ``skipped``: data lines left out (incomplete: a run in progress or cut off)."""

    columns: dict[str, np.ndarray]
    header: list[str] = field(default_factory=list)
    path: str = ""
    skipped: int = 0

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.columns[name]
        except KeyError:
            raise MissingError(f"{self.path or 'table'}: expected a column '{name}', found "
                               f"columns {' '.join(self.columns) or '(none)'}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    @property
    def nrows(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    @property
    def names(self) -> list[str]:
        return list(self.columns)

    def require(self, names, what: str = "this table") -> Table:
        """This table, or MissingError naming the columns of ``names`` it lacks (``what``: the
        kind of table expected, for the message)."""
        missing = [n for n in names if n not in self.columns]
        if missing:
            raise MissingError(f"{self.path or 'table'}: expected {what} with columns "
                               f"{' '.join(names)}; missing {' '.join(missing)} (found "
                               f"{' '.join(self.columns) or 'none'})")
        return self

    def header_value(self, key: str) -> float:
        """Number written as ``key = value`` in the header comments."""
        pat = re.compile(re.escape(key) + r"\s*=\s*([-+0-9.eE]+)")
        for line in self.header:
            m = pat.search(line)
            if m:
                return float(m.group(1))
        raise MissingError(f"{self.path or 'table'}: expected '{key} = value' in the header, "
                           f"found none in {len(self.header)} header line(s)")


def _complete_lines(text: str) -> tuple[list[str], bool]:
    """The lines of ``text`` and whether the last one was cut (no newline after it)."""
    lines = text.splitlines()
    cut = bool(lines) and not text.endswith(("\n", "\r"))
    return (lines[:-1] if cut else lines), cut


def read_dat(path: str | Path) -> Table:
    """Read a table whose last comment line names the columns (``# time front height``), up to its
    last complete row (numpy.genfromtxt; rows of another width are skipped, with a warning)."""
    lines, cut = _complete_lines(read_text(path, "a .dat table"))
    header = [s.lstrip("#").strip() for s in (ln.strip() for ln in lines) if s.startswith("#")]
    rows = [ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")]
    if not header:
        raise CdsphInputError(f"{path}: expected a comment line naming the columns "
                              f"('# time ...'), found none")
    names = header[-1].split()
    if rows and len(rows[0].split()) != len(names):
        raise CdsphInputError(f"{path}: the header names {len(names)} columns "
                              f"({' '.join(names)}), the first row has {len(rows[0].split())} values")
    data = _genfromtxt(path, rows, len(names))
    tab = Table({n: data[:, k] for k, n in enumerate(names)}, header[:-1], str(path),
                len(rows) - len(data) + cut)
    if tab.skipped:
        warnings.warn(f"{path}: read {len(data)} complete rows, skipped {tab.skipped} incomplete "
                      f"(a run in progress or cut off?)", IncompleteWarning, stacklevel=2)
    return tab


def _genfromtxt(path, rows: list[str], ncol: int) -> np.ndarray:
    """The rows as floats, those of another width left out (their count is the caller's)."""
    if not rows:
        return np.empty((0, ncol))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")    # numpy's ConversionWarning on the rows it skips
        try:
            return np.genfromtxt(rows, dtype=float, invalid_raise=False,
                                 loose=False, ndmin=2)
        except ValueError as e:
            raise CdsphInputError(f"{path}: expected numbers in the rows, found: {e}") from None


@dataclass
class Log:
    """Thermo blocks (one per finished ``run``) and the performance lines of a LAMMPS log."""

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


_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                   re.M)
_PERF = re.compile(r"^Performance:(.*)", re.M)
_LAMMPS = re.compile(r"^(LAMMPS \(|\s*Step\s)", re.M)
_NONFINITE = re.compile(r"^\s*\d+\s(.*\s)?[-+]?(nan|inf)\b", re.M | re.I)


def read_log(path: str | Path) -> Log:
    """The thermo blocks of the finished runs of a LAMMPS log (lammps.formats.LogFile, the LAMMPS
    Python module's reader) and its Loop time and Performance lines (which LogFile does not read).
    A log whose run stopped early has no block for that run; a file that is no LAMMPS log (no
    banner, no thermo header) is a CdsphInputError. LogFile skips thermo rows with letters in
    them, so a log with nan or inf values (a run that blew up) is read by ``_thermo_blocks``."""
    from lammps.formats import LogFile

    text = read_text(path, "a LAMMPS log")
    if not _LAMMPS.search(text):
        raise CdsphInputError(f"{path}: expected a LAMMPS log (a 'LAMMPS (...)' banner or thermo "
                              f"'Step ...' lines), found {_first_line(text)!r}")
    try:
        blocks = _thermo_blocks(text) if _NONFINITE.search(text) else LogFile(str(path)).runs
    except Exception as e:  # noqa: BLE001 - LogFile raises bare Exceptions on odd logs
        raise CdsphInputError(f"{path}: LAMMPS's log reader failed: {e}") from None
    runs = []
    for k, r in enumerate(blocks):
        if len({len(v) for v in r.values()}) > 1:
            raise CdsphInputError(f"{path}: thermo block {k + 1} has rows of different widths "
                                  f"(lines printed between the thermo rows?)")
        runs.append({n: np.asarray(v, dtype=float) for n, v in r.items()})
    loops = _LOOP.findall(text)
    perf = [{unit.rstrip(","): float(val)
             for val, unit in re.findall(r"([0-9.eE+-]+) ([A-Za-z/%-]+)", m)}
            for m in _PERF.findall(text)]
    return Log(runs, [float(m[0]) for m in loops], [int(m[2]) for m in loops],
               [int(m[3]) for m in loops], perf)


def _thermo_blocks(text: str) -> list[dict[str, list[float]]]:
    """The thermo blocks of the finished runs, rows of the header's width whose values are all
    numbers, nan and inf included (what LogFile does not keep)."""
    runs, names, rows = [], None, []
    for line in text.splitlines():
        parts = line.split()
        if parts[:1] == ["Step"]:
            names, rows = parts, []
        elif line.startswith("Loop time of") and names is not None:
            runs.append({n: [r[k] for r in rows] for k, n in enumerate(names)})
            names = None
        elif names is not None and len(parts) == len(names):
            try:
                rows.append([float(v) for v in parts])
            except ValueError:
                pass
    return runs


def _first_line(text: str) -> str:
    line = text.strip().splitlines()[0] if text.strip() else ""
    return line[:60] + ("..." if len(line) > 60 else "")


@dataclass
class Frame:
    step: int
    box: np.ndarray
    data: dict[str, np.ndarray]
    path: str = ""

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[name]
        except KeyError:
            raise MissingError(f"{self.path or 'dump'} (step {self.step}): expected a column "
                               f"'{name}', found {' '.join(self.data) or 'none'}") from None


def read_dump(path: str | Path) -> list[Frame]:
    """Read every frame of a LAMMPS ``dump custom`` text file into numpy arrays by column name, up
    to the last complete frame (a dump cut off or still being written: IncompleteWarning).

    Hand-written on purpose (issue 19): MDAnalysis's LAMMPSDUMP reader opens the decks' dumps but
    refuses a dump whose particle count changes between frames (the QYS excavation deletes the
    tunnel's particles; fragments leave the box), a frame that starts with ``ITEM: TIME``
    (``-var dump_time 1``) and a cut-off last frame; lammps.formats has no dump reader and OVITO
    is not a dependency. tests/test_outputs.py opens the same dumps with MDAnalysis."""
    frames: list[Frame] = []
    lines, _ = _complete_lines(read_text(path, "a LAMMPS dump"))
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        try:
            frame, i = _dump_frame(lines, i, str(path))
        except (IndexError, ValueError):
            if not frames:
                raise CdsphInputError(f"{path}: expected a LAMMPS dump with a complete frame, "
                                      f"found its first frame cut off (line {i + 1})") from None
            warnings.warn(f"{path}: read {len(frames)} complete frames, the next (line {i + 1}) "
                          "is cut off", IncompleteWarning, stacklevel=2)
            break
        frames.append(frame)
    if not frames:
        first = _first_line("\n".join(lines))
        raise CdsphInputError(f"{path}: expected a LAMMPS dump ('ITEM: TIMESTEP' ...), found "
                              f"{first!r}")
    return frames


def _dump_frame(lines: list[str], i: int, path: str) -> tuple[Frame, int]:
    """The frame that starts at line ``i`` and the index of the line after it."""
    step = int(lines[i + 1])
    n = int(lines[i + 3])
    box = np.array([[float(v) for v in lines[i + 5 + k].split()[:2]] for k in range(3)])
    cols = lines[i + 8].split()[2:]
    if len(lines) < i + 9 + n:
        raise IndexError("frame cut off")
    arr = np.array([[float(v) for v in lines[i + 9 + k].split()] for k in range(n)])
    arr = arr.reshape(n, len(cols))
    return Frame(step, box, {c: arr[:, k] for k, c in enumerate(cols)}, path), i + 9 + n


def universe(path: str | Path, extra: list[str] | None = None):
    """MDAnalysis Universe of a dump (needs x y z columns); ``extra`` columns go to ts.data.
    MDAnalysis puts the box origin at 0: its positions are the dump's minus the box's lower bounds."""
    import MDAnalysis as mda

    kw = {"format": "LAMMPSDUMP"}
    if extra:
        kw["additional_columns"] = extra
    return mda.Universe(str(path), **kw)
