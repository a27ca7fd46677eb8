"""Malformed input to every CDSPH style (issue 18, item 9): each case feeds one bad variant to
build/lmp and checks that LAMMPS stops with an ``ERROR:`` line that contains the expected text
(what is wrong: the offending argument or what was expected) and names the command, in the
message itself or in the ``Last input line:`` that LAMMPS prints after it. A crash (signal, an
uncaught C++ exception that aborts without an ERROR line), a hang (the 60 s timeout) or a silent
acceptance (exit status 0) fails the case.

Styles: pair sph/rock-damage, sph/fluid-lj and sph/dp-contact, fix cdsph/integrate,
cdsph/fracture, cdsph/eps and cdsph/load, compute sph/probe and the command cdsph/timestep. The
kinds of malformation: missing arguments, a word where a number is expected, out-of-range values
(negative, zero, nan, inf, beyond double), unknown keywords, trailing extra values, bad type
indices (0, > ntypes, misused '*'), bad keyword values, missing per-atom state, incompatible
combinations. None repeats a case of test_rock.py, test_water.py, test_contact.py, test_fsi.py,
test_submodels.py or test_progressive.py.

Where a style did not give a proper named error, the case was a strict xfail saying what
happened; the 13 the first run of this file found are fixed (the type-range check of
cdsph_util.h's type_bounds, fix cdsph/integrate's density, water-style and single-fix checks,
mode-softening keywords in mode brittle, fix cdsph/load's mode keywords, fix cdsph/eps rho0, a
NaN gravity). A new one goes in with the xfail helper below.

Generic messages of LAMMPS' own parsers (utils::numeric, inumeric, logical, bounds: "Expected
floating point parameter instead of 'x'", "Numeric index 3 is out of bounds (1-2)") pass: they
name the offending argument, and the command is the echoed input line.
"""

from __future__ import annotations

import re

import pytest

from conftest import ROOT, error_box, run_lmp

TIMEOUT = 60    # s per LAMMPS run: a hang fails the case

BOX = error_box(2)    # a 2D box of atom style sph with 2 atom types and no atoms
ATOMIC = BOX.replace("atom_style sph", "atom_style atomic")
STATE = f"include {ROOT / 'lammps-inputs' / 'cdsph_state.inc'}\n"
PHASE = "fix state all property/atom i_phase ghost yes\n"
ATOMS = "create_atoms 1 single 0.5 0.5 0\nmass * 1\n"    # one particle, for the init checks
RUN = ATOMS + "run 0"


def missing(cmd):
    """utils::missing_cmd_args' message for ``cmd``."""
    return f"Illegal {cmd} command: missing argument"


def word(value, kind="floating point"):
    """utils::numeric / inumeric / logical's message for a word where a value is expected."""
    return f"Expected {kind} parameter instead of '{value}'"


def huge(value):
    """utils::numeric's message for a number beyond double (inf, or an underflow)."""
    return f"Floating point number {value} in input script or data file is out of range"


def xfail(reason):
    return {"marks": pytest.mark.xfail(strict=True, reason=reason)}



# ---------------------------------------------------------------------------- pair sph/rock-damage

