# Shared scene of the uniaxial compression decks (ucs_homogeneous.in, ucs_intact.in): the paper's
# 76.2 x 152.4 mm sample (Sec. 3.1, Table 1 rock matrix), 2D plane strain, between two platens of
# three rows of the same rock at its ends: the bottom one held, the top one driven down at
# v_load (0.5 m/s, the paper's loading rate, taken as the platens' relative speed; negative: the
# platens pull, tension_direct.in). Free sides.
# The platens are frictionless (-var platen free, default), as lubricated laboratory platens: bonded
# platens (-var platen fixed) crack in tension first and peak at 155 MPa instead of
# 218 MPa (docs/validation_rock.md).
# Expects dx, t_end, out, hfac, kernel to be set; the including deck adds the fracture fix.
# ntypes (default 1) atom types: type 1 is the rock matrix (the hydraulic-fracturing decks use
# 2 for bedding and 3 for water, all created as type 1 and changed by fix cdsph/eps).
# Material and strengths are index variables: -var E, nu, rho0, c, phi, sigt, v_load override them
# (cdsph calibrate does).
units           si
dimension       2
atom_style      sph
boundary        f f p
atom_modify     map array
newton          on

variable        W equal 0.0762
variable        H equal 0.1524
variable        rho0 index 2650.0
variable        E index 6.0e9
variable        nu index 0.28
variable        c index 50.0e6                    # Table 1 cohesion (Pa)
variable        phi index 45.0                    # Table 1 friction angle (deg)
variable        sigt index 23.0e6                 # Table 1 tensile strength (Pa)
variable        v_load index 0.5
variable        h equal ${hfac}*${dx}
variable        m equal ${rho0}*${dx}^2
variable        pt equal 3*${dx}                  # platen thickness

region          box block $(-v_W) $(2*v_W) $(-v_pt-v_H*0.1) $(v_H+v_pt+v_H*0.1) -0.5 0.5 units box
variable        ntypes index 1
create_box      ${ntypes} box
lattice         sq ${dx} origin 0.5 0.5 0.0
region          all block 0 ${W} -${pt} $(v_H+v_pt) INF INF units box
create_atoms    1 region all
# -var jitter J (0.05-0.2): each particle moved by up to J dx in x and y, drawn from its position
# and jitter_seed (displace_atoms random: the same on any number of ranks), to measure what the
# square lattice does to a result (docs/validation_rock.md, "Progressive failure")
variable        jitter index 0
variable        jitter_seed index 4729
if "${jitter} > 0" then "displace_atoms all random $(v_jitter*v_dx) $(v_jitter*v_dx) 0 ${jitter_seed} units box"
mass            * ${m}
reset_atoms     id sort yes
region          bot block INF INF INF 0 INF INF units box
region          top block INF INF ${H} INF INF INF units box
group           bot region bot
group           top region top
group           sample subtract all bot top
neighbor        $(0.3*v_h) bin
neigh_modify    every 1 delay 0 check yes

include         ../cdsph_state.inc
set             type 1 i_phase 1
set             type 1 sph/rho ${rho0}
set             type 1 d_rho0 ${rho0}
set             type 1 d_wfac 1.0

variable        art_eps index 0.3                 # Monaghan artificial stress (0: off; bench/speed_accuracy.py)
variable        artform index monaghan            # excess: none on the lattice (tension_direct.in)
pair_style      sph/rock-damage kernel ${kernel} artstress ${art_eps} 4 artform ${artform}
pair_coeff      * * ${rho0} ${E} ${nu} ${h} beta1 1 beta2 2 dp ${dx}
# rock_update: how the rock's density and stress are advanced (fix cdsph/integrate rock):
# halfstep (half a step before the force call with the last rate, as fix sph: the stress lags the
# positions by dt/2) or leapfrog (a whole step in the force call from the half-step velocity,
# in step with the positions; docs/validation_rock.md, "Energy made at DP creation")
variable        rock_update index halfstep
fix             integrate all cdsph/integrate rock ${rock_update}
variable        platen index free                 # free: frictionless platens; fixed: bonded
# the top platen reaches v_load smoothly over the first ramp seconds (about two P-wave transits of
# the sample): a sudden start sends a 2.2 MPa impact wave (rho c_p v) that rings through the test
# and makes a brittle sample's peak jump with the crest on which its crack cascade starts
variable        ramp index 2.0e-4
fix             lbot bot cdsph/load velocity 0 0 0 normal y - area ${W} tangential ${platen}
fix             ltop top cdsph/load velocity 0 $(-v_v_load) 0 normal y + area ${W} tangential ${platen} ramp ${ramp}
