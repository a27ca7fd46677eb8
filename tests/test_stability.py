"""Issue 7: the stability boundaries that matter, the clumping statistic, and the speed-accuracy
tools. The maps themselves are bench/stability_map.py and bench/speed_accuracy.py (docs/
speed_accuracy.md); these tests pin what the maps found, at the cheapest resolution that shows it."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import launch, stability, tradeoff  # noqa: E402

BENCH = ROOT / "lammps-inputs" / "benchmarks"
A = 0.146
DAM_KE = 1000.0 * 2 * A * A * 9.81 * A          # potential energy of the column above the floor
HYDRO_KE = 0.01 * 1000.0 * 9.81 * 0.5           # 1% of the column's potential energy


def _dam(tmp_path, cfl, **extra):
    return stability.run("dam_break.in", BENCH, {"t_end": 0.6, "cfl": cfl, **extra}, A / 20,
                         tmp_path, f"dam c{cfl}", DAM_KE, [1], clump=False)


def _hydro(tmp_path, deck, cfl, **extra):
    return stability.run(deck, BENCH, {"t_end": 2.0, "cfl": cfl, **extra}, 0.04, tmp_path,
                         f"{deck} c{cfl} {extra}", HYDRO_KE, [1])


def test_nearest_neighbour_statistic_sees_pairs():
    """On a square lattice every nearest neighbour is at dx: the 1st percentile is 1 and nothing is
    clumped; moving every 10th particle onto its neighbour's position +0.1 dx (10% paired) gives a
    clumped fraction of 0.2 (both members of each pair) and a 1st percentile of 0.1 dx."""
    g = np.stack(np.meshgrid(np.arange(20.0), np.arange(20.0)), -1).reshape(-1, 2) * 0.01
    p01, frac = stability.nearest_neighbour(g, 0.01)
    assert abs(p01 - 1.0) < 1e-9 and frac == 0.0
    h = g.copy()
    idx = np.arange(0, 400, 10)
    h[idx] = g[idx + 1] + [0.001, 0.0]
    p01, frac = stability.nearest_neighbour(h, 0.01)
    assert abs(frac - 0.2) < 1e-9
    assert p01 < 0.11


def test_dam_break_courant_boundary(tmp_path):
    """The dam break set sph/fluid-lj's Courant limit 0.15 h/c0. Stability map at dx = a/20, h = 2
    dx, to t = 0.6 s (through the impact on the far wall): 0.15 runs without a warning and with the
    kinetic energy below the potential energy the column can release (measured 35.5 of 61.1 J);
    0.25 diverges, fix cdsph/integrate stops it with its message, and the warning was printed.
    (0.2 holds at a/20 and diverges at a/40 after the impact: docs/validation.md; the limit keeps
    a margin for finer runs.)"""
    ok = _dam(tmp_path, 0.15)
    assert ok.stable, ok.reason
    assert not ok.warned
    assert 0.4 * DAM_KE < ok.ke_max < 0.8 * DAM_KE, ok.ke_max
    bad = _dam(tmp_path, 0.25)
    assert not bad.stable and bad.warned
    assert "diverging" in bad.reason, bad.reason


def test_hydrostatic_courant_boundary_and_stock(tmp_path):
    """Hydrostatic column, dx 0.04 m, h = 2 dx, to 2 s. Ours at Courant 0.15: no warning, at rest
    (kinetic energy below 1% of the potential energy; measured 5e-3 of 49 J), lattice intact
    (1st percentile of nearest-neighbour distance 0.9 dx). Ours at 0.5: warned, stopped as
    diverging. Stock sph/taitwater with the same alpha 0.02 at the same Courant 0.15 blows up
    (its pressure field goes to -93 kPa and the kinetic energy far above the bound): where stock
    fails and ours holds."""
    ok = _hydro(tmp_path, "hydrostatic.in", 0.15)
    assert ok.stable and not ok.warned, ok.reason
    assert ok.nn_p01 > 0.8 and ok.clump_fraction == 0.0
    bad = _hydro(tmp_path, "hydrostatic.in", 0.5)
    assert not bad.stable and bad.warned and "diverging" in bad.reason, bad.reason
    stock = _hydro(tmp_path, "hydrostatic_stock.in", 0.15, alpha=0.02)
    assert not stock.stable, stock


def test_hydrostatic_without_delta_fails(tmp_path):
    """Without delta-SPH the column blows up once the damping stops (t = 1 s), at every Courant
    number of the map, 0.1 included: density diffusion is what keeps ours at rest. It used to
    lose atoms; since the free run no longer starts from the perturbed set-up state of the run
    boundary (issue 18: fix cdsph/integrate's set-up sees the half-step state) it reaches 2 s,
    with a kinetic energy of 7988 J against the map's bound of 49 J (measured 2026-12-15): it
    still fails, by the map's energy criterion."""
    o = _hydro(tmp_path, "hydrostatic.in", 0.1, delta=0)
    assert not o.stable, o
    assert ("Lost atoms" in o.reason or "diverging" in o.reason
            or "kinetic energy" in o.reason), o.reason


def test_tradeoff_records_cost_error_and_failure(tmp_path):
    """One scene point end to end: the hydrostatic column at its default dx = 1/15 m, ours, ours
    without delta-SPH, and stock. Ours settles within the 1% target of the exact bottom pressure
    (measured +0.44%), the cost fields are filled from LAMMPS's log, and the ratios pair ours with
    stock at the same dx. Without delta-SPH the run loses atoms once the damping stops and the
    run keeps LAMMPS's message (at 1/10 m it survives: the sweep's one exception)."""
    sc = tradeoff.SCENES["hydrostatic"]
    runs = tradeoff.sweep(sc, tmp_path, dxs=[1 / 15],
                          variants=["ours wendland", "ours no delta", "stock taitwater"])
    ours, nodelta, stock = runs
    assert ours.ok and stock.ok
    assert abs(ours.error) < 0.01, ours.error
    assert ours.atoms > 0 and ours.steps > 0 and ours.psteps > 1e4 and ours.wall > 0
    assert not nodelta.ok and nodelta.message.startswith("ERROR"), nodelta.message
    (dx, name, speed, err), = tradeoff.ratios(runs)
    assert name == "ours wendland" and dx == 1 / 15
    assert abs(speed - ours.psteps / stock.psteps) < 1e-12


def test_hydrostatic_deck_refuses_dx_that_does_not_divide(tmp_path):
    """The sweep found that dx = 0.08 m (12.5 rows) was 6.5% off only because the lattice cut the
    column short; the deck now stops on such a dx with a message naming it."""
    r = launch.run("hydrostatic.in", BENCH, {"dx": 0.08, "out": tmp_path / "h"}, screen=None)
    assert r.returncode != 0
    assert "hydrostatic deck: dx = 0.08 must divide the depth" in r.output


def test_converged_dx_picks_coarsest_within_tolerance():
    def r(dx, e):
        return tradeoff.Run("s", "v", False, dx, {}, True, "", 1.0, 1.0, 1, 1, 1.0, e)

    runs = [r(0.4, 0.10), r(0.2, 0.03), r(0.1, 0.025), r(0.05, 0.024)]
    assert tradeoff.converged_dx(runs, "v", 0.01) == 0.2
    assert tradeoff.converged_dx(runs, "v", 0.001) is None
    assert tradeoff.converged_dx(runs, "v", 0.1) == 0.4


def _plate(tmp_path, cfl, hfac, t_end=0.13, **extra):
    return stability.run("oscillating_plate.in", BENCH,
                         {"t_end": t_end, "cfl": cfl, "hfac": hfac, **extra}, 0.002, tmp_path,
                         f"plate c{cfl} h{hfac} t{t_end} {extra}", lambda ke: 1.05 * ke[0],
                         [1, 2, 3])


def test_rock_courant_boundary(tmp_path):
    """sph/rock-damage warns above min(0.25 h, 0.3 dp)/c_p. The oscillating plate (dx 2 mm, the
    deck's excess artificial stress) at h = 1.2 dp: Courant 0.25 on h holds without a warning
    (kinetic energy within 5% of the initial, lattice intact); 0.3 is warned and diverges. At
    h = 1.5 dp the limit is 0.3 dp = 0.2 h: 0.25 is warned (the map: it diverges at t ~ 0.3 s,
    test_rock_courant_boundary_h15) and 0.2 is not."""
    ok = _plate(tmp_path, 0.25, 1.2)
    assert ok.stable and not ok.warned, ok.reason
    assert ok.nn_p01 > 0.9, ok.nn_p01
    bad = _plate(tmp_path, 0.3, 1.5)
    assert not bad.stable and bad.warned and "diverging" in bad.reason, bad.reason
    # the warning alone (one step)
    assert _plate(tmp_path, 0.25, 1.5, t_end=1e-5).warned
    assert not _plate(tmp_path, 0.2, 1.5, t_end=1e-5).warned


@pytest.mark.slow
def test_rock_courant_boundary_h15(tmp_path):
    """The map's h = 1.5 dp row (slow: 0.4 s of plate, ~1 min): Courant 0.25 on h diverges (the
    reason the limit is 0.3 dp there), 0.2 holds."""
    bad = _plate(tmp_path, 0.25, 1.5, t_end=0.4)
    assert not bad.stable and bad.warned, bad.reason
    ok = _plate(tmp_path, 0.2, 1.5, t_end=0.4)
    assert ok.stable and not ok.warned, ok.reason