RS = "pair_style sph/rock-damage "
RC = "pair_style sph/rock-damage\npair_coeff * * "
ROCK_OK = RC + "2500 1e9 0.25 0.01 dp 0.01\n"
ROCK = [
    (RS + "kernel", missing("pair_style sph/rock-damage kernel")),
    (RS + "artform", missing("pair_style sph/rock-damage artform")),
    (RS + "gradient", missing("pair_style sph/rock-damage gradient")),
    (RS + "gradient exact",
     "Pair style sph/rock-damage gradient: expected 'corrected' or 'standard', got 'exact'"),
    (RS + "artstress -0.1 4",
     "Pair style sph/rock-damage artstress: expected epsilon in [0,1] (0 off), got -0.1"),
    (RS + "artstress 0.3 0",
     "Pair style sph/rock-damage artstress: expected exponent n > 0, got 0"),
    (RS + "artstress high 4", word("high")),
    (RS + "artstress nan 4", word("nan")),
    (RS + "smooth yes", "Pair style sph/rock-damage: unknown keyword 'smooth', expected kernel, "
     "artstress, artform or gradient"),
    (RS + "kernel cubic wendland", "Pair style sph/rock-damage: unknown keyword 'wendland'"),
    (RC + "0 1e9 0.25 0.01", "Pair coeff sph/rock-damage: rho0 must be > 0 (kg/m^3), got 0"),
    (RC + "2500 0 0.25 0.01",
     "Pair coeff sph/rock-damage: Young's modulus E must be > 0 (Pa), got 0"),
    (RC + "2500 1e9 -1 0.01",
     "Pair coeff sph/rock-damage: Poisson ratio nu must be in (-1, 0.5), got -1"),
    (RC + "2500 1e9 0.25 0",
     "Pair coeff sph/rock-damage: h must be > 0 (smoothing length, m), got 0"),
    (RC + "granite 1e9 0.25 0.01", word("granite")),
    (RC + "2500 1e999 0.25 0.01", huge("1e999")),
    (RC + "2500 1e9 0.25 0.01 dp", missing("pair_coeff sph/rock-damage dp")),
    (RC + "2500 1e9 0.25 0.01 dp 0", "Pair coeff sph/rock-damage: dp must be > 0, got 0"),
    (RC + "2500 1e9 0.25 0.01 beta1 -1", "Pair coeff sph/rock-damage: beta1 must be >= 0, got -1"),
    (RC + "2500 1e9 0.25 0.01 beta2 nan", word("nan")),
    (RC + "2500 1e9 0.25 0.01 dp 0.01 beta1", missing("pair_coeff sph/rock-damage beta1")),
    (RS + "\npair_coeff 0 0 2500 1e9 0.25 0.01", "Invalid range string: 0"),
    (RS + "\npair_coeff 1 3 2500 1e9 0.25 0.01", "Numeric index 3 is out of bounds (1-2)"),
    (RS + "\npair_coeff 2*1 * 2500 1e9 0.25 0.01", "Numeric index 2 is out of bounds (1-1)"),
    (RS + "\npair_coeff ** * 2500 1e9 0.25 0.01",
     "Pair coeff sph/rock-damage: expected a type or a type range N, *, N*, *M or N*M, got '**'"),
    (ROCK_OK + RUN, "Pair style sph/rock-damage requires the per-atom integer vector 'phase'"),
    ("fix state all property/atom d_phase d2_S 6 d2_dS 6 ghost yes\n" + ROCK_OK + RUN,
     "Pair style sph/rock-damage requires the per-atom integer vector 'phase'"),
    ("fix state all property/atom i_phase d2_S 6 d2_dS 6\n" + ROCK_OK + RUN,
     "Pair style sph/rock-damage requires per-atom 'phase' on ghost atoms"),
    ("fix state all property/atom i_phase d2_S 3 d2_dS 6 ghost yes\n" + ROCK_OK + RUN,
     "Pair style sph/rock-damage requires the per-atom array 'S' of 6 columns"),
    ("fix state all property/atom i_phase d2_S 6 ghost yes\n" + ROCK_OK + RUN,
     "Pair style sph/rock-damage requires the per-atom array 'dS' of 6 columns"),
    (STATE + RS + "\npair_coeff 1 1 2500 1e9 0.25 0.01 dp 0.01\n"
     "pair_coeff 2 2 2500 1e9 0.25 0.01 dp 0.01\n" + RUN,
     "Pair style sph/rock-damage: pair_coeff for types 1 2 is not set"),
    ((ATOMIC, RS), "Pair style sph/rock-damage requires atom_style sph (per-atom rho, drho, vest)"),
]

# ---------------------------------------------------------------------------- pair sph/fluid-lj

FS = "pair_style sph/fluid-lj "
FC = "pair_style sph/fluid-lj\npair_coeff * * "
FLUID_UNKNOWN = ("Pair style sph/fluid-lj: unknown keyword '{}', expected kernel, delta, hydro, "
                 "xsph, gravity, wall, ip, dp or dprange")
