"""The cdsph package: readers against LAMMPS output, metrics on inputs with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import io, metrics, physics, reference

from conftest import BENCH, run_lmp


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("short")
    run_lmp(BENCH / "dam_break.in", d, {"dx": 0.146 / 10, "t_end": 0.02, "out": d / "db"})
    return d


def test_readers_agree_with_each_other(short_run):
    """The numpy dump reader and MDAnalysis read the same positions; the log reader finds the
    thermo columns and the atom count; the .dat reader names the columns from the last comment."""
    frame = io.read_dump(short_run / "db.final.dump")[-1]
    u = io.universe(short_run / "db.final.dump", extra=["c_rho"])
    assert u.atoms.n_atoms == len(frame["id"])
    order = np.argsort(frame["id"])
    pos = u.atoms.positions[np.argsort(u.atoms.ids)]
    # MDAnalysis stores float32 and puts the box origin at 0 (positions shifted by -lo)
    assert np.allclose(pos[:, 0], frame["x"][order] - frame.box[0, 0], atol=1e-4)
    assert np.allclose(pos[:, 1], frame["y"][order] - frame.box[1, 0], atol=1e-4)
    assert np.allclose(u.trajectory.ts.data["c_rho"][np.argsort(u.atoms.ids)], frame["c_rho"][order],
                       rtol=1e-6)
    lg = io.read_log(short_run / "log.lammps")
    assert lg.atoms[-1] == len(frame["id"])
    assert "v_front" in lg.runs[-1]
    tab = io.read_dat(short_run / "db.dat")
    assert tab.names == ["time", "front", "height"]
    assert abs(tab["front"][0] - 0.146) < 1e-9 and abs(tab["height"][0] - 0.292) < 1e-9


def test_front_error_recovers_a_known_shift():
    """A front that is the experiment delayed by T0 = 0.2 has RMS > 0 raw and ~0 after the shift
    the metric finds, which must be 0.2 (+/- the 0.005 search step)."""
    ko = reference.KOSHIZUKA_OKA_1996
    a = 0.146
    k = np.sqrt(2 * reference.G / a)
    T = np.linspace(0, 3.5, 400)
    Z = np.interp(T + 0.2, ko[:, 0], ko[:, 1])     # runs 0.2 ahead of the experiment
    e = metrics.front_error(T / k, Z * a, a)
    assert e.rms > 0.03
    assert abs(e.shift - 0.2) < 0.006
    assert e.rms_shifted < 0.01


def test_hydrostatic_noise_is_zero_for_exact_field():
    rho0, c0 = 1000.0, 40.0
    y = np.linspace(0.01, 0.99, 50)
    p = reference.hydrostatic_pressure(1.0 - y, rho0, c0)
    rho = physics.tait_density(p, rho0, c0)
    assert metrics.hydrostatic_noise(y, rho, 1.0, rho0, c0, 0.02) < 1e-12
    rng = np.random.default_rng(1)
    noisy = rho * (1 + 1e-4 * rng.standard_normal(len(y)))
    assert metrics.hydrostatic_noise(y, noisy, 1.0, rho0, c0, 0.02) > 1e-3


def test_spatial_noise_sees_checkerboard_not_gradient():
    """A linear pressure field has no noise; a checkerboard on top of it has noise of its
    amplitude (the neighbour mean of a +/- pattern is close to 0)."""
    n = 40
    X, Y = np.meshgrid(np.arange(n) * 0.01, np.arange(n) * 0.01)
    x, y = X.ravel(), Y.ravel()
    p = 1000.0 * y
    assert metrics.spatial_pressure_noise(x, y, p, 0.04, 100.0) < 0.02
    board = 100.0 * (-1.0) ** (np.arange(n)[:, None] + np.arange(n)[None, :]).ravel()
    assert metrics.spatial_pressure_noise(x, y, p + board, 0.04, 100.0) > 0.8
