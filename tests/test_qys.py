"""Issue 6: the QYS karst-tunnel decks (lammps-inputs/qys), their in-situ stress phase, and the
stage / turning-point detection and sweep runner of cdsph.qys. Runs are coarse (dx 1-2 m) and
short: the full 2 s runs are the sweep of docs/qys.md (pytest -m slow runs one)."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from cdsph import io, qys, report

from conftest import ROOT, mpi_env, run_lmp

QYS = ROOT / "lammps-inputs" / "qys"
PY = ROOT / ".venv" / "bin" / "python"


def eps_counts(log):
    """{fix ID: particles} from the fix cdsph/eps log lines."""
    pat = re.compile(r"fix cdsph/eps (\S+) \(\w+, R_s = [^)]*\) at t = \S+ s: (\d+) particles")
    return {m.group(1): int(m.group(2)) for m in pat.finditer(log)}


# ------------------------------------------------------------------------- every deck runs

@pytest.mark.parametrize("name", qys.SCENARIOS)
def test_every_deck_runs_and_builds_its_geometry(tmp_path, name):
    """Each of the 20 decks balances for 20 steps and runs 20 excavation steps at dx = 1 m. The
    geometry EPS builds matches the scene: cave water count pi 6^2/dx^2 = 113 within 10% and the
    tunnel pi 5^2/2 + 40 = 79.3 m^2 within 10% (lattice rows on a curved edge at 1 m spacing:
    measured 108 and 76), bedding a fifth of the rock (1 m in 5 m) within 3 points (a band that
    crosses the lattice obliquely takes whole particles); the monitors are finite."""
    side, dip = qys.parse(name)
    out = tmp_path / name
    p = run_lmp(QYS / f"{name}.in", tmp_path,
                {"dx": 1.0, "t_balance": 0.0025, "t_end": 0.0025, "out": out, "dt_out": 1.25e-4},
                cwd=QYS)
    c = eps_counts(p.stdout)
    assert abs(c["cave"] / (np.pi * 36) - 1) < 0.10, c
    assert abs((c["dig1"] + c["dig2"]) / (np.pi * 12.5 + 40) - 1) < 0.10, c
    n_rock = 70 * 70
    assert abs(c["bedding"] / n_rock - 0.2) < 0.03, c
    tab = io.read_dat(f"{out}.dat")
    assert tab.names == ["time", "sigma_v", "sigma_h", "disp", "cracks_tensile", "cracks_shear",
                         "cave_p", "cave_v", "sigma_v_rock", "sigma_h_rock", "n_ip", "n_dp"]
    assert len(tab["time"]) >= 10
    for k in tab.names:
        assert np.all(np.isfinite(tab[k])), k
    assert np.all(tab["cave_p"] > 0)          # the cave is full of water at 0.12 MPa and more
    assert f"side {side}, dip {dip} deg" in tab.header[0]
    # the measuring point is the middle of the 2 m between cave wall and tunnel
    xp, yp, rp = qys.probe(tab)
    expect = {"roof": (35, 40.5), "bottom": (35, 29.5), "left": (29, 35), "right": (41, 35)}[side]
    assert (xp, yp, rp) == (*expect, 1.0)


@pytest.mark.parametrize("var,value,expected", [
    ("side", "top", "side must be roof, bottom, left or right, got top"),
    ("dip", "120", "dip must be in [0, 90] deg, got 120"),
])
def test_bad_side_or_dip_is_refused(tmp_path, var, value, expected):
    """The common body names the variable and what it expected."""
    p = run_lmp(QYS / "qys_scene.inc", tmp_path, {"side": "roof", "dip": 0, var: value,
                                                  "out": tmp_path / "x"}, cwd=QYS, check=False)
    assert p.returncode != 0 and expected in p.stdout, p.stdout[-800:]


# ------------------------------------------------------------------------- in-situ stress

@pytest.fixture(scope="module")
def balance(tmp_path_factory):
    """The in-situ phase of qys_roof_45 at dx = 2 m on 1 and 2 ranks, then 40 steps of
    excavation with the strengths on."""
    d = tmp_path_factory.mktemp("balance")
    out = {}
    for n in (1, 2):
        o = d / f"np{n}"
        p = run_lmp(QYS / "qys_roof_45.in", d / f"w{n}",
                    {"dx": 2.0, "t_end": 0.01, "out": o, "dt_out": 2.5e-4}, np=n, cwd=QYS)
        out[n] = (io.read_dat(f"{o}.balance.dat"), io.read_dat(f"{o}.dat"), p.stdout)
    return out


def test_in_situ_stress_reaches_targets(balance):
    """Servo loading ends with the top at 10 MPa and the right side at 5 MPa within 5% (the
    issue's tolerance; the servo's own tol is 1%). The held faces carry the same load: left = right
    within 5%, and bottom = top + the weight per metre of face, g / L times the mass the bottom
    carries: the 70 x 70 m of rock (less the lighter cave water), the two side faces (rollers: their
    weight hangs on the rock by shear) and the bottom face's own three rows (fix gravity acts
    before fix cdsph/load reads the reaction; the top face's weight goes into its servo), within
    the issue's 5%. Measured +2.9% at this dx 2 m (+6.2% at dx 1 m: the servos stop when the faces
    are within 1% while the body still settles under the drag)."""
    bal, _, log = balance[1]
    m = re.search(r"QYS in-situ stress phase ended at t = (\S+) s: top (\S+) Pa, right (\S+) Pa, "
                  r"bottom (\S+) Pa, left (\S+) Pa", log)
    assert m, log[-2000:]
    t_bal, top, rgt, bot, lft = (float(v) for v in m.groups())
    assert t_bal < 1.0 and "servos had not stopped" not in log   # stopped before t_balance
    assert abs(top / 10e6 - 1) < 0.05, top
    assert abs(rgt / 5e6 - 1) < 0.05, rgt
    assert abs(lft / rgt - 1) < 0.05, (lft, rgt)
    L, dx, g, rho = 70.0, 2.0, 9.81, 2500.0
    mass = rho * L * L - (rho - 1000.0) * np.pi * 36 + rho * 3 * dx * L * 3
    weight = mass * g / L
    assert abs((bot - top) / weight - 1) < 0.05, (bot - top, weight)
    # the last balance samples agree with the printed values (the file is the same run)
    assert abs(bal["sigma_top"][-1] / top - 1) < 0.01


def test_no_crack_while_strength_is_off(balance):
    """During the in-situ phase the fracture switch is off: no particle cracks although the
    stress exceeds the strength at the cave wall (3 sigma_v - sigma_h = 25 MPa of hoop stress
    against the default matrix UCS of 11.3 MPa) -- the first excavation steps, with the switch
    on, do crack particles, so a zero here is not for want of stress."""
    _, tab, log = balance[1]
    cb = re.search(r"cracks during the in-situ phase: (\d+)", log)
    assert cb, log[-2000:]
    assert int(cb.group(1)) == 0
    assert tab["cracks_tensile"][-1] + tab["cracks_shear"][-1] > 0


def test_elastic_phase_same_on_1_and_2_ranks(balance):
    """The in-situ phase (strength off: elastic) on 1 and 2 ranks: the same servo history to
    round-off (1e-9 of the 10 MPa target; summation order differs across ranks)."""
    a, b = balance[1][0], balance[2][0]
    assert len(a["time"]) == len(b["time"])
    for k in ("sigma_top", "sigma_right", "sigma_bottom", "sigma_left"):
        assert np.max(np.abs(a[k] - b[k])) < 1e-9 * 10e6, k


# ------------------------------------------------------------------------- stage detection

def synthetic(overall=True, n=2001, t_end=2.0):
    """Monitors with known stages: stress 5 MPa until 0.05 s, elastic rise to 20 MPa at 0.3 s,
    drop to 2 MPa by 0.5 s (half-way down at 0.4 s); cave pressure rising from 0.12 to a TP1 of
    2.8 MPa at 0.6 s, falling to a TP2 of 1.25 MPa at 1.0 s, then recovering; cave speed peaking at
    PP 1.0 s (23.5 m/s, or 2 m/s for a local inrush)."""
    t = np.linspace(0, t_end, n)
    s = np.where(t < 0.05, 5e6, np.where(t < 0.3, 5e6 + 15e6 * (t - 0.05) / 0.25,
                                         np.where(t < 0.5, 20e6 - 18e6 * (t - 0.3) / 0.2, 2e6)))
    p = np.where(t < 0.6, 0.12e6 + (2.8e6 - 0.12e6) * t / 0.6,
                 np.where(t < 1.0, 2.8e6 - 1.55e6 * (t - 0.6) / 0.4,
                          1.25e6 + 0.5e6 * (t - 1.0)))
    vpk = 23.5 if overall else 2.0
    v = vpk * np.exp(-((t - 1.0) / 0.2) ** 2)
    return t, s, p, v


def test_detect_four_stages_on_synthetic_curves():
    """Known answers of synthetic(): II starts when the rise passes 10% of 15 MPa (0.075 s), III
    when the stress has fallen half of the way from the peak to the bottom after it (20 -> 11 MPa:
    0.4 s), TP1 0.6 s /
    2.8 MPa, PP 1.0 s / 23.5 m/s, TP2 the pressure minimum after PP (1.0 s, 1.25 MPa), and
    IV (overall) at TP1. Tolerance: the smoothing window (0.02 s) and one sample (1 ms)."""
    t, s, p, v = synthetic()
    st = qys.detect(t, s, p, v, window=0.02)
    assert st.stage == 4 and st.overall
    assert abs(st.t_II - 0.075) < 0.012
    assert abs(st.t_III - 0.4) < 0.012
    assert abs(st.t_peak - 0.3) < 0.012 and abs(st.s_peak / 20e6 - 1) < 0.02
    assert abs(st.t_TP1 - 0.6) < 0.012 and abs(st.p_TP1 / 2.8e6 - 1) < 0.02
    assert abs(st.t_PP - 1.0) < 0.012 and abs(st.v_PP / 23.5 - 1) < 0.02
    assert st.t_TP2 is not None and abs(st.p_TP2 / 1.25e6 - 1) < 0.02
    assert abs(st.t_IV - st.t_TP1) < 1e-12


def test_detect_local_inrush_and_stable_cases():
    """A slow cave (PP 2 m/s < v_fast 5 m/s) stops at stage III (local inrush, no turn to overall);
    a stress that only rises (no drop) stops at stage II; a flat stress stays in stage I; a stress
    that only falls goes through II and III; with a displacement, III waits for 0.1 m of it."""
    t, s, p, v = synthetic(overall=False)
    st = qys.detect(t, s, p, v)
    assert st.stage == 3 and not st.overall and st.t_III is not None
    rising = 5e6 + 1e7 * t
    st2 = qys.detect(t, rising, p, v)
    assert st2.stage == 2 and st2.t_III is None
    st1 = qys.detect(t, np.full_like(t, 5e6), p, v)
    assert st1.stage == 1 and st1.t_II is None
    # only a fall (5 MPa -> 0 between 0.1 and 0.3 s): II at 10% of it (0.12 s), III at half (0.2 s)
    fall = np.clip(5e6 * (0.3 - t) / 0.2, 0, 5e6)
    st3 = qys.detect(t, fall, p, v)
    assert st3.stage == 3 and abs(st3.t_II - 0.12) < 0.005 and abs(st3.t_III - 0.2) < 0.005
    # stage III needs the blocks to slide: a measuring point that moves 5 cm stays in stage II,
    # one that passes 0.1 m at 0.7 s enters III then
    st4 = qys.detect(t, s, p, v, disp=np.full_like(t, 0.05))
    assert st4.stage == 2 and st4.t_III is None
    st5 = qys.detect(t, s, p, v, disp=0.1 * t / 0.7)
    assert st5.stage == 3 and abs(st5.t_III - 0.7) < 0.002


def test_risk_ranking_and_paper_order(tmp_path):
    """Synthetic runs with stages IV (early), IV (late), III, II rank in that order (ties: larger
    displacement first), and the
    agreement with the paper's order for the roof (45, 60 before 30 before 0, 90) is 100% when
    the order is the paper's and 0% when it is reversed."""
    t, s, p, v = synthetic()
    tl, sl, pl, vl = synthetic(overall=False)

    def res(dip, st):
        return qys.Result(f"qys_roof_{dip}", "roof", dip, st, 0.1, 10, 5, 2.0)

    early = qys.detect(t, s, p, v)
    late = qys.detect(t, s, np.roll(p, 200), np.roll(v, 200))
    local = qys.detect(tl, sl, pl, vl)
    two = qys.detect(t, 5e6 + 1e7 * t, p, v)
    rs = [res(0, two), res(30, local), res(60, late), res(45, early), res(90, two)]
    assert [r.dip for r in qys.rank(rs)][:3] == [45, 60, 30]
    assert qys.order_agreement(rs, "roof") == 1.0
    rev = [res(45, two), res(60, two), res(30, local), res(0, early), res(90, late)]
    assert qys.order_agreement(rev, "roof") == 0.0