FLUID = [
    (FS + "kernel", missing("pair_style sph/fluid-lj kernel")),
    (FS + "hydro", missing("pair_style sph/fluid-lj hydro")),
    (FS + "hydro maybe", word("maybe", "boolean")),
    (FS + "xsph", missing("pair_style sph/fluid-lj xsph")),
    (FS + "xsph 1.5", "Pair style sph/fluid-lj xsph: expected a coefficient in [0,1] (0 switches "
     "XSPH off), got 1.5"),
    (FS + "xsph lots", word("lots")),
    (FS + "delta -0.1", "Pair style sph/fluid-lj delta: expected a coefficient in [0,1] (0 "
     "switches delta-SPH off), got -0.1"),
    (FS + "delta nan", word("nan")),
    (FS + "wall", missing("pair_style sph/fluid-lj wall")),
    (FS + "ip", missing("pair_style sph/fluid-lj ip")),
    (FS + "gravity", missing("pair_style sph/fluid-lj gravity")),
    (FS + "gravity 0 g 0", word("g")),
    (FS + "gravity down", missing("pair_style sph/fluid-lj gravity (fix, none or gx gy gz)")),
    (FS + "kernel cubic 0.1", FLUID_UNKNOWN.format("0.1")),
    (FC + "0 20 0.01", "Pair coeff sph/fluid-lj: rho0 must be > 0 (kg/m^3), got 0"),
    (FC + "1000 0 0.01", "Pair coeff sph/fluid-lj: c0 must be > 0 (m/s), got 0"),
    (FC + "1000 20 -0.01",
     "Pair coeff sph/fluid-lj: h must be > 0 (smoothing length, m), got -0.01"),
    (FC + "1000 fast 0.01", word("fast")),
    (FC + "1000 20 0.01 beta -1", "Pair coeff sph/fluid-lj: beta must be >= 0, got -1"),
    (FC + "1000 20 0.01 mu -1e-3", "Pair coeff sph/fluid-lj: mu must be >= 0, got -0.001"),
    (FC + "1000 20 0.01 chi -1", "Pair coeff sph/fluid-lj: chi must be >= 0, got -1"),
    (FC + "1000 20 0.01 r0 -0.005", "Pair coeff sph/fluid-lj: r0 must be >= 0, got -0.005"),
    (FC + "1000 20 0.01 mu viscous", word("viscous")),
    (FC + "1000 20 0.01 mu", missing("pair_coeff sph/fluid-lj mu")),
    (FC + "1000 20 0.01 chi 1 r0", missing("pair_coeff sph/fluid-lj r0")),
    (FS + "\npair_coeff 3 3 1000 20 0.01", "Numeric index 3 is out of bounds (1-2)"),
    (FS + "\npair_coeff 0 1 1000 20 0.01", "Invalid range string: 0"),
    (FS + "\npair_coeff x * 1000 20 0.01",
     "Pair coeff sph/fluid-lj: expected a type or a type range N, *, N*, *M or N*M, got 'x'"),
    (FS + "\npair_coeff 1-2 * 1000 20 0.01",
     "Pair coeff sph/fluid-lj: expected a type or a type range N, *, N*, *M or N*M, got '1-2'"),
    (PHASE + FS + "\npair_coeff 1 1 1000 20 0.01\npair_coeff 2 2 1000 20 0.01\n" + RUN,
     "Pair style sph/fluid-lj: pair_coeff for types 1 2 is not set"),
    ("fix state all property/atom d_phase ghost yes\n" + FC + "1000 20 0.01\n" + RUN,
     "Pair style sph/fluid-lj requires the per-atom integer vector 'phase'"),
    # fix gravity normalises (0, 0, -1) in the plane in 2D: 0/0, a NaN gravity
    (PHASE + FC + "1000 20 0.01\nfix g all gravity 9.81 vector 0 0 -1\nfix i all cdsph/integrate\n"
     "timestep 1e-5\n" + ATOMS + "set type 1 sph/rho 1000\nrun 1",
     "Pair style sph/fluid-lj: gravity from fix g is not a number"),
]

# ---------------------------------------------------------------------------- pair sph/dp-contact

DS = "pair_style sph/dp-contact "
DC = "pair_style sph/dp-contact\npair_coeff * * "
DP_OK = DC + "1e6 1e6 0.2 0.01\n"
DP = [
    (DS + "walls", missing("pair_style sph/dp-contact walls")),
    (DS + "walls 2", word("2", "boolean")),
    (DS + "yes", "Pair style sph/dp-contact: unknown keyword 'yes', expected walls"),
    (DS + "walls no 1", "Pair style sph/dp-contact: unknown keyword '1', expected walls"),
    (DS + "start", missing("pair_style sph/dp-contact start")),
    (DS + "start loaded",
     "Pair style sph/dp-contact start: expected 'overlap' or 'unloaded', got 'loaded'"),
    (DS + "neighbors", missing("pair_style sph/dp-contact neighbors")),
    (DS + "neighbors full",
     "Pair style sph/dp-contact neighbors: expected 'contact' or 'all', got 'full'"),
    (DC + "1e6 -1e6 0.2 0.01",
     "Pair coeff sph/dp-contact: shear stiffness ks must be >= 0, got -1e6"),
    (DC + "stiff 1e6 0.2 0.01", word("stiff")),
    (DC + "1e6 1e6 rough 0.01", word("rough")),
    (DC + "1e6 1e6 0.2 -0.01", "Pair coeff sph/dp-contact: contact distance d0 = (R_i + R_j)/2 "
     "must be > 0 (m), got -0.01"),
    (DC + "1e6 1e6 0.2 nan", word("nan")),
    (DC + "1e6 1e6 0.2 0.01 damp", missing("pair_coeff sph/dp-contact damp")),
    (DC + "1e6 1e6 0.2 0.01 damp -0.1", "Pair coeff sph/dp-contact damp: expected a fraction of "
     "critical damping in [0, 1), got -0.1"),
    (DC + "1e6 1e6 0.2 0.01 damp 1", "Pair coeff sph/dp-contact damp: expected a fraction of "
     "critical damping in [0, 1), got 1"),
    (DC + "1e6 1e6 0.2 0.01 damp lots", word("lots")),
    (DC + "1e6 1e6 0.2 0.01 0.3",
     "Pair coeff sph/dp-contact: unknown keyword '0.3', expected damp"),
    (DC + "1e6 1e6 0.2 0.01 damp 0.3 0.5",
     "Pair coeff sph/dp-contact: unknown keyword '0.5', expected damp"),
    (DS + "\npair_coeff 1 3 1e6 1e6 0.2 0.01", "Numeric index 3 is out of bounds (1-2)"),
    (DS + "\npair_coeff 0 * 1e6 1e6 0.2 0.01", "Invalid range string: 0"),
    (DS + "\npair_coeff *1* * 1e6 1e6 0.2 0.01",
     "Pair coeff sph/dp-contact: expected a type or a type range N, *, N*, *M or N*M, got '*1*'"),
    ("fix state all property/atom i_phase\n" + DP_OK + RUN,
     "Pair style sph/dp-contact requires per-atom 'phase' on ghost atoms"),
    ("fix state all property/atom d_phase ghost yes\n" + DP_OK + RUN,
     "Pair style sph/dp-contact requires the per-atom integer vector 'phase'"),
    ((ATOMIC, PHASE + DP_OK + RUN),
     "Pair style sph/dp-contact requires atom_style sph (per-atom vest)"),
]

