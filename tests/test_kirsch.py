"""qys_kirsch.in (issues 16 and 17): a circular opening of radius 5 m in the QYS domain under
sv = 10 MPa and sh = 5 MPa, elastic, against Kirsch's closed form.

Metrics fixed before the runs (the issues' wording): the hoop stress at the crown and at the
sidewall as the deck writes it (mean over a 1 m neighbourhood of the wall) against the header's
Kirsch reference over the same particles, within 5% at the default spacing; the last quarter of
the rows static; no principal tension above 0.5 MPa anywhere. Measured at the default dx 1 m
(2026-12-15): crown -37%, sidewall -22% (dx 0.5 m: -12% and -11%), static to 0.01%, largest
tension 2.8 MPa at the stair corners of the lattice-cut opening and at the domain's corners.
With ``-var servo rings`` (fix cdsph/load's ``measure``) the servos set the far field, the mean
stress of the full rings r = 8 ... 33 m, to Kirsch's sv and sh (tests below, at dx 2 m).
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


# ------------------------------------------------------- servo on the interior: -var servo rings

def ring_run(tmp, np_):
    """qys_kirsch.in at dx 2 m (1,554 particles) with both servos on the rock of the full rings
    r = 8 ... 33 m: the thermo's last values and the final stresses."""
    from cdsph import io

    run_lmp(QYS / "qys_kirsch.in", tmp, cwd=QYS, np=np_, timeout=300,
            vars={"out": tmp / "k", "t_dump": 0, "dx": 2.0, "t_end": 1.0, "servo": "rings"})
    lg = io.read_log(tmp / "log.lammps")
    last = {k: float(lg.thermo(k)[-1]) for k in ("f_ltop[1]", "f_ltop[5]", "f_lrgt[1]",
                                                  "f_lrgt[5]")}
    f = io.read_dump(tmp / "k.stress.dump")[-1].data
    return last, f


@pytest.fixture(scope="module")
def rings(tmp_path_factory):
    return {n: ring_run(tmp_path_factory.mktemp(f"rings{n}"), n) for n in (1, 2)}


def test_rings_servo_delivers_kirsch_far_field(rings):
    """fix cdsph/load ... measure: the servos follow the rings' mean stress, not the faces'
    reaction. On a full ring Kirsch's mean sigma_yy is sv and its mean sigma_xx is sh at every
    radius (the cos 2 theta and sin 2 theta terms average out), so at the end the rings carry
    10 and 5 MPa within 0.5% (the servos' tolerance 0.2%, plus what the field drifts after they
    stop: 0.1% measured), read from the particles' own stresses (compute cdsph/atom, final
    positions) and from the fixes' measure (vector 5), which agree within 0.2% (a few particles
    cross r = 8 or 33 m between the group's definition and the end). The faces' reactions are
    higher by the share their rows carry: at dx 2 m more than 5%."""
    last, f = rings[1]
    r = np.hypot(f["x"] - 35.0, f["y"] - 35.0)
    sel = (f["i_phase"] == 1) & (r > 8.0) & (r < 33.0)
    syy, sxx = -f["c_cs[2]"][sel].mean(), -f["c_cs[1]"][sel].mean()
    assert abs(syy / 10e6 - 1) < 0.005 and abs(sxx / 5e6 - 1) < 0.005, (syy, sxx)
    assert abs(last["f_ltop[5]"] / syy - 1) < 0.002 and abs(last["f_lrgt[5]"] / sxx - 1) < 0.002
    assert last["f_ltop[1]"] > 1.05 * last["f_ltop[5]"], last


