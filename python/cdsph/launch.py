"""Launching LAMMPS: the ``lmp`` binary, serial or under ``mpirun``, and the LAMMPS Python module
on an MPI communicator (the QYS sweep). The package, its tests and its benchmarks start LAMMPS only
through here, so the binary lookup, the command line, the environment, the retry of a failed Open
MPI start and the reading of LAMMPS's ERROR lines are written once.

    from cdsph import launch
    r = launch.run("dam_break.in", launch.BENCH, {"dx": 0.0073, "out": "out/db"},
                   log="out/db.log").check()        # LammpsError, with the ERROR line, on failure
    print(r.wall, r.logtext[-200:])
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from . import io

ROOT = Path(__file__).resolve().parents[2]    # the checkout, when cdsph is installed editable


def inputs_dir() -> Path:
    """The decks' folder (``lammps-inputs``: ``benchmarks/``, ``qys/``, ``examples/``):
    $CDSPH_INPUTS when set, else the checkout's ``lammps-inputs`` (an editable install,
    ``pip install -e python/``), else ``<sys.prefix>/share/cdsph/lammps-inputs`` (where
    ``cmake --install build --prefix <prefix>`` puts them, e.g. into the venv), else the checkout's
    path (missing: what runs a deck says so)."""
    env = os.environ.get("CDSPH_INPUTS")
    if env:
        return Path(env).expanduser().resolve()
    for cand in (ROOT / "lammps-inputs", Path(sys.prefix) / "share" / "cdsph" / "lammps-inputs"):
        if cand.is_dir():
            return cand
    return ROOT / "lammps-inputs"


# read once, at import: set CDSPH_INPUTS before importing cdsph
INPUTS = inputs_dir()
BENCH = INPUTS / "benchmarks"
QYS = INPUTS / "qys"

# Open MPI refuses to start as root without these (the development and CI machines run as root)
ROOT_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def lmp_binary() -> str:
    """The LAMMPS binary: $CDSPH_LMP, else the repository's build/lmp, else lmp on the PATH."""
    env = os.environ.get("CDSPH_LMP")
    if env:
        return env
    cand = ROOT / "build" / "lmp"
    if cand.exists():
        return str(cand)
    found = shutil.which("lmp")
    if not found:
        raise FileNotFoundError("no LAMMPS binary: set CDSPH_LMP or build build/lmp")
    return found


def mpi_env(extra: dict | None = None) -> dict[str, str]:
    """The environment of a launch: this process's, with Open MPI allowed to run as root and the
    variables of ``extra``, each only where the environment does not set it already."""
    env = dict(os.environ)
    for key, val in {**ROOT_ENV, **(extra or {})}.items():
        env.setdefault(key, str(val))
    return env


def name_value(text: str) -> tuple[str, str]:
    """(NAME, VALUE) of a ``NAME=VALUE`` option (``--var`` of cdsph calibrate and cdsph sweep; an
    argparse type: a bad one is a one-line usage error)."""
    name, eq, value = text.partition("=")
    if not eq or not name.strip() or not value.strip() or any(c.isspace() for c in name):
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE (e.g. dx=0.001), got {text!r}")
    return name, value


def progress_bar(total: int, desc: str, unit: str, show: bool = True, left: str = ""):
    """A tqdm bar of ``total`` ``unit``s with the time elapsed and the estimated time left
    (``left``: words before it, e.g. "at most"), shown only if ``show`` and stdout is a
    terminal. Under mpirun stdout is always one (Open MPI gives the ranks a pseudo-terminal), of
    0 x 0 characters, on which tqdm would hide the bar: the size comes from shutil (80 x 24 when
    the terminal has none)."""
    from tqdm import tqdm

    cols, rows = shutil.get_terminal_size()
    return tqdm(total=total, desc=desc, unit=unit, disable=None if show else True,
                file=sys.stdout, ncols=cols, nrows=rows,
                bar_format="{desc}: {n}/{total} {unit}s |{bar}| {elapsed} elapsed, "
                           + (f"{left} " if left else "") + "{remaining} left")


def lammps_args(vars_: dict | None = None, input_: str | Path | None = None,
                log: str | Path | None = None, screen: str | None = "none") -> list[str]:
    """LAMMPS's command-line arguments: ``-log log`` (None: ``-log none``, no log file),
    ``-screen screen`` (None: output to the screen, i.e. to the caller's pipe), ``-in input_``
    (None: the commands come from stdin, or from the library's ``file()``), and ``-var NAME
    VALUE`` for each item of ``vars_``."""
    args = ["-log", "none" if log is None else str(log)]
    if screen is not None:
        args += ["-screen", screen]
    if input_ is not None:
        args += ["-in", str(input_)]
    for key, val in (vars_ or {}).items():
        args += ["-var", str(key), str(val)]
    return args


def command(input_: str | Path | None, vars_: dict | None = None, log: str | Path | None = None,
            screen: str | None = "none", np_: int = 1, lmp: str | None = None) -> list[str]:
    """The command line of a run (see ``lammps_args``): ``lmp`` (default ``lmp_binary()``; a
    relative path is taken from this process's folder, not the run's), under ``mpirun
    --oversubscribe -np np_`` for more than one rank."""
    lmp = lmp or lmp_binary()
    if os.sep in lmp:
        lmp = os.path.abspath(lmp)
    cmd = [lmp, *lammps_args(vars_, input_, log, screen)]
    if np_ > 1:
        cmd = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(np_), *cmd]
    return cmd