def test_stage_change_tells_a_threshold_flip_from_a_change_of_outcome():
    """Runs built by detect() on synthetic curves whose cave speed peaks at 5.7 and 4.7 m/s (the
    two sides of v_fast 5 m/s, both within the 1.25 band) differ by one stage (IV against III):
    a speed-threshold flip; 23.5 against 4.7 m/s is a change of outcome; a measuring point that
    moved 9 cm against 12 cm (d_slide 0.1 m) a slide-threshold flip, 1 cm against 0.66 m a
    change of outcome; two IVs at 10.6 and 10.7 m/s are kept, at 5.5 and 10 m/s kept but
    marginal (the 5.5 m/s run is within the band)."""
    t, s, p, v0 = synthetic()

    def run(vpk, disp):
        st = qys.detect(t, s, p, v0 * vpk / 23.5, disp=np.full_like(t, disp) * (t > 0.35))
        return qys.Result("qys_roof_0", "roof", 0, st, disp, 10, 5, 2.0)

    a, b = run(5.7, 9.1), run(4.7, 9.3)
    assert (a.stages.stage, b.stages.stage) == (4, 3)
    assert qys.stage_change(a, b) == "speed-threshold flip"
    assert qys.stage_change(run(23.5, 9.1), b) == "change of outcome"
    c, d = run(1.0, 0.09), run(1.0, 0.12)
    assert (c.stages.stage, d.stages.stage) == (2, 3)
    assert qys.stage_change(c, d) == "slide-threshold flip"
    assert qys.stage_change(run(1.0, 0.01), run(1.0, 0.66)) == "change of outcome"
    assert qys.stage_change(run(10.6, 9.0), run(10.7, 8.5)) == "kept"
    assert qys.stage_change(run(5.5, 9.0), run(10.0, 8.5)) == "kept, marginal"


