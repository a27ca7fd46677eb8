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


DECKS = ROOT / "lammps-inputs"
STOCK = {"dam_break_stock.in", "hydrostatic_stock.in"}    # stock styles: no CDSPH rule applies


def test_no_deck_computes_the_wave_speed_or_the_time_step():
    """One time-step rule: no deck defines c_p or divides by it, and every deck of the CDSPH
    styles takes its step from cdsph/timestep (the stock twins keep dt = cfl h/c0)."""
    for f in sorted(DECKS.rglob("*.in")) + sorted(DECKS.rglob("*.inc")):
        text = "\n".join(line.split("#")[0] for line in f.read_text().splitlines())
        assert not re_search(r"variable\s+cp\s", text), f
        assert "${cp}" not in text and "v_cp" not in text, f
        if f.name in STOCK:
            continue
        assert not re_search(r"^\s*timestep\s", text), f"{f}: sets its own timestep"


def re_search(pattern, text):
    import re
    return re.search(pattern, text, re.M)


def test_timestep_rule_takes_the_smallest_limit(tmp_path):
    """cdsph/timestep on a rock block (E 1 GPa, nu 0.25, rho0 2000: c_p = 774.597 m/s, h 1.2 dx,
    dx 1 cm) resting on a contact floor: the rock's 0.25 h/c_p = 3.873e-6 s; with k_n = 1e10 the
    contact's 0.2 sqrt(m_eff/k_n) takes over: m_eff = m = 0.2 kg against the fixed floor
    (8.944e-7 s) when only block-floor pairs have a stiffness, m/2 (6.325e-7 s) when the block's
    own type pair has one too (its particles can crack and touch); safety 0.5 halves it;
    'courant 0.1' replaces the rock's limit by 0.1 h/c_p = 1.549e-6 s."""
    def deck(kn, args="", own=0):
        return SPH_2D + f"""
variable dx equal 0.01
region box block 0 0.4 -0.05 0.2 -0.5 0.5 units box
create_box 2 box
lattice sq ${{dx}} origin 0.5 0.5 0.0
region r block 0 0.1 0 0.1 INF INF units box
region f block 0 0.4 -0.03 0 INF INF units box
create_atoms 1 region r
create_atoms 2 region f
mass * 0.2
include ../cdsph_state.inc
set type 1 i_phase 1
set type 2 i_phase 3
set group all d_rho0 2000
set group all sph/rho 2000
pair_style hybrid/overlay sph/rock-damage sph/dp-contact
pair_coeff * * sph/rock-damage 2000 1e9 0.25 0.012 dp ${{dx}}
pair_coeff * * sph/dp-contact {kn if own else 0} {kn if own else 0} 0.5 ${{dx}}
pair_coeff 1 2 sph/dp-contact {kn} {kn} 0.5 ${{dx}}
fix integrate all cdsph/integrate
cdsph/timestep {args}
print "DT $(dt:%.10g)"
"""
    def dt(kn, args="", own=0):
        p = run_lmp(None, tmp_path / f"k{kn}{args.replace(' ', '')}{own}",
                    stdin=deck(kn, args, own))
        return float(p.stdout.split("DT ")[-1].split()[0])
    rock = 0.25 * 0.012 / 774.5966692
    assert dt(1e3) == pytest.approx(rock, rel=1e-8)
    assert dt(1e10) == pytest.approx(0.2 * (0.2 / 1e10) ** 0.5, rel=1e-8)
    assert dt(1e10, own=1) == pytest.approx(0.2 * (0.1 / 1e10) ** 0.5, rel=1e-8)
    assert dt(1e10, "safety 0.5") == pytest.approx(0.1 * (0.2 / 1e10) ** 0.5, rel=1e-8)
    assert dt(1e3, "courant 0.1") == pytest.approx(0.1 * 0.012 / 774.5966692, rel=1e-8)


@pytest.mark.parametrize("args,expected", [
    ("safety", "Illegal cdsph/timestep safety command: missing argument"),
    ("safety -1", "cdsph/timestep safety: expected a number in (0, 10], got -1"),
    ("courant 0", "cdsph/timestep courant: expected a number in (0, 10], got 0"),
    ("speed 2", "cdsph/timestep: unknown keyword 'speed', expected safety or courant"),
])
def test_timestep_rule_bad_input(tmp_path, args, expected):
    from conftest import assert_lammps_error, error_box
    assert_lammps_error(tmp_path, error_box(1) + "pair_style zero 1.0\npair_coeff * *\n"
                        f"cdsph/timestep {args}", expected)


