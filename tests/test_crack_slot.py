"""Issue 17, item 3: water through a crack. crack_slot.in drains a 0.3 m reservoir through a
vertical slot in a barrier of held DPs (the QYS scene's water-DP coupling: cubic, h = 1.5 dx,
repulsion only, r0 = dx). Each run is about 3 s on one rank (t_end 0.4 s) or 1.5 s (0.2 s).

Tolerance of the flow rate: the measured rate q (slope of the passed volume over 0.1-0.4 s)
against the inviscid orifice estimate q_o = w sqrt(2 g head) lies between two ideal-fluid
bounds: the 2D sharp-edged slot's contraction pi/(pi + 2) = 0.611 (Kirchhoff free streamline)
and a frictionless slot flowing full, sqrt((head + L)/head) = sqrt(0.32/0.28) = 1.07 (Bernoulli
to the slot's lower end, L = 4 dx below its entry); 3% more on each side for the counting (one
particle is 1e-4 m^2 of the 78e-4 m^2 passed). Measured: 0.874 with dprange 0.75 at width 1
(docs/validation_fsi.md); today's 0.594 lies below the ideal 0.611 but inside LOW = 0.581 (the
3% counting margin), so the bracket does not separate today's range from the option's: the
option's test is the bracket, today's the blocked 0.5 dx slot.
"""

from __future__ import annotations

import math

import pytest

from cdsph import fsi, io

from conftest import BENCH, error_box, run_lmp

DECK = BENCH / "crack_slot.in"
OPTION = {"fl_opts": "dprange 0.75"}
LOW, HIGH = math.pi / (math.pi + 2) - 0.03, math.sqrt(0.32 / 0.28) + 0.03


def _run(tmp_path, width, t_end=0.4, np=1, **vars_):
    out = tmp_path / f"w{width}".replace(".", "p")
    run_lmp(DECK, tmp_path, {"width": width, "t_end": t_end, "t_dump": 0, "out": out, **vars_},
            np=np)
    return io.read_dat(out.with_suffix(".dat"))


@pytest.mark.parametrize("vars_", [{}, OPTION], ids=["today", "dprange"])
def test_closed_slot_passes_no_water(tmp_path, vars_):
    """An intact barrier (width 0: the DP lattice continues across) lets no water into it, with
    today's range and with the option: no water particle below the barrier and none inside its
    rows (the in-slot flux column is exactly 0 at every output)."""
    tab = _run(tmp_path, 0, t_end=0.2, **vars_)
    assert tab["V_passed"].max() == 0.0
    assert abs(tab["q_slot"]).max() == 0.0


def test_today_blocks_half_dx_and_the_option_opens_it(tmp_path):
    """Today (r0 = dx) a crack of opening 0.5 dx passes no water; with 'dprange 0.75' it does
    (measured 0.51 of the orifice estimate)."""
    assert _run(tmp_path / "today", 0.5)["V_passed"].max() == 0.0
    f = fsi.slot_flow(_run(tmp_path / "option", 0.5, **OPTION))
    assert f.passed > 0.0 and f.ratio > 0.3


def test_option_flow_at_one_dx_within_ideal_orifice_bounds(tmp_path):
    """With 'dprange 0.75' a slot of width 1 dx carries q / (w sqrt(2 g head)) within the ideal
    bounds of the module docstring; the mean in-slot flux agrees with the passed volume's slope
    within 10% (two independent measures of the same rate)."""
    f = fsi.slot_flow(_run(tmp_path, 1, **OPTION))
    assert LOW < f.ratio < HIGH, f
    assert abs(f.q_slot / f.q - 1) < 0.10, f


@pytest.mark.slow
def test_two_ranks_give_the_same_flow(tmp_path):
    """1 and 2 ranks: the same passed volume and the rate within 2% (round-off in the sums'
    order grows in a draining flow; seen: 78 particles both, q 0.6% apart)."""
    a = fsi.slot_flow(_run(tmp_path / "np1", 1, **OPTION))
    b = fsi.slot_flow(_run(tmp_path / "np2", 1, np=2, **OPTION))
    assert abs(a.passed - b.passed) <= 2e-4
    assert abs(a.q / b.q - 1) < 0.02


BOX = error_box(2)


@pytest.mark.parametrize("arg,expected", [
    ("dprange 0", "Pair style sph/fluid-lj dprange: expected a factor in (0,1] on the water-DP "
     "repulsion range r0 (1: r0 itself), got 0"),
    ("dprange 1.5", "Pair style sph/fluid-lj dprange: expected a factor in (0,1] on the water-DP "
     "repulsion range r0 (1: r0 itself), got 1.5"),
    ("dprange nan", "Expected floating point parameter instead of 'nan'"),
    ("dprange", "Illegal pair_style sph/fluid-lj dprange command: missing argument"),
    ("dprange wide", "Expected floating point parameter instead of 'wide'"),
])
def test_bad_dprange_stops_with_a_named_error(tmp_path, arg, expected):
    p = run_lmp(None, tmp_path, stdin=BOX + f"pair_style sph/fluid-lj {arg}\n", check=False,
                timeout=60)
    assert p.returncode > 0
    assert "ERROR" in p.stdout and expected in p.stdout, p.stdout[-1500:]
    assert "sph/fluid-lj" in p.stdout
