"""qys_kirsch.in (issues 16 and 17): a circular opening of radius 5 m in the QYS domain under
sv = 10 MPa and sh = 5 MPa, elastic, against Kirsch's closed form.

Metrics fixed before the runs (the issues' wording): the hoop stress at the crown and at the
sidewall as the deck writes it (mean over a 1 m neighbourhood of the wall) against the header's
Kirsch reference over the same particles, within 5% at the default spacing; the last quarter of
the rows static; no principal tension above 0.5 MPa anywhere. Measured at the default dx 1 m
(2026-12-15): crown -37%, sidewall -22% (dx 0.5 m: -12% and -11%), static to 0.01%, largest
tension 2.8 MPa at the stair corners of the lattice-cut opening and at the domain's corners.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from conftest import ROOT, run_lmp

QYS = ROOT / "lammps-inputs" / "qys"


@pytest.fixture(scope="module")
def kirsch(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("kirsch")
    run_lmp(QYS / "qys_kirsch.in", tmp, cwd=QYS, vars={"out": tmp / "k", "t_dump": 0},
            timeout=600)
    text = (tmp / "k.dat").read_text()
    ref = re.search(r"# reference \(Kirsch\): sigma_t_crown = ([-0-9.e+]+) Pa, "
                    r"sigma_t_wall = ([-0-9.e+]+) Pa", text)
    assert ref, text[:500]
    lines = [ln for ln in text.splitlines() if ln.startswith("#")]
    assert lines[-1].split()[1:] == ["time", "sigma_t_crown", "sigma_t_wall", "u_crown", "u_wall",
                                     "max_tension"]
    rows = np.loadtxt(tmp / "k.dat", comments="#")
    last = rows[rows[:, 0] >= 0.75 * rows[-1, 0]]
    return {"ref": (float(ref.group(1)), float(ref.group(2))), "last": last}


def kirsch_hoop(r, theta, a=5.0, sv=10e6, sh=5e6):
    return 0.5 * (sh + sv) * (1 + a * a / r ** 2) - 0.5 * (sh - sv) * (1 + 3 * a ** 4 / r ** 4) * \
        np.cos(2 * theta)


def test_reference_is_kirsch_over_the_neighbourhood(kirsch):
    """The header's reference lies between Kirsch's hoop stress at the wall and 1 m into the rock
    (it is a mean over particles in r = a ... a + 1 m, within 0.2 rad of the axis)."""
    crown, wall = kirsch["ref"]
    lo_c, hi_c = sorted(kirsch_hoop(r, np.pi / 2 + d) for r in (5.0, 6.0) for d in (0.0, 0.2))[::3]
    lo_w, hi_w = sorted(kirsch_hoop(r, d) for r in (5.0, 6.0) for d in (0.0, 0.2))[::3]
    assert lo_c <= crown <= hi_c and lo_w <= wall <= hi_w


def test_static_over_the_last_quarter(kirsch):
    last = kirsch["last"]
    for col in (1, 2, 3, 4):
        spread = np.ptp(last[:, col]) / abs(last[:, col].mean())
        assert spread < 0.01, f"column {col}: {spread:.3%} over the last quarter"


@pytest.mark.xfail(strict=True, reason="measured at dx 1 m: crown -37%, sidewall -22% (dx 0.5 m: "
                   "-12%, -11%); the 2.4 m kernel support smears the concentration over 2 "
                   "particles per neighbourhood and the lattice-cut wall is a staircase")
def test_hoop_stress_within_five_percent_of_kirsch(kirsch):
    mean = kirsch["last"][:, 1:3].mean(axis=0)
    err = mean / np.array(kirsch["ref"]) - 1
    assert np.all(np.abs(err) < 0.05), f"crown {err[0]:+.1%}, sidewall {err[1]:+.1%}"


@pytest.mark.xfail(strict=True, reason="measured 2.8 MPa at dx 1 m: the stair corners of the "
                   "lattice-cut opening and the domain's corners carry tension")
def test_no_tension_above_half_a_megapascal(kirsch):
    assert kirsch["last"][:, 5].max() < 0.5e6, f"{kirsch['last'][:, 5].max():.4g} Pa"