# ---------------------------------------------------------------------------- fix cdsph/integrate

FI = "fix i all cdsph/integrate "
WATER1 = "set type 1 i_phase 0\nset type 1 sph/rho 1000\n"
INTEGRATE_UNKNOWN = "Fix cdsph/integrate: unknown keyword '{}', expected vmax, check or rock"
INTEGRATE = [
    (FI + "vmax", missing("fix cdsph/integrate vmax")),
    (FI + "vmax 0",
     "Fix cdsph/integrate vmax: expected 'sound', 'off' or a speed > 0 (m/s), got 0"),
    (FI + "vmax fast", word("fast")),
    (FI + "vmax nan", word("nan")),
    (FI + "vmax -inf", word("-inf")),
    (FI + "check -1", "Fix cdsph/integrate check: expected a step interval >= 0, got -1"),
    (FI + "check 2.5", word("2.5", "integer")),
    (FI + "check often", word("often", "integer")),
    (FI + "sound", INTEGRATE_UNKNOWN.format("sound")),
    (FI + "10", INTEGRATE_UNKNOWN.format("10")),
    (FI + "vmax 10 20", INTEGRATE_UNKNOWN.format("20")),
    (FI + "vmax sound check 1 vmax", missing("fix cdsph/integrate vmax")),
    (FI + "rock", missing("fix cdsph/integrate rock")),
    (FI + "rock wilkins",
     "Fix cdsph/integrate rock: expected 'halfstep' or 'leapfrog', got 'wilkins'"),
    (PHASE + FI + "rock leapfrog\n" + ATOMS + WATER1 + "run 0",
     "Fix cdsph/integrate rock leapfrog: needs pair style sph/rock-damage"),
    (FI + "\n" + RUN, "Fix cdsph/integrate requires the per-atom integer vector 'phase'"),
    ("fix state all property/atom d_phase\n" + FI + "\n" + RUN,
     "Fix cdsph/integrate requires the per-atom integer vector 'phase'"),
    (PHASE + FI + "\n" + ATOMS + "set type 1 i_phase -1\nrun 0",
     "Fix cdsph/integrate: atom 1 has i_phase -1: expected 0 (water), 1 (rock), 2 (DP) or 3"),
    (PHASE + FI + "\n" + ATOMS + "set type 1 i_phase 4\nrun 0",
     "Fix cdsph/integrate: atom 1 has i_phase 4: expected 0 (water)"),
    (PHASE + FI + "\nfix d all deform 1 x scale 1.1 remap v\n" + RUN,
     "Fix cdsph/integrate does not support fix deform with remap v"),
    ((ATOMIC, FI), "Fix cdsph/integrate requires atom_style sph (per-atom rho, drho, vest)"),
    (PHASE + FI + "\n" + ATOMS + "set type 1 i_phase 0\nrun 0",
     "Fix cdsph/integrate: atom 1 (i_phase 0) has the density sph/rho = 0: expected > 0"),
    (PHASE + FI + "\nfix i2 all cdsph/integrate\n" + ATOMS + WATER1 + "run 0",
     "Fix cdsph/integrate i: 2 fixes cdsph/integrate are defined (i and i2): use one"),
    (STATE + ROCK_OK + FI + "\n" + ATOMS + WATER1 + "run 0",
     "is water (i_phase 0) but no pair style models water of that type"),
]

# ---------------------------------------------------------------------------- fix cdsph/fracture