def lammps_errors(logtext: str, output: str) -> list[str]:
    """LAMMPS's ERROR lines (they start the line), from the log first (``-screen none``), then
    from the output. Not: the echo of an input line that contains the word, or Open MPI's
    ORTE_ERROR_LOG (printed when a singleton calls MPI_Abort after a LAMMPS error)."""
    errs = [ln.strip() for ln in logtext.splitlines() if ln.startswith("ERROR")]
    if not errs:
        errs = [ln.strip() for ln in output.splitlines() if ln.startswith("ERROR")]
    return errs


@dataclass
class Result:
    """What one LAMMPS process left."""

    cmd: list[str]
    cwd: Path
    returncode: int                # -1 when it was stopped at the time limit
    output: str                    # stdout and stderr together
    wall: float                    # seconds, the whole process
    log: Path | None               # None: run with -log none
    logtext: str = ""
    errors: list[str] = field(default_factory=list)    # LAMMPS's ERROR lines (lammps_errors)
    timed_out: bool = False

    @property
    def ok(self) -> bool:
        """Finished with exit status 0 and no ERROR line."""
        return self.returncode == 0 and not self.errors

    @property
    def message(self) -> str:
        """Why it failed: the last ERROR line, else the end of the output ('' when ok)."""
        if self.errors:
            return self.errors[-1]
        return "" if self.ok else self.output.strip()[-300:]

    def check(self) -> Result:
        """This result, or LammpsError when the run failed."""
        if not self.ok:
            raise LammpsError(self)
        return self


class LammpsError(RuntimeError):
    """A LAMMPS run that failed; ``error`` is its last ERROR line ('' if it wrote none) and
    ``result`` the whole Result."""

    def __init__(self, result: Result):
        self.result = result
        self.error = result.errors[-1] if result.errors else ""
        if self.error:
            why = self.error
        elif result.timed_out:
            why = result.output
        else:
            why = f"exit status {result.returncode}, no ERROR line"
        super().__init__(f"LAMMPS failed: {why}\n  command (in {result.cwd}): "
                         f"{' '.join(result.cmd)}\n{result.output[-3000:]}")


def _singleton_failed(output: str, log: Path | None) -> bool:
    """Open MPI's singleton launcher failed before LAMMPS started (ORTE_ERROR_LOG and no log)."""
    return "ORTE_ERROR_LOG" in output and log is not None and not log.exists()


def run(input_: str | Path | None, cwd: str | Path, vars_: dict | None = None,
        log: str | Path | None = None, np_: int = 1, screen: str | None = "none",
        lmp: str | None = None, timeout: float | None = None, stdin: str | None = None,
        env: dict | None = None, tries: int = 3) -> Result:
    """Run LAMMPS on ``input_`` (None: on the commands of ``stdin``) from the folder ``cwd``, so
    that a deck's includes resolve, with ``-var`` overrides ``vars_`` and the log in ``log``
    (relative to ``cwd``; None: no log), under mpirun for ``np_`` > 1 (``command``), in ``env``
    (default ``mpi_env()``). A run past ``timeout`` seconds is stopped (returncode -1). A start-up failure
    of Open MPI's singleton launcher (ORTE_ERROR_LOG before LAMMPS wrote its log, seen when several
    start at once) is the launcher's, not the run's: it is tried again, ``tries`` times in all.
    Never raises for a failed run: see ``Result.ok`` and ``Result.check``."""
    cwd = Path(cwd)
    log = None if log is None else cwd / log
    cmd = command(input_, vars_, log, screen, np_, lmp)
    env = mpi_env() if env is None else env
    for _ in range(max(1, tries)):
        if log is not None and log.exists():
            log.unlink()                    # a stale log would hide a failed start
        t0 = time.perf_counter()
        try:
            p = subprocess.run(cmd, cwd=str(cwd), env=env, input=stdin, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
            rc, output, timed_out = p.returncode, p.stdout, False
        except subprocess.TimeoutExpired:
            rc, output, timed_out = -1, f"timed out after {timeout} s", True
        wall = time.perf_counter() - t0
        if not _singleton_failed(output, log):
            break
    logtext = log.read_text(errors="replace") if log is not None and log.exists() else ""
    return Result(cmd, cwd, rc, output, wall, log, logtext, lammps_errors(logtext, output),
                  timed_out)


def run_deck(deck: str | Path, workdir: str | Path, vars_: dict, np_: int = 1) -> io.Table:
    """Run a deck that writes ``${out}.dat`` from its own folder with ``-var`` overrides, out =
    ``workdir``/run and the log in ``workdir``/log.lammps; return its table (LammpsError if the
    run fails)."""
    deck = Path(deck).resolve()
    workdir = Path(workdir).resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    out = workdir / "run"
    run(deck, deck.parent, {**vars_, "out": out}, log=workdir / "log.lammps", np_=np_).check()
    return io.read_dat(out.with_suffix(".dat"))


def run_library(input_: str | Path, cwd: str | Path, vars_: dict | None = None,
                log: str | Path | None = None, screen: str | None = "none", comm=None) -> None:
    """Run ``input_`` in this process through the LAMMPS Python module on the ranks of ``comm``
    (an mpi4py communicator; None: all of them), from the folder ``cwd`` (the process's working
    directory is changed for the run and restored after), with the command-line arguments of
    ``run``. A LAMMPS error comes as the module's exception."""
    from lammps import lammps

    cwd = Path(cwd)
    args = lammps_args(vars_, None, None if log is None else cwd / log, screen)
    here = os.getcwd()
    os.chdir(cwd)
    try:
        lmp = lammps(cmdargs=args, comm=comm)
        lmp.file(str(input_))
        lmp.close()
    finally:
        os.chdir(here)