# ------------------------------------------------------------------------- sweep and report

@pytest.mark.skipif(shutil.which("mpirun") is None, reason="needs mpirun")
def test_sweep_runs_groups_and_matches_single_runs(tmp_path):
    """Two scenarios under one mpirun of 2 ranks in 2 groups (mpi4py split, one LAMMPS instance
    per group): both finish, the report ranks them, and each .dat equals the same deck run alone
    with build/lmp (the same numbers: one instance per group is the same computation)."""
    names = ["qys_left_0", "qys_bottom_90"]
    vars_ = ["dx=2.0", "t_balance=0.005", "t_end=0.005", "dt_out=2.5e-4"]
    cmd = ["mpirun", "--oversubscribe", "-np", "2", str(PY), "-m", "cdsph.qys", "sweep", *names,
           "--groups", "2", "--outdir", str(tmp_path / "sw")]
    for kv in vars_:
        cmd += ["--var", kv]
    p = subprocess.run(cmd, env=mpi_env(), text=True, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=600, cwd=str(tmp_path))
    assert p.returncode == 0, p.stdout[-3000:]
    assert "2/2 finished" in p.stdout and "[group 0" in p.stdout and "[group 1" in p.stdout
    rep = (tmp_path / "sw" / "report.md").read_text()
    assert "qys_left_0" in rep and "qys_bottom_90" in rep
    for n in names:
        run_lmp(QYS / f"{n}.in", tmp_path / "single", {**dict(kv.split("=") for kv in vars_),
                                                         "out": tmp_path / "single" / n}, cwd=QYS)
        a = io.read_dat(tmp_path / "sw" / f"{n}.dat")
        b = io.read_dat(tmp_path / "single" / f"{n}.dat")
        for k in a.names:
            np.testing.assert_allclose(a[k], b[k], rtol=1e-12, atol=1e-9, err_msg=k)