FF = "fix f all cdsph/fracture "
MC = FF + "strength 1 5e6 30 1e6 "
STRENGTH_ARGS = ("fix cdsph/fracture strength (type, then mohr-coulomb: cohesion c (Pa), friction "
                 "angle phi (degrees), tensile strength sigma_t (Pa))")
FRACTURE = [
    (FF, "Fix cdsph/fracture needs at least one 'strength type c phi sigma_t'"),
    (FF + "strength", missing(STRENGTH_ARGS)),
    (FF + "strength 1 5e6 30", missing(STRENGTH_ARGS)),
    (FF + "strength 1 -5e6 30 1e6",
     "Fix cdsph/fracture strength: cohesion must be >= 0 (Pa), got -5e6"),
    (FF + "strength 1 5e6 -1 1e6",
     "Fix cdsph/fracture strength: friction angle must be in [0, 90) degrees, got -1"),
    (FF + "strength 1 5e6 90 1e6",
     "Fix cdsph/fracture strength: friction angle must be in [0, 90) degrees, got 90"),
    (FF + "strength 1 5e6 30 -1e6",
     "Fix cdsph/fracture strength: tensile strength must be >= 0 (Pa), got -1e6"),
    (FF + "strength 1 5e6 steep 1e6", word("steep")),
    (FF + "strength 1 nan 30 1e6", word("nan")),
    (FF + "strength 0 5e6 30 1e6", "Invalid range string: 0"),
    (FF + "strength 3 5e6 30 1e6", "Numeric index 3 is out of bounds (1-2)"),
    (FF + "strength rock 5e6 30 1e6",
     "Fix cdsph/fracture strength: expected a type or a type range N, *, N*, *M or N*M, got "
     "'rock'"),
    (FF + "strength ** 5e6 30 1e6",
     "Fix cdsph/fracture strength: expected a type or a type range N, *, N*, *M or N*M, got '**'"),
    (MC + "5", "Fix cdsph/fracture: unknown keyword '5', expected criterion, strength, weibull"),
    (MC + "weibull 20", missing("fix cdsph/fracture weibull (m seed)")),
    (MC + "weibull 20 -7", "Fix cdsph/fracture weibull: seed must be a positive integer, got -7"),
    (MC + "weibull 20 1.5", word("1.5", "integer")),
    (MC + "weibull twenty 5", word("twenty")),
    (MC + "switch maybe", word("maybe", "boolean")),
    (MC + "smooth", missing("fix cdsph/fracture smooth")),
    (MC + "every 0", "Fix cdsph/fracture every: expected a step interval > 0, got 0"),
    (MC + "every 1.5", word("1.5", "integer")),
    (MC + "criterion", missing("fix cdsph/fracture criterion")),
    (MC + "mode", missing("fix cdsph/fracture mode")),
    (MC + "mode softening energy 1 fifty 500", word("fifty")),
    (MC + "mode brittle energy 1 50 500", "Fix cdsph/fracture energy: fracture energies are used "
     "by 'mode softening' only (mode brittle given)"),
    (MC + "weibull 20 5 vref 0",
     "Fix cdsph/fracture vref: expected the Weibull reference volume > 0"),
    (MC + "band 2", "Fix cdsph/fracture band: used by 'mode softening' only"),
    (MC + "open dp", "Fix cdsph/fracture open: used by 'mode softening' only"),
    (PHASE + MC + "\n" + RUN, "Fix cdsph/fracture requires the per-atom integer vector 'crack'"),
    ("fix state all property/atom i_phase i_crack ghost yes\n" + MC + "\n" + RUN,
     "Fix cdsph/fracture requires the per-atom floating-point vector 'wfac'"),
    ("fix state all property/atom i_phase i_crack d_wfac ghost yes\n" + MC + "\n" + RUN,
     "Fix cdsph/fracture requires the per-atom array 'S' of 6 columns"),
    (STATE + "pair_style zero 0.1\npair_coeff * *\n" + MC + "\n" + RUN,
     "Fix cdsph/fracture requires pair style sph/rock-damage"),
    ("fix state all property/atom i_phase i_crack d_wfac d2_S 6 d2_dS 6 ghost yes\n" + ROCK_OK
     + MC + "mode softening energy 1 50 500\n" + RUN,
     "Fix cdsph/fracture mode softening requires the per-atom floating-point vector 'dmg'"),
    (STATE + ROCK_OK + MC + "\nfix_modify f switch", missing("fix_modify cdsph/fracture switch")),
    (STATE + ROCK_OK + MC + "\nfix_modify f switch maybe", word("maybe", "boolean")),
    (STATE + ROCK_OK + MC + "\nfix_modify f smooth yes",
     "Fix f cdsph/fracture does not support fix_modify smooth command"),
]

# ---------------------------------------------------------------------------- fix cdsph/eps