def test_rings_servo_weights_by_volume_across_bands(tmp_path):
    """With a window of 1 m particles in 2 m rock (margin 12 m) the rings r = 8 ... 33 m span
    both bands, and a plain mean over particles counts the window's four times per area. The
    servos follow the volume-weighted mean (V = m / rho), so the rings' volume-weighted stress is
    Kirsch's volume-weighted mean at the same particles within 0.5%, the uniform test's tolerance
    (measured 2026-12-25: +0.25% / -0.16%; with a plain-mean servo, the measure before that day,
    +2.10% / -0.14%, and Kirsch's own plain mean over these particles is -0.46% / +0.23% off sh
    and sv)."""
    from cdsph import io
    from cdsph.reference import kirsch_xy

    run_lmp(QYS / "qys_kirsch.in", tmp_path, cwd=QYS, timeout=300,
            vars={"out": tmp_path / "k", "t_dump": 0, "dx": 2.0, "dx_fine": 1.0, "t_end": 1.0,
                  "servo": "rings"})
    f = io.read_dump(tmp_path / "k.stress.dump")[-1].data
    r = np.hypot(f["x"] - 35.0, f["y"] - 35.0)
    sel = (f["i_phase"] == 1) & (r > 8.0) & (r < 33.0)
    vol = f["mass"][sel] / f["c_rho_k"][sel]
    assert vol.max() > 3.5 * vol.min()      # both bands in the rings
    kxx, kyy = kirsch_xy(f["x"][sel], f["y"][sel])
    eh = np.average(-f["c_cs[1]"][sel], weights=vol) / np.average(kxx, weights=vol) - 1
    ev = np.average(-f["c_cs[2]"][sel], weights=vol) / np.average(kyy, weights=vol) - 1
    assert abs(eh) < 0.005 and abs(ev) < 0.005, (eh, ev)


def test_rings_servo_same_on_two_ranks(rings):
    """The measure is a sum over ranks (MPI_Allreduce): 2 ranks give the same far field and
    reactions within 1e-6 (round-off in the sum's order; the servos stop at the same step)."""
    (a, fa), (b, fb) = rings[1], rings[2]
    for k in a:
        assert abs(a[k] / b[k] - 1) < 1e-6, (k, a[k], b[k])
    ia, ib = np.argsort(fa["id"]), np.argsort(fb["id"])
    np.testing.assert_allclose(fb["c_cs[2]"][ib], fa["c_cs[2]"][ia], rtol=1e-6, atol=1e-3 * 1e6)


@pytest.mark.parametrize("name,value,expected", [
    ("servo", "reaction", "servo must be face, interior or rings, got reaction"),
    ("faces", "half", "faces must be split or full, got half"),
])
def test_bad_face_options_are_refused_by_name(tmp_path, name, value, expected):
    """The deck stops (quit 1, before the box exists) naming the variable and what it expected."""
    p = run_lmp(QYS / "qys_kirsch.in", tmp_path, cwd=QYS, check=False,
                vars={name: value, "out": tmp_path / "x"})
    assert p.returncode != 0 and expected in p.stdout, p.stdout[-800:]
    assert "Created" not in p.stdout


def hoop_last_quarter(tmp, vars_, np_):
    """qys_kirsch.in's crown and sidewall hoop stress, the mean of the last quarter of its rows."""
    run_lmp(QYS / "qys_kirsch.in", tmp, cwd=QYS, np=np_, timeout=1800,
            vars={"out": tmp / "k", "t_dump": 0, **vars_})
    rows = np.loadtxt(tmp / "k.dat", comments="#")
    last = rows[rows[:, 0] >= 0.75 * rows[-1, 0]]
    return last[:, 1].mean(), last[:, 2].mean()


@pytest.mark.slow
def test_window_gives_the_uniform_hoop_stress_with_the_far_field_servoed(tmp_path):
    """Issue 16 item 3 at dx_fine 0.4 m: a 0.4 m window (margin 12 m) in 0.8 m rock gives the
    crown's and the sidewall's hoop stress of the uniform 0.4 m run within 2% (the issue's
    tolerance), with both runs' far field servoed to Kirsch's (-var servo rings). Measured
    2026-12-25 (bench/multires.py --dx 0.8 --dx-fine 0.4 --t-end 1.2 --var servo=rings, the
    volume-weighted servo): -1.22% and +0.56%; with the scene's face servos the sidewall misses
    (-3.42%: the coarse faces' rows take more of the load). About 5 minutes on 2 ranks."""
    common = {"t_end": 1.2, "servo": "rings"}
    uni = hoop_last_quarter(tmp_path / "uniform", {**common, "dx": 0.4}, 2)
    two = hoop_last_quarter(tmp_path / "bands", {**common, "dx": 0.8, "dx_fine": 0.4}, 2)
    dev = np.array(two) / np.array(uni) - 1
    assert np.all(np.abs(dev) < 0.02), f"crown {dev[0]:+.2%}, sidewall {dev[1]:+.2%}"