def test_sweep_refuses_bad_names():
    with pytest.raises(ValueError, match="not a QYS scenario name"):
        qys.parse("qys_top_10")
    p = subprocess.run([str(PY), "-m", "cdsph.qys", "sweep", "qys_roof_15"], text=True,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=mpi_env(), timeout=120)
    assert p.returncode != 0 and "not a QYS scenario name" in p.stdout
    # names only: a folder would run a deck from elsewhere, '..' write outside --outdir (issue 18)
    for bad in [str(QYS / "qys_right_0"), "../qys_right_0", "qys_right_0.in"]:
        p = subprocess.run([str(PY), "-m", "cdsph.qys", "sweep", bad], text=True,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=mpi_env(),
                           timeout=120)
        assert p.returncode != 0 and "not a QYS scenario name" in p.stdout, (bad, p.stdout)


def test_sweep_reports_a_failed_scenario_and_exits(tmp_path):
    """A scenario whose water outruns its sound speed (cave at 3e10 Pa), in a group of 2 ranks:
    the divergence is found on one rank only, but fix cdsph/integrate stops collectively, so both
    ranks of the group leave the run, the sweep says FAILED with the name, goes on and exits 1
    (it hung before: error->one on one rank, the other waiting in a collective)."""
    cmd = ["mpirun", "--oversubscribe", "-np", "2", str(PY), "-m", "cdsph.qys", "sweep",
           "qys_left_0", "--groups", "1", "--outdir", str(tmp_path / "sw"), "--var", "dx=2",
           "--var", "t_balance=0.05", "--var", "t_end=0.01", "--var", "p_cave=3e10"]
    p = subprocess.run(cmd, env=mpi_env(), text=True, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=300, cwd=str(tmp_path))
    assert p.returncode != 0, p.stdout[-3000:]
    assert re.search(r"qys_left_0 FAILED", p.stdout), p.stdout[-3000:]
    assert "0/1 finished" in p.stdout


@pytest.mark.slow
def test_main_scenario_full_run(tmp_path):
    """qys_bottom_60 at its default resolution to 2 s (the main command's run): finishes, the
    particles stay in the box, and the report is written."""
    run_lmp(QYS / "qys_bottom_60.in", tmp_path, {"out": tmp_path / "qys_bottom_60"}, np=2,
            cwd=QYS, timeout=3600)
    tab = io.read_dat(tmp_path / "qys_bottom_60.dat")
    assert abs(tab["time"][-1] - 2.0) < 0.01
    path = report.qys_report([tmp_path / "qys_bottom_60.dat"], tmp_path / "rep")
    assert "qys_bottom_60" in path.read_text() and (tmp_path / "rep" / "qys_bottom_60.png").exists()


def test_smooth_keeps_length_and_mean():
    """The moving average returns one value per sample even when the window is longer than the
    series (a short test run), and keeps a linear ramp's interior values (a centred average)."""
    t = np.linspace(0, 0.01, 11)
    y = 3.0 + 2.0 * t
    s = qys.smooth(t, y, 1.0)
    assert len(s) == len(t)
    s2 = qys.smooth(t, y, 0.003)
    np.testing.assert_allclose(s2[2:-2], y[2:-2], rtol=1e-12)