FE = STATE + "fix e all cdsph/eps "
EPS_UNKNOWN = ("Fix cdsph/eps: unknown contour or keyword '{}', expected segment, polyline, "
               "circle, arc, disc, polygon, layers, radius, at or region")
EPS = [
    (FE + "type", missing("fix cdsph/eps (action contour ...)")),
    (FE + "type 0 disc 0 0 1", "Fix cdsph/eps type: atom type 0 is out of range 1-2"),
    (FE + "type 1.5 disc 0 0 1", word("1.5", "integer")),
    (FE + "type two disc 0 0 1", word("two", "integer")),
    (FE + "type 2 rho0 -5 disc 0 0 1",
     "Fix cdsph/eps type 2 rho0: expected a density > 0 (kg/m^3), got -5"),
    (FE + "type 2 rho0 dense disc 0 0 1", word("dense")),
    (FE + "type 2 rho0",
     "Illegal fix cdsph/eps type T rho0 (density) command: missing argument"),
    (FE + "water 2", missing("fix cdsph/eps water (T P)")),
    (FE + "water 3 0 disc 0 0 1", "Fix cdsph/eps water: atom type 3 is out of range 1-2"),
    (FE + "water 2 deep disc 0 0 1", word("deep")),
    (FE + "delete", missing("fix cdsph/eps (action contour ...)")),
    (FE + "dp circle 0 0 0", "Fix cdsph/eps circle: radius must be > 0, got 0"),
    (FE + "dp circle 0 0", missing("fix cdsph/eps circle (xc yc r)")),
    (FE + "dp arc 0 0 -1 0 90", "Fix cdsph/eps arc: radius must be > 0, got -1"),
    (FE + "dp arc 0 0 1 0", missing("fix cdsph/eps arc (xc yc r a1 a2)")),
    (FE + "dp layers 30 0 0.1 0 0", "Fix cdsph/eps layers: spacing must be > 0 (m), got 0"),
    (FE + "dp layers 30 0.1 0.05 0",
     missing("fix cdsph/eps layers (dip spacing thickness x0 y0)")),
    (FE + "dp polyline 1 0 0", "Fix cdsph/eps polyline: expected at least 2 points, got N = 1"),
    (FE + "dp polygon -3 0 0 1 1 1 0",
     "Fix cdsph/eps polygon: expected at least 3 points, got N = -3"),
    (FE + "dp polygon three 0 0 1 1 1 0", word("three", "integer")),
    (FE + "dp polyline", missing("fix cdsph/eps polyline (N x1 y1 ... xN yN)")),
    (FE + "dp segment 0 0 1 one", word("one")),
    (FE + "dp disc nan 0 1", word("nan")),
    (FE + "dp disc 0 0 inf", word("inf")),
    (FE + "dp disc 0 0 1 7", EPS_UNKNOWN.format("7")),
    (FE + "dp disc 0 0 1 radius", missing("fix cdsph/eps radius (R)")),
    (FE + "dp disc 0 0 1 at", missing("fix cdsph/eps at (setup or a time T)")),
    (FE + "dp disc 0 0 1 at -1", "Fix cdsph/eps at: expected 'setup' or a time >= 0 (s), got -1"),
    (FE + "dp disc 0 0 1 at nan", word("nan")),
    (FE + "dp disc 0 0 1 region", missing("fix cdsph/eps region (ID)")),
    ("fix e all cdsph/eps dp disc 0 0 1 radius 0.1\n" + RUN,
     "Fix cdsph/eps requires the per-atom integer vector 'phase'"),
    ("fix state all property/atom i_phase\nfix e all cdsph/eps dp disc 0 0 1 radius 0.1\n" + RUN,
     "Fix cdsph/eps requires per-atom 'phase' on ghost atoms"),
    ("region r block 0 1 0 1 INF INF\n" + FE + "dp disc 0 0 1 region r radius 0.1\n"
     "region r delete\n" + RUN, "Fix cdsph/eps region: region ID 'r' does not exist"),
    ((ATOMIC, PHASE + "fix e all cdsph/eps water 1 100 disc 0 0 1 radius 0.1\n" + RUN),
     "Fix cdsph/eps water requires atom_style sph (per-atom rho)"),
]

# ---------------------------------------------------------------------------- fix cdsph/load

