"""Packaging of the Python package (issue 19): python/pyproject.toml's dependency ranges hold in
.venv, the decks' folder comes from $CDSPH_INPUTS (cdsph.launch.inputs_dir), and a non-editable
install (a copy of the package outside the checkout) runs a deck from there."""

from __future__ import annotations

import importlib.metadata
import os
import shutil
import subprocess
import sys
import tomllib

import pytest
from packaging.requirements import Requirement

from conftest import LMP, ROOT

PYPROJECT = tomllib.loads((ROOT / "python" / "pyproject.toml").read_text())


def requirements():
    proj = PYPROJECT["project"]
    reqs = list(proj["dependencies"])
    for extra in proj["optional-dependencies"].values():
        reqs += extra
    return [Requirement(r) for r in reqs]


def test_every_dependency_has_a_range():
    """A lower bound and an upper bound below the next major version for each; mpi4py declared,
    lammps an extra (PyPI's 'lammps' is not the module bound to our liblammps)."""
    names = {r.name for r in requirements()}
    assert {"numpy", "scipy", "matplotlib", "MDAnalysis", "tqdm", "meshio", "mpi4py",
            "lammps"} <= names
    assert "lammps" in PYPROJECT["project"]["optional-dependencies"]["lammps"][0]
    for r in requirements():
        ops = {s.operator for s in r.specifier}
        assert ops == {">=", "<"}, r


@pytest.mark.parametrize("req", requirements(), ids=str)
def test_venv_satisfies_the_ranges(req):
    """.venv (scripts/setup.sh) has a version inside each declared range."""
    have = importlib.metadata.version(req.name)
    assert req.specifier.contains(have, prereleases=True), f"{req.name} {have} not in {req}"


def _inputs(env_value):
    env = {k: v for k, v in os.environ.items() if k != "CDSPH_INPUTS"}
    if env_value is not None:
        env["CDSPH_INPUTS"] = str(env_value)
    out = subprocess.run([sys.executable, "-c", "from cdsph import launch; "
                          "print(launch.INPUTS); print(launch.BENCH); print(launch.QYS); "
                          "from cdsph import sweep; print(sweep.DECKS)"],
                         env=env, capture_output=True, text=True, check=True).stdout
    return out.split()


def test_cdsph_inputs_sets_the_decks_folder(tmp_path):
    """$CDSPH_INPUTS moves launch.INPUTS, BENCH, QYS and the sweep's decks; without it the
    checkout's lammps-inputs (this editable install)."""
    assert _inputs(tmp_path / "decks") == [str(tmp_path / "decks"), str(tmp_path / "decks/benchmarks"),
                                           str(tmp_path / "decks/qys"), str(tmp_path / "decks/qys")]
    assert _inputs(None)[0] == str(ROOT / "lammps-inputs")


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The package as a non-editable install leaves it: its files in a site folder outside the
    checkout (a copy of python/cdsph: pip's own non-editable build needs the 'wheel' package or
    a download of setuptools, neither of which this test may count on)."""
    site = tmp_path_factory.mktemp("site")
    shutil.copytree(ROOT / "python" / "cdsph", site / "cdsph",
                    ignore=shutil.ignore_patterns("__pycache__"))
    return site


def _run_installed(site, code, inputs=None, cwd=None):
    env = {k: v for k, v in os.environ.items() if k != "CDSPH_INPUTS"}
    env["PYTHONPATH"] = str(site)
    env["CDSPH_LMP"] = str(LMP)
    if inputs is not None:
        env["CDSPH_INPUTS"] = str(inputs)
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                          cwd=cwd)


def test_non_editable_install_runs_a_deck_from_cdsph_inputs(installed, tmp_path):
    """The copy outside the checkout finds no lammps-inputs beside itself; with CDSPH_INPUTS at
    a copy of the decks it runs the hydrostatic column (0.05 s) from there."""
    decks = tmp_path / "decks"
    shutil.copytree(ROOT / "lammps-inputs", decks)
    code = ("import cdsph, sys\nfrom cdsph import launch, io\n"
            "assert cdsph.__file__.startswith(%r), cdsph.__file__\n"
            "print(launch.BENCH)\n"
            "launch.run('hydrostatic.in', launch.BENCH, {'t_end': 0.05, 't_dump': 0, "
            "'out': %r}, log=%r).check()\n"
            "print(len(io.read_dat(%r)['time']))\n") % (
        str(installed), str(tmp_path / "h"), str(tmp_path / "h.log"), str(tmp_path / "h.dat"))
    r = _run_installed(installed, code, inputs=decks, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    bench, rows = r.stdout.split()
    assert bench == str(decks / "benchmarks") and int(rows) > 0


def test_non_editable_install_without_decks_says_what_to_set(installed, tmp_path):
    """No CDSPH_INPUTS and no decks beside the package: cdsph sweep names the variable."""
    r = _run_installed(installed, "import sys\nfrom cdsph import cli\n"
                       "sys.exit(cli.main(['sweep', 'qys_roof_45', '--outdir', 'o']))",
                       cwd=tmp_path)
    assert r.returncode != 0
    assert "set CDSPH_INPUTS to the lammps-inputs folder" in r.stdout + r.stderr, r.stderr[-2000:]
