"""The stress of a discontinuous particle (issue 17, item 5: no fake zeros and no stale stress once
the rock has cracked): compute cdsph/atom gives a DP what its contacts carry (Love-Weber,
-W_i / V_i with W_i half of r_ij f_ij over its contacts, from pair sph/dp-contact), against a
closed form and LAMMPS' own virial, on 1, 2 and 3 ranks, and its errors."""

from __future__ import annotations

import re

import pytest

from conftest import ROOT, assert_lammps_error, error_box, run_lmp

STATE = ROOT / "lammps-inputs" / "cdsph_state.inc"

KN, EPS, DX = 1.0e8, 0.01, 0.01

# a periodic square lattice of DPs of spacing a = dx (1 - eps) with d0 = dx: each DP touches its
# four nearest neighbours (the diagonal ones at sqrt(2) a are beyond d0) with the normal force
# kn dx eps, so sigma_xx = sigma_yy = -(1/V) 2 (1/2) a kn dx eps = -kn eps (1 - eps) with
# V = m/rho = dx^2 (a DP's volume at its crack: its density is frozen)
LATTICE = f"""
units si
dimension 2
atom_style sph
boundary p p p
atom_modify map array
newton on
region box block 0 $({20 * DX}*(1-{EPS})) 0 $({20 * DX}*(1-{EPS})) -0.5 0.5 units box
create_box 1 box
lattice sq $({DX}*(1-{EPS})) origin 0.5 0.5 0.0
create_atoms 1 box
mass 1 $(2500*{DX}^2)
include {STATE}
set type 1 i_phase 2
set type 1 sph/rho 2500
set type 1 d_rho0 2500
pair_style sph/dp-contact
pair_coeff * * {KN} {KN} 0.5 {DX}
compute cd all cdsph/atom sxx syy sxy {{mode}}
compute mn all reduce min c_cd[1] c_cd[2]
compute mx all reduce max c_cd[1] c_cd[2]
compute sm all reduce sum c_cd[1] c_cd[2] c_cd[3]
variable ref equal -{KN}*{EPS}*(1-{EPS})
variable vsum equal c_sm[1]*{DX}^2
compute pv all pressure NULL virial
variable wsum equal -c_pv[1]*vol
thermo_style custom step c_mn[1] c_mx[1] c_mn[2] c_mx[2] c_sm[3] v_ref v_vsum v_wsum
thermo_modify format float %.15g
run 0
"""


def _thermo(text):
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.split()[:2] == ["Step", "c_mn[1]"])
    return [float(v) for v in lines[k + 1].split()[1:]]


@pytest.mark.parametrize("np_", [1, 2, 3])
def test_dp_contact_stress_of_a_compressed_lattice(tmp_path, np_):
    """Every DP of the uniformly compressed lattice reads sigma_xx = sigma_yy = -kn eps (1 - eps)
    and no shear, to 1e-12 of the stress (a sum of four equal forces: round-off), on 1, 2 and 3
    ranks (the ghosts' halves of the contacts summed onto their owners); and the sum over the DPs
    of V sigma_xx equals -P_xx times the box area, LAMMPS' own virial of the same contacts, to
    1e-12 (the two are the same contacts counted two ways)."""
    p = run_lmp(None, tmp_path, stdin=LATTICE.replace("{mode}", ""), np=np_)
    log = (tmp_path / "log.lammps").read_text()
    mn_x, mx_x, mn_y, mx_y, sxy, ref, vsum, wsum = _thermo(log)
    tol = 1e-12 * abs(ref)
    for v in (mn_x, mx_x, mn_y, mx_y):
        assert abs(v - ref) < tol, (v, ref, p.stdout[-800:])
    assert abs(sxy) < 400 * tol
    assert abs(vsum - wsum) < 1e-12 * abs(wsum)


def test_dp_frozen_keeps_the_stress_at_the_crack(tmp_path):
    """'dp frozen' gives a DP the rock state it had when it cracked; here no rock style models
    it, so the compute warns and reads 0, where 'dp contact' (the default with sph/dp-contact)
    reads the contact stress."""
    run_lmp(None, tmp_path, stdin=LATTICE.replace("{mode}", "dp frozen"))
    log = (tmp_path / "log.lammps").read_text()
    assert _thermo(log)[:4] == [0.0, 0.0, 0.0, 0.0]
    assert "0 water, 0 rock and 400 DP particles are of types that no CDSPH pair style models" \
        in re.sub(r"\s+", " ", log)


@pytest.mark.parametrize("tail, expected", [
    ("compute c all cdsph/atom pressure dp foo",
     "Compute cdsph/atom dp: expected contact or frozen, got 'foo'"),
    ("compute c all cdsph/atom pressure dp", "compute cdsph/atom dp"),
])
def test_dp_keyword_errors(tmp_path, tail, expected):
    """A bad 'dp' value names the keyword and what it takes."""
    assert_lammps_error(tmp_path, error_box(1) + f"include {STATE}\n" + tail, expected)


def test_dp_contact_needs_the_contact_style(tmp_path):
    """'dp contact' without pair sph/dp-contact is refused at the run: a DP would touch
    nothing."""
    deck = LATTICE.replace("pair_style sph/dp-contact", "pair_style sph/rock-damage") \
        .replace(f"pair_coeff * * {KN} {KN} 0.5 {DX}", f"pair_coeff * * 2500 1e9 0.25 {1.2 * DX}") \
        .replace("{mode}", "dp contact")
    assert_lammps_error(tmp_path, deck, "Compute cdsph/atom dp contact: needs pair style "
                        "sph/dp-contact")