FL = "fix l all cdsph/load "
VEL = FL + "velocity 0 -1 0 normal y + "
SERVO = FL + "servo y + target 1e6 gain 1 vmax 1 area 1 "
FACE = missing("fix cdsph/load (direction and +/-)")
LOAD = [
    (FL, missing("fix cdsph/load (velocity, servo or absorb)")),
    (FL + "velocity 0 -1", missing("fix cdsph/load velocity (vx vy vz)")),
    (FL + "velocity 0 down 0 normal y + area 1", word("down")),
    (FL + "velocity 0 nan 0 normal y + area 1", word("nan")),
    (FL + "servo", FACE),
    (FL + "servo y", FACE),
    (FL + "servo y up target 1e6 gain 1 vmax 1 area 1",
     "Fix cdsph/load: expected the face's outward normal sign + or -, got 'up'"),
    (FL + "velocity 0 -1 0 normal y", FACE),
    (FL + "velocity 0 -1 0 normal q + area 1",
     "Fix cdsph/load: expected direction x, y or z, got 'q'"),
    (FL + "velocity 0 -1 0 normal y 1 area 1",
     "Fix cdsph/load: expected the face's outward normal sign + or -, got '1'"),
    (VEL + "area", missing("fix cdsph/load area")),
    (VEL + "area 0", "Fix cdsph/load area: expected a value > 0, got 0"),
    (VEL + "area big", word("big")),
    (VEL + "area 1 tangential", missing("fix cdsph/load tangential")),
    (VEL + "area 1 ramp -1", "Fix cdsph/load ramp: expected a duration >= 0 (s), got -1"),
    (VEL + "area 1 ramp", missing("fix cdsph/load ramp")),
    (VEL + "area 1 ramp slow", word("slow")),
    (SERVO + "ramp 1e-3", "Fix cdsph/load ramp: only with 'velocity'"),
    (SERVO + "hold 0", "Fix cdsph/load hold: expected steps >= 1, got 0"),
    (SERVO + "hold 2.5", word("2.5", "integer")),
    (SERVO + "hold", missing("fix cdsph/load hold")),
    (SERVO + "tol 0", "Fix cdsph/load tol: expected a value > 0, got 0"),
    (SERVO + "gain -1", "Fix cdsph/load gain: expected a value > 0, got -1"),
    (FL + "servo y + target 0 gain 1 vmax 1 area 1", "Fix cdsph/load target: expected a value > 0, "
     "got 0"),
    (FL + "servo z + target 1e6 gain 1 vmax 1 area 1\n" + RUN,
     "Fix cdsph/load l: normal z in a 2D run: expected x or y"),
    ((ATOMIC, VEL + "area 1\n" + RUN), "Fix cdsph/load requires atom_style sph"),
    (SERVO + "normal x +", "Fix cdsph/load servo: 'normal' is for velocity mode"),
    (VEL + "area 1 target 1e6",
     "Fix cdsph/load velocity: 'target' is a servo keyword (target, gain, vmax, tol, hold)"),
    (SERVO + "measure", missing("fix cdsph/load measure")),
    (SERVO + "measure nogroup",
     "Fix cdsph/load measure: expected a group ID, got 'nogroup' (no such group)"),
    (VEL + "area 1 measure all", "Fix cdsph/load velocity: 'measure' is a servo keyword"),
    (PHASE + "pair_style zero 1.0\npair_coeff * *\n" + SERVO + "measure all\n" + RUN,
     "Fix cdsph/load l measure: needs pair style sph/rock-damage"),
    (STATE + ROCK_OK + SERVO + "measure all\n" + RUN,
     "Fix cdsph/load l measure: group all holds no intact rock particle"),
]

# ---------------------------------------------------------------------------- compute sph/probe

CP = "compute p all sph/probe "
PR = CP + "0 0 0 0.1 1000 20 "
PROBE = [
    (CP, missing("compute sph/probe (x y z h rho0 c0)")),
    (CP + "0 0 0 0 1000 20", "Compute sph/probe: h must be > 0 (m), got 0"),
    (CP + "0 0 0 0.1 0 20", "Compute sph/probe: rho0 must be > 0 (kg/m^3), got 0"),
    (CP + "0 0 0 0.1 -1000 20", "Compute sph/probe: rho0 must be > 0 (kg/m^3), got -1000"),
    (CP + "0 0 0 0.1 1000 0", "Compute sph/probe: c0 must be > 0 (m/s), got 0"),
    (CP + "0 0 0 0.1 1000 -20", "Compute sph/probe: c0 must be > 0 (m/s), got -20"),
    (CP + "x 0 0 0.1 1000 20", word("x")),
    (CP + "0 0 0 small 1000 20", word("small")),
    (CP + "0 0 0 0.1 water 20", word("water")),
    (CP + "0 nan 0 0.1 1000 20", word("nan")),
    (CP + "0 0 0 0.1 1000 inf", word("inf")),
    (CP + "0 0 0 0.1 1e999 20", huge("1e999")),
    (PR + "kernel", missing("compute sph/probe kernel")),
    (PR + "7", "Compute sph/probe: unknown keyword '7', expected kernel"),
    (PR + "kernel cubic extra", "Compute sph/probe: unknown keyword 'extra', expected kernel"),
    (PR + "gamma 7", "Compute sph/probe: unknown keyword 'gamma', expected kernel"),
    (PR + "kernel Wendland",
     "Compute sph/probe: unknown kernel 'Wendland', expected 'cubic' or 'wendland'"),
    ("compute p nogroup sph/probe 0 0 0 0.1 1000 20", "Could not find compute group ID"),
    ((ATOMIC, PR), "Compute sph/probe requires atom_style sph (per-atom rho)"),
]

