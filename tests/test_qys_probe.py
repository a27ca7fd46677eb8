"""Issue 17 item 5: the QYS rock probe (lammps-inputs/qys/qys_scene.inc's columns sigma_v_rock,
sigma_h_rock, n_ip, n_dp after the 8 older ones; docs/qys.md#the-rock-probe-issue-17-item-5) and
its analysis in cdsph.qys / cdsph.report / cdsph.plots, which read both the old 8-column tables
and the new ones. Short runs of qys_roof_0 at dx 1 m (a few seconds each)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cdsph import io, qys, report

from conftest import ROOT, run_lmp

QYS = ROOT / "lammps-inputs" / "qys"
SHORT = {"dx": 1.0, "t_balance": 0.02, "t_end": 0.05, "t_dump": 0}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """qys_roof_0 at the lab factor 0.107329 (the decks' default before issue 17: its two probe IPs
    crack near 0.036 s) on 1 rank, and
    with the strengths x 0.05 / 0.107329 (-var sfac 0.05: they crack within 4 ms) on 1 and 2
    ranks."""
    d = tmp_path_factory.mktemp("qys_probe")
    out = {}
    for key, extra, n in (("default", {"sfac": 0.107329}, 1), ("weak1", {"sfac": 0.05}, 1),
                          ("weak2", {"sfac": 0.05}, 2)):
        o = d / key
        run_lmp(QYS / "qys_roof_0.in", d / f"w_{key}", {**SHORT, **extra, "out": o}, np=n, cwd=QYS)
        out[key] = io.read_dat(f"{o}.dat")
    return out


def test_new_columns_follow_the_old_ones(runs):
    tab = runs["default"]
    assert tab.names == list(qys.COLUMNS + qys.ROCK_COLUMNS)
    assert qys.has_rock_probe(tab)
    for k in tab.names:
        assert np.all(np.isfinite(tab[k])), k
    # the disc (r 1 m about (35, 40.5)) holds the one row of rock between cave and crown at dx 1
    assert tab["n_ip"][0] == 2 and tab["n_dp"][0] == 0
    # the IP-only probe reads 0 exactly when no IP is left
    for k in ("sigma_v", "sigma_h"):
        assert np.all((tab[k] == 0) == (tab["n_ip"] == 0)), k


def test_rock_probe_equals_the_ip_probe_while_no_dp_is_in_it(runs):
    """The same particles, the compute's rock stress (-P I + S degraded by the damage, which is
    0 in mode brittle) against the deck's hand formula (K (rho/rho0 - 1) - S from the density and
    d2_S): equal to round-off (measured 9e-15 relative)."""
    tab = runs["default"]
    w = tab["n_dp"] == 0
    assert w.sum() >= 5 and np.all(tab["n_ip"][w] > 0)
    for k in ("sigma_v", "sigma_h"):
        np.testing.assert_allclose(tab[f"{k}_rock"][w], tab[k][w], rtol=1e-12,
                                   atol=1e-12 * np.max(np.abs(tab[k])), err_msg=k)


def test_rock_probe_carries_the_dp_contact_stress_where_the_ip_probe_reads_0(runs):
    """With sfac 0.05 both IPs of the disc crack within 4 ms; from then the IP-only probe reads
    0 (the "fake zeros") while the rock probe reads the stress the two DPs' contacts carry: the
    tangential sigma_h at 0.7-4.3 MPa (measured; it is compressed along the rock between cave and
    tunnel), sigma_v (across, a free-faced direction) at most 0.16 MPa."""
    tab = runs["weak1"]
    w = (tab["n_ip"] == 0) & (tab["n_dp"] > 0)
    assert w.sum() >= 10
    assert np.all(tab["sigma_h"][w] == 0) and np.all(tab["sigma_v"][w] == 0)
    rock = tab["sigma_h_rock"][w]
    assert np.mean(rock != 0) > 0.9
    # the DPs carry a compressive stress along the barrier: the in-situ stress there is of order
    # sh = 5 MPa, so a mean above a tenth of it (0.5 MPa) is load, not contact noise. (The 0.5 MPa
    # floor was set after the run had been seen, measured 0.7-4.3 MPa; the argument came later.)
    assert np.mean(rock) > 0.1 * 5.0e6


def test_rock_probe_same_on_1_and_2_ranks(runs):
    """Every column, the new ones included, on 1 and 2 ranks: the same to round-off, 1e-9 of each
    column's own scale (its largest magnitude on one rank: Pa for the stresses, m for disp, m/s
    for cave_v); the crack counts and particle counts exactly."""
    a, b = runs["weak1"], runs["weak2"]
    assert a.names == b.names and len(a["time"]) == len(b["time"])
    for k in a.names:
        if k in ("cracks_tensile", "cracks_shear", "n_ip", "n_dp"):
            np.testing.assert_array_equal(a[k], b[k], err_msg=k)
        else:
            scale = max(np.max(np.abs(a[k])), 1e-30)
            assert np.max(np.abs(a[k] - b[k])) <= 1e-9 * scale, k


def _write(path, tab, names):
    lines = [f"# {h}" for h in tab.header] + ["# " + " ".join(names)]
    rows = np.column_stack([tab[k] for k in names])
    lines += [" ".join(repr(float(v)) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_analysis_reads_old_and_new_tables(runs, tmp_path):
    """The same run as a 12-column table and cut to the old 8 columns: the same stages (they
    follow the IP-only monitor stress), the rock probe's numbers only for the new one, and the
    report and figure written for both."""
    tab = runs["weak1"]
    new = _write(tmp_path / "qys_roof_0.dat", tab, tab.names)
    old_dir = tmp_path / "old"
    old_dir.mkdir()
    old = _write(old_dir / "qys_roof_0.dat", tab, list(qys.COLUMNS))
    rn, ro = qys.analyse(new), qys.analyse(old)
    assert rn.stages == ro.stages
    assert rn.s_peak_paper == ro.s_peak_paper is not None
    assert ro.s_peak_rock is None and ro.t_no_ip is None and ro.s_rock_no_ip is None
    assert rn.t_no_ip is not None and rn.s_rock_no_ip > 0.5e6 and rn.s_peak_rock > 0
    # the paper's component for a roof cave is sigma_v, the tangential (monitor) one sigma_h
    assert qys.paper_name("roof") == "sigma_v" and qys.monitor_name("roof") == "sigma_h"
    assert qys.paper_name("left") == "sigma_h" and qys.monitor_name("left") == "sigma_v"
    for dat, d in ((new, tmp_path / "rep_new"), (old, tmp_path / "rep_old")):
        md = report.qys_report([dat], d).read_text()
        assert "## Monitors" in md and "sigma_h" in md and "sigma_v" in md
        assert (d / "qys_roof_0.png").exists()
        rec = json.loads((d / "results.json").read_text())[0]
        assert ("s_rock_no_ip" in rec) and ((rec["s_rock_no_ip"] is None) == (dat == old))


def test_softening_monitor_reads_the_stress_the_rock_carries(tmp_path):
    """Mode softening: a damaged IP keeps its elastic trial stress in d2_S while the momentum
    equation takes the stress degraded by its damage D. The IP monitor (sigma_v, sigma_h: the
    stage detection's) must read the degraded one. qys_roof_90 at dx 1 m with a short in-situ
    phase: both probe IPs reach D = 1 by 0.02 s while still IPs; the monitor then follows the
    rock probe (the compute's stress) to round-off, and has shed most of its peak (measured 0.34
    of 8.1 MPa; the trial stress read before the fix rose to 37 MPa instead)."""
    o = tmp_path / "soft"
    run_lmp(QYS / "qys_roof_90.in", tmp_path / "w", {**SHORT, "t_end": 0.02, "t_dump": 0.01,
                                                       "fracture": "softening", "out": o},
            cwd=QYS)
    tab = io.read_dat(f"{o}.dat")
    last = io.read_dump(f"{o}.dump")[-1].data
    r = np.hypot(last["x"] - 35.0, last["y"] - 40.5)
    ips = (r <= 1.0) & (last["i_phase"] == 1)
    assert ips.sum() == 2 and np.all(last["damage"][ips] >= 0.99)    # broken, still IPs
    assert np.all(tab["n_dp"] == 0) and np.all(tab["n_ip"] > 0)
    for k in ("sigma_v", "sigma_h"):
        np.testing.assert_allclose(tab[k], tab[f"{k}_rock"], rtol=1e-12,
                                   atol=1e-12 * np.max(np.abs(tab[k])), err_msg=k)
    assert tab["sigma_h"][-1] < 0.1 * tab["sigma_h"].max()
