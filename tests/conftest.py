"""Shared helpers: run build/lmp on the repository's decks, serially or under mpirun."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from cdsph import launch

ROOT = Path(__file__).resolve().parents[1]
LMP = Path(launch.lmp_binary())    # build/lmp, or $CDSPH_LMP (scripts/sanitize.sh)
BENCH = ROOT / "lammps-inputs" / "benchmarks"


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: paper-resolution or sweep runs (pytest -m slow)")


# a 20 x 20 square of intact rock particles (dx 1 cm, mass 0.25 kg) in 2D; format with state=
# the path of lammps-inputs/cdsph_state.inc
ROCK_BLOCK_2D = """
units si
dimension 2
atom_style sph
boundary f f p
atom_modify map array
region box block -0.2 0.2 -0.2 0.2 -0.5 0.5 units box
create_box 1 box
lattice sq 0.01 origin 0.5 0.5 0.0
region blk block -0.1 0.1 -0.1 0.1 INF INF units box
create_atoms 1 region blk
mass 1 0.25
reset_atoms id sort yes
include {state}
set type 1 i_phase 1
"""


# first lines of a 2D SI deck of SPH particles
SPH_2D = "units si\ndimension 2\natom_style sph\nboundary f f p\natom_modify map array\nnewton on\n"


def particle_state(state, types: dict) -> str:
    """Deck lines after create_atoms: masses rho dx^2 (needs v_dx), IDs, neighbour settings (needs
    v_h), the per-atom state of ``state`` (cdsph_state.inc) with, per type t, ``types[t]`` =
    (phase, reference density) as i_phase, d_rho0 and rho."""
    lines = [f"mass {t} $({rho}*v_dx^2)" for t, (_, rho) in types.items()]
    lines += ["reset_atoms id sort yes", "neighbor $(0.5*v_h) bin",
              "neigh_modify every 1 delay 0 check yes", f"include {state}"]
    for t, (phase, rho) in types.items():
        lines += [f"set type {t} i_phase {phase}", f"set type {t} d_rho0 {rho}",
                  f"set type {t} sph/rho {rho}"]
    return "\n".join(lines + ["set group all d_wfac 1.0"]) + "\n"


def error_box(ntypes: int) -> str:
    """Preamble of the argument-error tests: a 2D SPH box with ``ntypes`` atom types."""
    return ("units si\ndimension 2\natom_style sph\nregion box block 0 1 0 1 -0.1 0.1\n"
            f"create_box {ntypes} box\n")


def mpi_env():
    """The launch environment (root allowed) with oversubscription and no single-copy transport."""
    return launch.mpi_env({"OMPI_MCA_rmaps_base_oversubscribe": "1",
                           "OMPI_MCA_btl_vader_single_copy_mechanism": "none"})


def run_lmp(deck, workdir, vars=None, np=1, check=True, stdin=None, cwd=None, timeout=900):
    """Run ``lmp -in deck`` (None: the commands of ``stdin``) from ``cwd`` (default the benchmark
    decks) with index variables; the log goes to workdir/log.lammps, the screen output is kept.
    Returns a CompletedProcess (stdout and stderr merged in ``stdout``)."""
    if not LMP.exists():
        pytest.fail(f"{LMP} is missing: run scripts/setup.sh first")
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    r = launch.run(deck, cwd or BENCH, vars, log=workdir / "log.lammps", np_=np, screen=None,
                   lmp=str(LMP), timeout=timeout, stdin=stdin, env=mpi_env())
    if check and r.returncode != 0:
        raise AssertionError(f"lmp failed ({r.returncode}):\n{r.output[-4000:]}")
    return subprocess.CompletedProcess(r.cmd, r.returncode, stdout=r.output)


def assert_lammps_error(workdir, commands, expected):
    """Run LAMMPS on ``commands`` (stdin) and check that it stops with an ERROR containing
    ``expected``."""
    p = run_lmp(None, workdir, stdin=commands + "\n", check=False)
    assert p.returncode != 0
    assert "ERROR" in p.stdout and expected in p.stdout, p.stdout[-1500:]
    return p
