"""Units (issue 19): the CDSPH styles are SI only (their constants, defaults and checks are in kg,
m, s and Pa), so each one refuses any other ``units`` style at its init (``init_style`` of the pair
styles, ``init`` of the fixes and computes, the command ``cdsph/timestep`` when it runs) with
``<style> requires units si, got <units>`` (``CDSPH::require_si`` in src/cdsph_util.h). Before,
``units metal`` with these styles ran without a word. Each deck also runs under ``units si`` (the
control: the check does not fire there and the run ends normally)."""

from __future__ import annotations

import re

import pytest

from conftest import ROOT, run_lmp

STATE = f"include {ROOT / 'lammps-inputs' / 'cdsph_state.inc'}\n"
ATOMS = ("create_atoms 1 single 0.5 0.5 0\nmass * 1\nset type 1 i_phase 1\n"
         "set type 1 sph/rho 1000\nset type 1 d_rho0 1000\n")
ZERO = "pair_style zero 0.1\npair_coeff * *\n"
ROCK = "pair_style sph/rock-damage\npair_coeff * * 2500 1e9 0.25 0.01 dp 0.01\n"

# style as named in its message -> the commands that use it (before 'run 0')
STYLES = {
    "Pair style sph/rock-damage": ROCK,
    "Pair style sph/fluid-lj": "pair_style sph/fluid-lj\npair_coeff * * 1000 20 0.01\n",
    "Pair style sph/dp-contact": "pair_style sph/dp-contact\npair_coeff * * 1e6 1e6 0.2 0.01\n",
    "Fix cdsph/integrate": ZERO + "fix i all cdsph/integrate\n",
    "Fix cdsph/fracture": ROCK + "fix f all cdsph/fracture strength 1 5e6 30 1e6\n",
    "Fix cdsph/eps": ZERO + "fix e all cdsph/eps dp disc 0 0 1 radius 0.1\n",
    "Fix cdsph/load": ZERO + "fix l all cdsph/load velocity 0 -1 0 normal y + area 1\n",
    "Compute sph/probe": ZERO + "compute p all sph/probe 0.5 0.5 0 0.1 1000 20\n",
    "Compute cdsph/atom": ZERO + "compute c all cdsph/atom\n",
}
# the command runs after 'run 0' (it initialises LAMMPS itself)
TIMESTEP = ROCK + "run 0\ncdsph/timestep\n"
# the refused decks of the fix and the command that need the rock pair in SI: with it the pair
# style, initialised first, would stop the run before them; stock pair zero takes its place
REFUSED = {"Fix cdsph/fracture": ZERO + "fix f all cdsph/fracture strength 1 5e6 30 1e6\n",
           "cdsph/timestep": TIMESTEP.replace(ROCK, ZERO)}


def deck(units: str | None, commands: str, run: bool = True) -> str:
    """A 2D box of atom style sph with one rock particle and its state, in ``units`` (None: no
    units command, LAMMPS's default lj), then ``commands`` and 'run 0'."""
    head = f"units {units}\n" if units else ""
    return (head + "dimension 2\natom_style sph\nboundary f f p\n"
            "region box block 0 1 0 1 -0.1 0.1\ncreate_box 2 box\n" + STATE + ATOMS + commands
            + ("run 0\n" if run else ""))


def errors(out: str) -> list[str]:
    return re.findall(r"^ERROR(?: on proc \d+)?: (.*)$", out, re.M)


CASES = [(who, deck("metal", REFUSED.get(who, cmds))) for who, cmds in STYLES.items()]
CASES.append(("cdsph/timestep", deck("metal", REFUSED["cdsph/timestep"], run=False)))


@pytest.mark.parametrize("who,text", CASES, ids=[c[0] for c in CASES])
def test_metal_is_refused(tmp_path, who, text):
    p = run_lmp(None, tmp_path, stdin=text, check=False, timeout=60)
    assert p.returncode > 0, p.stdout[-1500:]
    errs = errors(p.stdout)
    assert errs and errs[0].startswith(f"{who} requires units si, got metal"), p.stdout[-1500:]


@pytest.mark.parametrize("who,text",
                         [(who, deck("si", cmds)) for who, cmds in STYLES.items()]
                         + [("cdsph/timestep", deck("si", TIMESTEP, run=False))],
                         ids=list(STYLES) + ["cdsph/timestep"])
def test_si_runs(tmp_path, who, text):
    """The control: the same decks in SI end normally."""
    p = run_lmp(None, tmp_path, stdin=text, check=False, timeout=60)
    assert p.returncode == 0 and not errors(p.stdout), p.stdout[-1500:]


@pytest.mark.parametrize("units", [None, "real", "cgs", "micro", "nano"])
def test_every_other_units_style_is_named(tmp_path, units):
    """lj (LAMMPS's default, a deck without a units command), real, cgs, micro and nano."""
    p = run_lmp(None, tmp_path, stdin=deck(units, TIMESTEP, run=False), check=False, timeout=60)
    errs = errors(p.stdout)
    assert p.returncode > 0 and errs, p.stdout[-1500:]
    assert errs[0].startswith(f"Pair style sph/rock-damage requires units si, got {units or 'lj'}")


def test_two_ranks_stop_cleanly(tmp_path):
    """error->all on every rank: one ERROR line, a non-zero status, no hang."""
    p = run_lmp(None, tmp_path, stdin=deck("metal", STYLES["Fix cdsph/integrate"]), np=2,
                check=False, timeout=60)
    assert p.returncode > 0
    assert errors(p.stdout)[0].startswith("Fix cdsph/integrate requires units si, got metal")