def test_timestep_rule_without_cdsph_styles(tmp_path):
    from conftest import assert_lammps_error, error_box
    assert_lammps_error(tmp_path, error_box(1) + "pair_style zero 1.0\npair_coeff * *\n"
                        "cdsph/timestep", "no CDSPH pair style")


# ---------------------------------------------------------------- silent acceptance (issue 18)

ONE_ROCK = """
fix state all property/atom i_phase i_crack d_rho0 d_wfac d2_S 6 d2_dS 6 ghost yes
create_atoms 1 single 0.5 0.5 0
create_atoms 2 single 0.52 0.5 0
mass * 1
set group all sph/rho 1000
"""


@pytest.mark.parametrize("cmds,expected", [
    # rock of a type the rock pair has no coefficients for: no kernel bonds, silently
    ("set type 1*2 i_phase 1\npair_style hybrid/overlay sph/rock-damage sph/fluid-lj\n"
     "pair_coeff 1 1 sph/rock-damage 2500 1e9 0.25 0.012 dp 0.01\n"
     "pair_coeff * * sph/fluid-lj 1000 20 0.012\nfix i all cdsph/integrate\nrun 0",
     "Pair style sph/rock-damage: intact rock particles (i_phase 1) of type 2 have no "
     "pair_coeff 2 2 of sph/rock-damage"),
    # water of a type the water pair has no coefficients for
    ("set type 1*2 i_phase 0\npair_style hybrid/overlay sph/rock-damage sph/fluid-lj\n"
     "pair_coeff * * sph/rock-damage 2500 1e9 0.25 0.012 dp 0.01\n"
     "pair_coeff 1 1 sph/fluid-lj 1000 20 0.012\nfix i all cdsph/integrate\nrun 0",
     "Pair style sph/fluid-lj: water particles (i_phase 0) of type 2 have no pair_coeff of "
     "sph/fluid-lj"),
    # gravity out of the plane of a 2D run
    ("set type 1*2 i_phase 0\npair_style sph/fluid-lj gravity 0 0 -9.81\n"
     "pair_coeff * * 1000 20 0.012\nfix i all cdsph/integrate\nrun 0",
     "gravity from pair_style (0 0 -9.81) has a z component (-9.81) in a 2D run"),
    ("set type 1*2 i_phase 1\npair_style sph/rock-damage\n"
     "pair_coeff * * 2500 1e9 0.25 0.012 dp 0.01\n"
     "fix f all cdsph/fracture strength * 1e6 30 1e5 weibull 0.001 7",
     "Fix cdsph/fracture weibull: shape m = 0.001 < 1 spreads the strength factors"),
])
def test_silent_acceptance_is_an_error(tmp_path, cmds, expected):
    from conftest import assert_lammps_error, error_box
    assert_lammps_error(tmp_path, error_box(2) + ONE_ROCK + cmds, expected)


@pytest.mark.parametrize("cmds,expected", [
    # dp beyond the support: the artificial stress would be off without a word
    ("pair_coeff * * 2500 1e9 0.25 0.01 dp 0.05",
     "dp = 0.05 is beyond the kernel support 2h = 0.02: the artificial stress is off"),
    # a smoothing length of many spacings
    ("pair_coeff * * 2500 1e9 0.25 0.5 dp 0.01", "h = 0.5 is 50 particle spacings (dp 0.01)"),
    ("pair_coeff * * 2500 1e9 0.25 0.012 dp 0.01\n"
     "compute p all sph/probe 3 3 0 0.01 1000 20",
     "Compute sph/probe p: the point (3, 3, 0) is outside the box: it will read 0 Pa"),
])
def test_doubtful_input_is_warned(tmp_path, cmds, expected):
    from conftest import error_box
    deck = (error_box(2) + ONE_ROCK + "set type 1*2 i_phase 1\npair_style sph/rock-damage\n" +
            cmds + "\nfix i all cdsph/integrate\ntimestep 1e-7\n"
            "thermo_style custom step" + (" c_p[1]" if "sph/probe" in cmds else "") + "\nrun 0\n")
    p = run_lmp(None, tmp_path, stdin=deck, check=False)
    assert p.returncode == 0, p.stdout[-2000:]
    assert "WARNING" in p.stdout and expected in p.stdout, p.stdout[-2000:]
