"""The sub-models (src/cdsph_*.h) and the typed interface between the styles.

- build/cdsph_unit: GoogleTest unit tests of each sub-model against closed forms, conservation
  laws and symmetries (tests/unit/test_submodels.cpp; each test's comment says what it checks).
- The speed guard of fix cdsph/integrate asks every CDSPH pair style for the sound speed of each
  phase and type (CDSPH::PhysicsStyle). Under pair hybrid/overlay it used to read
  extract("c0") of the first sub-style: the rock's 2400 m/s for the water, so a QYS deck with a
  cave pressure of 1e10 Pa ran to its end with water at 1040 m/s (4x its c0 of 250 m/s).
- A divergence found on one rank stops every rank with the message (error->all), also with
  -screen none under mpirun, where error->one left only Open MPI's abort in the output.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from conftest import ROOT, run_lmp, SPH_2D

UNIT = ROOT / "build" / "cdsph_unit"
QYS = ROOT / "lammps-inputs" / "qys"


def test_submodel_unit_tests(tmp_path):
    """Every GoogleTest case passes, and there are as many as the source defines."""
    if not UNIT.exists():
        pytest.fail(f"{UNIT} is missing: install libgtest-dev and rerun scripts/setup.sh")
    report = tmp_path / "unit.json"
    p = subprocess.run([str(UNIT), f"--gtest_output=json:{report}"], capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stdout[-3000:]
    data = json.loads(report.read_text())
    defined = (ROOT / "tests" / "unit" / "test_submodels.cpp").read_text().count("\nTEST(")
    assert data["tests"] == defined and data["failures"] == 0 and data["errors"] == 0


def test_hybrid_speed_guard_uses_the_water_sound_speed(tmp_path):
    """The issue's reproduction: the cave's water, pushed by 1e10 Pa, passes its c0 = 250 m/s
    at the first step; the run must stop there naming the water and 250 m/s (it ran to the end
    when the guard read the rock's 2400 m/s)."""
    p = run_lmp(QYS / "qys_right_0.in", tmp_path,
                {"dx": 2, "t_end": 0.01, "t_balance": 0.05, "p_cave": 1e10, "c0w": 250,
                 "out": tmp_path / "o"}, cwd=QYS, check=False)
    assert p.returncode != 0
    assert "above the sound speed 250 m/s" in p.stdout and "water" in p.stdout, p.stdout[-2000:]


def test_rock_in_hybrid_is_checked_against_its_p_wave_speed(tmp_path):
    """The other half: under rock + water hybrid/overlay, an intact rock particle is checked
    against the rock's c_p = sqrt((K + 4G/3)/rho0) = sqrt(6e5) = 774.6 m/s (E 1 GPa, nu 0.25,
    rho0 2000), not the water's 20 m/s: at 500 m/s it runs on, at 1000 m/s it stops."""
    def deck(v):
        return SPH_2D + f"""
variable dx equal 0.01
variable h equal 0.012
region box block 0 0.4 0 0.2 -0.5 0.5 units box
create_box 2 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region r block 0 0.1 0 0.1 INF INF units box
region w block 0.2 0.4 0 0.1 INF INF units box
create_atoms 1 region r
create_atoms 2 region w
mass 1 0.2
mass 2 0.1
include ../cdsph_state.inc
set type 1 i_phase 1
set type 1 d_rho0 2000
set type 1 sph/rho 2000
set type 2 i_phase 0
set type 2 sph/rho 1000
pair_style hybrid/overlay sph/rock-damage sph/fluid-lj
pair_coeff * * sph/rock-damage 2000 1e9 0.25 ${{h}} dp ${{dx}}
pair_coeff * * sph/fluid-lj 1000 20 ${{h}}
neighbor 0.005 bin
fix integrate all cdsph/integrate
velocity all set 0 0 0
set atom 55 vx {v}
timestep 1e-7
run 3
"""
    ok = run_lmp(None, tmp_path / "slow", stdin=deck(500), check=False)
    assert ok.returncode == 0, ok.stdout[-2000:]
    bad = run_lmp(None, tmp_path / "fast", stdin=deck(1000), check=False)
    assert bad.returncode != 0
    assert "rock (IP)" in bad.stdout and "above the sound speed 774.597 m/s" in bad.stdout, \
        bad.stdout[-2000:]


def test_divergence_message_reaches_the_log_on_two_ranks(tmp_path):
    """A water particle launched at 50 m/s in a tank of c0 = 20 m/s, on two ranks with the
    screen off: every rank stops with the guard's message, and it is in the log."""
    deck = SPH_2D + """
variable dx equal 0.01
variable h equal 0.013
region box block 0 0.4 0 0.2 -0.5 0.5 units box
create_box 1 box
lattice sq ${dx} origin 0.5 0.5 0.0
region w block 0 0.4 0 0.1 INF INF units box
create_atoms 1 region w
mass 1 0.1
include ../cdsph_state.inc
set type 1 i_phase 0
set type 1 sph/rho 1000
pair_style sph/fluid-lj
pair_coeff 1 1 1000 20 ${h}
neighbor 0.005 bin
fix integrate all cdsph/integrate
velocity all set 0 0 0
set atom 300 vx 50
timestep 1e-5
run 20
"""
    p = run_lmp(None, tmp_path, stdin=deck, np=2, check=False)
    assert p.returncode != 0
    log = (tmp_path / "log.lammps").read_text()
    assert "the run is diverging at step 1" in log and "above the sound speed 20 m/s" in log, \
        log[-2000:]
