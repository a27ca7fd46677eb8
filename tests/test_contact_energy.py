"""The energy pair sph/dp-contact dissipates (issue 15, item 5: contact friction and contact
damping in the energy account): compute pair sph/dp-contact gives the Coulomb slip's loss, the
normal damping's loss and the shear springs' energy; on the sliding block they close the
balance of the gravity's work against the kinetic energy, the springs and the losses."""

from __future__ import annotations

import pytest

from cdsph import io
from conftest import BENCH, run_lmp

EXTRA = """compute ct all pair sph/dp-contact
compute pr all pe pair
variable mb equal mass(block)
variable dpe equal -v_mb*${g}*(xcm(block,y)-${y0})
variable coul equal ${mu}*v_mb*${g}*${ca}*v_s
thermo_style    custom step time v_s v_dpe ke c_pr c_ct[1] c_ct[2] c_ct[3] v_coul
thermo_modify   format float %.12g
"""


@pytest.mark.parametrize("damp", [0.0, 0.3])
def test_sliding_block_energy_balance(tmp_path, damp):
    """sliding_block.in (a 5 x 5 rock block, dx 2 cm, sliding 0.15 m down a 60 deg plate with
    mu 0.2 for 0.2 s), without and with 30% of critical normal damping: the potential energy the
    block loses, m g (y0 - y_cm), equals its kinetic energy + the pair energy (rock strain and
    normal springs) + the slip and damping losses + the shear springs' energy within 1% of the
    loss (measured 0.18% and 0.26%: the leapfrog's first-order work). Both losses are positive,
    the damping's zero without damping. For scale, Coulomb's mu m g cos(60) s is 2.697 / 2.683 J/m
    against the slip loss 2.367 / 2.711 J/m: without damping the contacts chatter and the mean
    normal force falls short of m g cos (measured -12%), with it they do not (+1%)."""
    deck = (BENCH / "sliding_block.in").read_text().replace(
        "thermo_style    custom step time v_s v_vs v_vn ke cpu\n", EXTRA)
    assert EXTRA in deck
    (tmp_path / "sb.in").write_text(deck)
    run_lmp(tmp_path / "sb.in", tmp_path, {"dx": 0.02, "t_end": 0.2, "damp": damp,
                                           "out": tmp_path / "sb", "t_dump": 0}, cwd=BENCH)
    lg = io.read_log(tmp_path / "log.lammps")
    last = {k: lg.thermo(k)[-1] for k in ("v_dpe", "KinEng", "c_pr", "c_ct[1]", "c_ct[2]",
                                          "c_ct[3]", "v_s")}
    assert last["v_s"] > 0.1                                   # it slid
    loss = last["v_dpe"]
    accounted = last["KinEng"] + last["c_pr"] + last["c_ct[1]"] + last["c_ct[2]"] + last["c_ct[3]"]
    assert abs(loss - accounted) < 0.01 * loss, (loss, accounted)
    assert last["c_ct[1]"] > 0.05 * loss
    if damp == 0.0:
        assert last["c_ct[2]"] == 0.0
    else:
        assert last["c_ct[2]"] > 0.0