# ---------------------------------------------------------------------------- cdsph/timestep

TS = "pair_style zero 1.0\npair_coeff * *\ncdsph/timestep "
RANGE = "cdsph/timestep {}: expected a number in (0, 10], got {}"
TS_UNKNOWN = "cdsph/timestep: unknown keyword '{}', expected safety or courant"
TIMESTEP = [
    (TS + "courant", missing("cdsph/timestep courant")),
    (TS + "safety 0", RANGE.format("safety", 0)),
    (TS + "safety 11", RANGE.format("safety", 11)),
    (TS + "courant -0.1", RANGE.format("courant", -0.1)),
    (TS + "courant 10.5", RANGE.format("courant", 10.5)),
    (TS + "safety half", word("half")),
    (TS + "safety nan", word("nan")),
    (TS + "courant inf", word("inf")),
    (TS + "safety 1e400", huge("1e400")),
    (TS + "courant 1e-400", huge("1e-400")),
    (TS + "0.5", TS_UNKNOWN.format("0.5")),
    (TS + "safety 0.5 0.5", TS_UNKNOWN.format("0.5")),
    (TS + "safety 0.5 courant", missing("cdsph/timestep courant")),
    (PHASE + DC + "0 0 0 0.01\n" + ATOMS + "cdsph/timestep",
     "cdsph/timestep: no CDSPH pair style reports a time step limit"),
    (FC + "1000 20 0.01\n" + ATOMS + "cdsph/timestep",
     "Pair style sph/fluid-lj requires the per-atom integer vector 'phase'"),
    (PHASE + ROCK_OK + ATOMS + "cdsph/timestep",
     "Pair style sph/rock-damage requires the per-atom array 'S' of 6 columns"),
    (PHASE + FC + "1000 20 0.01\ncreate_atoms 1 single 0.5 0.5 0\ncdsph/timestep",
     "Not all per-type masses are set. Type 1 is missing."),
]

# ---------------------------------------------------------------------------- the test

# what the ERROR line or the echoed input line must name (the command)
TABLE = {
    "sph/rock-damage": (ROCK, ("sph/rock-damage", "pair_coeff")),
    "sph/fluid-lj": (FLUID, ("sph/fluid-lj", "pair_coeff")),
    "sph/dp-contact": (DP, ("sph/dp-contact", "pair_coeff")),
    "cdsph/integrate": (INTEGRATE, ("cdsph/integrate",)),
    "cdsph/fracture": (FRACTURE, ("cdsph/fracture", "fix_modify")),
    "cdsph/eps": (EPS, ("cdsph/eps",)),
    "cdsph/load": (LOAD, ("cdsph/load",)),
    "sph/probe": (PROBE, ("sph/probe",)),
    "cdsph/timestep": (TIMESTEP, ("cdsph/timestep",)),
}


def _params():
    for style, (cases, names) in TABLE.items():
        for k, (cmds, expected, *mark) in enumerate(cases, 1):
            box, cmds = cmds if isinstance(cmds, tuple) else (BOX, cmds)
            yield pytest.param(box + cmds, expected, names, id=f"{style}-{k:02d}",
                               **(mark[0] if mark else {}))


ERROR = re.compile(r"^ERROR(?: on proc \d+)?: (.*)$", re.M)
LAST = re.compile(r"^Last (?:input line|command): (.*)$", re.M)


@pytest.mark.parametrize("deck,expected,names", list(_params()))
def test_bad_input_stops_with_a_named_error(tmp_path, deck, expected, names):
    p = run_lmp(None, tmp_path, stdin=deck + "\n", check=False, timeout=TIMEOUT)
    tail = f"deck:\n{deck}\n--- output:\n{p.stdout[-1500:]}"
    assert p.returncode != -1, f"hang: no end within {TIMEOUT} s\n{tail}"
    assert p.returncode != 0, f"silently accepted\n{tail}"
    assert p.returncode > 0, f"killed by signal {-p.returncode}\n{tail}"
    error = ERROR.search(p.stdout)
    assert error, f"no ERROR line (crash or abort)\n{tail}"
    message = error.group(1)
    assert expected in message, f"expected {expected!r} in the ERROR line\n{tail}"
    last = LAST.search(p.stdout, error.end())
    named = message + "\n" + (last.group(1) if last else "")
    assert any(n in named for n in names), f"neither the ERROR line nor the input line names " \
        f"{' or '.join(names)}\n{tail}"
