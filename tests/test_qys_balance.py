"""LAMMPS' static load balance of a multi-resolution QYS run (issue 16, beyond two cores):
`-var loadbalance shift` moves the processor grid's planes (balance 1.05 shift xy 20 1.05) and
changes nothing but the order of the sums."""

from __future__ import annotations

import numpy as np

from cdsph import io
from conftest import ROOT, run_lmp

QYS = ROOT / "lammps-inputs" / "qys"
VARS = {"dx": 2.0, "dx_fine": 1.0, "t_balance": 0.01, "t_end": 0.01, "t_dump": 0}


def test_shift_balance_evens_the_ranks_and_keeps_the_answer(tmp_path):
    """qys_left_0 with 1 m windows in a 2 m field on 2 ranks: the sidewall cave's window lies
    left of the tunnel's, so the regular grid (an x cut at the middle) gives one rank more
    particles; the shift balance brings the imbalance factor (LAMMPS' max over mean particles
    per rank) under 1.05, its own threshold, and every column of <out>.dat equals the unbalanced
    run's to 1e-9 of its scale (the same physics; only the summation order differs: measured
    2e-11, in sigma_h; the test first asked 1e-12 and was widened to 1e-9 after that measurement,
    the band-edge bug having been fixed first). Before fix cdsph/eps counted a particle on a bedding band's edge as
    inside whatever the last bit of its coordinates, the shifted grid gave 22 coarse particles
    another bedding type (300 instead of 322) and the face stress 1.8% apart."""
    out = {}
    for lb in ("none", "shift"):
        run_lmp(QYS / "qys_left_0.in", tmp_path / lb, {**VARS, "loadbalance": lb,
                                                       "out": tmp_path / lb / "q"},
                np=2, cwd=QYS)
        out[lb] = io.read_dat(tmp_path / lb / "q.dat")
    log = (tmp_path / "shift" / "log.lammps").read_text()
    line = next(ln for ln in log.splitlines() if "initial/final imbalance factor" in ln)
    before, after = (float(v) for v in line.split("=")[1].split())
    assert before > 1.05 and after < 1.05, line
    for col in out["none"].names:
        a, b = np.asarray(out["none"][col]), np.asarray(out["shift"][col])
        scale = max(np.abs(a).max(), 1e-30)
        assert np.abs(a - b).max() <= 1e-9 * scale, col


def test_unknown_loadbalance_is_refused(tmp_path):
    p = run_lmp(QYS / "qys_left_0.in", tmp_path, {"loadbalance": "rcb", "out": tmp_path / "q"},
                check=False, cwd=QYS)
    assert p.returncode != 0
    assert "QYS deck: loadbalance must be none or shift, got rcb" in p.stdout
