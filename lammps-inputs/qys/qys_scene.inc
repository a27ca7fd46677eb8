# Common body of the 20 QYS karst-tunnel scenarios of the paper's Sec. 4 (Table 3, Figs. 7-16).
# Each qys_<side>_<dip>.in sets `side` (roof, bottom, left, right) and `dip` (deg) and includes this.
#   mpirun -np N lmp -in qys_bottom_60.in [-var dx 1.0] [-var t_end 2.0] [-var out qys_bottom_60]
#        [-var t_dump 0.25] [-var seed 20151] [-var dx_fine D [-var margin 12] [-var shell 6]]
#        [-var faces split|full] [-var excavation sudden|insitu|gradual [-var t_release T]]
#        [-var cave sealed|head [-var c0w C]] [-var far_field held|absorb]
#        [-var rock_update leapfrog|halfstep] [-var contact_start overlap|unloaded] [-var sfac F]
#        [-var contact_list contact|all]
#        [-var fracture brittle|softening [-var G_I G] [-var G_II G]] [-var excavation none
#        [-var break_x X -var break_y Y]] (diagnostics)
# Excavation (issue 17; docs/qys.md#excavation-and-cave-water-options-issue-17):
#   sudden (default): the tunnel is deleted at t = 0, after the in-situ phase (fix cdsph/eps).
#   insitu: the tunnel is deleted before the in-situ phase, so the stress balances with it open
#     (the paper's likely procedure, the issue's intended default); at t = 0 only the strengths
#     switch on.
#   gradual: deleted at t = 0 and its forces on the remaining rock applied in its place,
#     ramped down as (1 - lambda), lambda = min(t/T, 1), T = t_release s (qys_gradual.inc).
#   none: a diagnostic, nothing is dug (the in-situ state with the strengths on); with
#     -var break_x X -var break_y Y the rock particle on the lattice site (X, Y) is made a DP at
#     t = 0, as the brittle switch makes one (qys_break.inc; docs/qys.md, "What cracks the far field").
# Cave water: sealed (default): the cave keeps the squeeze of the in-situ phase (0.33 MPa at
#   c0 250 m/s); head: at the end of the in-situ phase the water is reset to the aquifer head
#   p_cave, hydrostatic about the cave centre (qys_cave_head.inc).
# Far field after the in-situ phase: held (default): the faces stay where the servos stopped them;
#   absorb: viscous far-field faces that keep the in-situ traction (qys_far_field.inc); not the
#   default: where the far field cracks (it does at these strengths) the cracked mass creeps under
#   the constant traction, about 1 m in 2 s with 0.35 m windows (docs/qys.md, "Far-field faces").
# Time integrator (docs/qys.md, "The time integrator"): rock_update leapfrog (default since
#   issue 17: the rock's stress and density advance a whole step in the force call, which keeps
#   the energy where rock particles become DPs) or halfstep (the paper's and the stock fix sph's
#   scheme, that of the tables made before); contact_start overlap (default) or unloaded.
# contact_list contact (default) or all: pair sph/dp-contact walks its contact list (the pairs
#   within d0 + skin) or LAMMPS' whole list, with the same forces (docs/pair_sph_dp_contact.md).
# Strength factor sfac on Table 3's cohesion and tension (default 0.07: the measured window of
#   dip-selective roof failure with the held faces, by the rule fixed before the runs; with
#   absorbing faces 0.065-0.07); a Hoek-Brown rock mass of GSI about 53;
#   docs/qys.md, "The strength factor"). The lab sample's factor is 0.107329.
# Several resolutions (issue 16; docs/qys.md): -var dx_fine D (dx/4 <= D < dx) puts particles of
# spacing D in two square windows, around the tunnel and around the cave, each margin (12 m, two
# cave radii) beyond the opening's bounding box, and dx outside (placed by the command
# cdsph/bands, its edges on multiples of the bands' common spacing: qys_windows.inc); for
# D < dx/2 a shell of width `shell` (6 m) around the windows at 2 D keeps every spacing ratio at
# most 2 (e.g. -var dx 0.8 -var dx_fine 0.2: 0.2 / 0.4 / 0.8 m). Types 1-3 (matrix, bedding,
# water) are the windows', 4-5 (matrix, bedding) the outside's, 6-7 the shell's, each with its own
# h and mass; the pairs across the bands are mixed (pair_coeff I J <style> mix).
# Writes <out>.dat, columns "time sigma_v sigma_h disp cracks_tensile cracks_shear cave_p cave_v
# sigma_v_rock sigma_h_rock n_ip n_dp" (the last four: the rock probe, see the measuring point),
# <out>.balance.dat (the in-situ stress phase: time sigma_top sigma_right sigma_bottom sigma_left)
# and <out>.dump every t_dump s of the excavation phase (id type x y vx vy i_phase i_crack,
# pressure, stress, damage: ../cdsph_dump.inc; -var image 1 adds crack pictures).
#
# Default dx 1 m: a cost choice (the sweep of all 20 in 456 s on 2 cores, 45-53 s per scenario
# on one); not shown converged at the issue-17 defaults: the convergence protocol is
# bench/qys_convergence.py (docs/speed_accuracy.md, section 6). The paper's resolution is
# -var dx 0.2, or -var dx 0.8 -var dx_fine 0.2 (windows).
# Scene (docs/qys.md; every number below is an index variable that -var overrides):
# - 2D plane strain, 70 x 70 m of rock, particles on a square lattice of spacing dx.
# - Tunnel: horseshoe 10 m wide and 9 m high, a 10 x 4 m rectangle under a semicircular arch of
#   radius 5 m; floor at y = 30.5 m, crown at 39.5 m, centred at x = 35 m (the domain centre).
# - Cave: a disc of radius 6 m full of water at 0.12 MPa, its wall 2 m from the tunnel on the named
#   side: centre (35, 47.5) roof, (35, 22.5) bottom, (22, 35) left, (48, 35) right.
# - Measuring point: the middle of the 2 m of water-resistant rock between cave and tunnel, on
#   the line of their centres: (35, 40.5), (35, 29.5), (29, 35), (41, 35). Its stress (compression
#   positive) is the mean over the intact rock particles (IPs) within r_probe = 1 m of it, 0 once
#   none is left (the stage detection's monitor, kept as it was; the rock probe below adds the
#   DPs); the
#   displacement is the mean over the particles that were there at t = 0 (IPs and DPs). The rock
#   probe (sigma_v_rock, sigma_h_rock) is the mean over all rock particles in the same disc, IPs
#   with their stress and DPs with the stress their contacts carry (compute cdsph/atom dp
#   contact); n_ip and n_dp count them (docs/qys.md#the-rock-probe-issue-17-item-5).
# - Bedding: bands of thickness 1 m every 5 m (interlayer 4 m: the paper's "3-5 times the bedding
#   thickness"; spacing the same for every dip) at angle `dip` from +x through the domain centre
#   (offset by dx/4).
# - Materials, Table 3: matrix rho 2500, E 12 GPa, nu 0.25, phi 30, friction tan 30; bedding E 4 GPa,
#   nu 0.35, phi 25, friction tan 25; water rho 1000. Strengths: Table 3's c and sigma_t (matrix
#   50 and 30 MPa, bedding 30 and 20 MPa) times 0.107329, the factor by which the calibrated UCS
#   sample of Sec. 3.1 (ucs_intact.in) maps the paper's printed strengths onto this particle
#   model (the hydraulic-fracturing decks use the same factor). With the printed values no particle
#   fails: the largest stress around the openings under 10/5 MPa is about 25 MPa, against a
#   matrix UCS of 173 MPa. Weibull heterogeneity m = 20 as in Sec. 3.1.
# - DP contact: k_n = k_s = E/4 per metre of depth for each material. Table 3's 9.6 and 3.2 MPa/m
#   (the ratio of the two moduli) would let two DPs under 10 MPa overlap by a metre.
# - Water: sph/fluid-lj, c0 250 m/s (ten times the paper's largest water speed, 23.5 m/s),
#   h = 1.5 dx (Table 3: water h 0.3 m at dx 0.2 m), rock h = 1.2 dx (as every rock deck here).
# - Gravity 9.81 m/s2 on everything (the roof blocks fall; the cave water has its weight).
# - Boundaries: four faces of three rows of rock particles, rollers (tangential motion free). Bottom
#   and left are held; top and right are servo-driven to 10 MPa and 5 MPa (fix cdsph/load servo)
#   and stop for good once balanced, after which all four faces are fixed.
# Order (why: docs/qys.md): (1) in-situ stress with the cave full of water, fracture switched off
#   (infinite strength) and a viscous drag that takes the servo's stress waves out, until both
#   servos have stopped; (2) drag off, strengths on, time reset to 0; (3) the tunnel is excavated
#   (fix cdsph/eps delete) at t = 0 and the run goes on to t_end.
# Time step: cdsph/timestep, 0.25 h / c_p of the matrix (2400 m/s), or the DP contact limit if
#   smaller. The paper's
#   5e-5 s at dx 0.2 m is a Courant number of 0.6 (paper-notes.md): not copied.
units           si
dimension       2
atom_style      sph
boundary        f f p
atom_modify     map array
newton          on

variable        dx index 1.0
variable        t_end index 2.0
variable        out index qys_${side}_${dip}
variable        t_dump index 0.25
variable        seed index 20151
variable        m_weibull index 20
variable        kernel index cubic
variable        hfac index 1.2
variable        hfac_w index 1.5
variable        L equal 70.0
# Table 3 (strength factor 0.107329: see the header)
variable        sfac index 0.07
variable        rho_r index 2500.0
variable        E1 index 12.0e9
variable        nu1 index 0.25
variable        c1 equal 50.0e6*${sfac}
variable        sigt1 equal 30.0e6*${sfac}
variable        phi1 index 30.0
variable        E2 index 4.0e9
variable        nu2 index 0.35
variable        c2 equal 30.0e6*${sfac}
variable        sigt2 equal 20.0e6*${sfac}
variable        phi2 index 25.0
variable        mu1 equal tan(30.0*PI/180)
variable        mu2 equal tan(25.0*PI/180)
variable        kfac index 0.25
variable        c0w index 250.0
variable        p_cave index 0.12e6
variable        sv index 10.0e6                   # vertical in-situ stress (top servo)
variable        sh index 5.0e6                    # lateral in-situ stress (right servo)
variable        spacing index 5.0
variable        thick index 1.0
variable        r_probe index 1.0
variable        R_cave index 6.0
variable        gap index 2.0
variable        t_balance index 1.0               # longest in-situ phase (s); ends when balanced
variable        dt_out index 2.0e-3               # monitor interval (s)
variable        dx_fine index 0                   # > 0: the windows' spacing (see the header)
variable        margin index 12.0
variable        shell index 6.0                   # width of the 2 dx_fine shell when dx_fine < dx/2
variable        faces index split                 # split (corners removed, each face spans L) or
                                                  # full (each face spans L + 2 pt, area L + 2 pt)
variable        excavation index sudden           # insitu, sudden or gradual (header; docs/qys.md)
variable        cave index sealed                 # sealed or head (header; docs/qys.md)
variable        far_field index held              # held or absorb (header; qys_far_field.inc)
# rock_update leapfrog|halfstep (fix cdsph/integrate rock) and contact_start overlap|unloaded
# (pair sph/dp-contact start): the update that keeps the energy where rock particles become DPs
# (docs/validation_rock.md, "Energy made at DP creation"; on the QYS scene: docs/qys.md, "The time
# integrator"), or the paper's half step, that of the tables in docs/qys.md made before
# Fracture (docs/qys.md, "Does the crack extent depend on the spacing?"): brittle (default: the paper's switch,
# fix cdsph/fracture mode brittle, criterion on the smoothed stress) or softening (mode softening:
# damage from the Mohr-Coulomb / tension cut-off surface down a linear softening regularised by the
# fracture energies G_I, G_II (J/m^2) in a crack band of one spacing, the broken part keeping
# compression and friction, residual incremental; the update that keeps its energy account:
# contact_start unloaded, as hydrofrac_intact.in)
variable        fracture index brittle
variable        G_I index 400.0
variable        G_II index 1.5e4
if "${fracture} != brittle && ${fracture} != softening" then &
  "print 'QYS deck: fracture must be brittle or softening, got ${fracture}'" "quit 1"
if "${fracture} == softening" then "variable contact_start index unloaded"
variable        rock_update index leapfrog
variable        contact_start index overlap
variable        contact_list index contact
if "${contact_list} != contact && ${contact_list} != all" then &
  "print 'QYS deck: contact_list must be contact or all, got ${contact_list}'" "quit 1"
if "${rock_update} != halfstep && ${rock_update} != leapfrog" then &
  "print 'QYS deck: rock_update must be halfstep or leapfrog, got ${rock_update}'" "quit 1"
if "${far_field} != held && ${far_field} != absorb" then &
  "print 'QYS deck: far_field must be held or absorb, got ${far_field}'" "quit 1"
# the box (-5 ... 75 m) leaves room beyond the boundary rows for faces that move only up to dx 1 m
if "${far_field} == absorb && ${dx} > 1.0" then &
  "print 'QYS deck: far_field absorb needs dx <= 1 m (above, the boundary rows reach the box edge and a moving face loses atoms), got dx ${dx}'" "quit 1"
if "${contact_start} != overlap && ${contact_start} != unloaded" then &
  "print 'QYS deck: contact_start must be overlap or unloaded, got ${contact_start}'" "quit 1"
if "${excavation} != insitu && ${excavation} != sudden && ${excavation} != gradual && ${excavation} != none" then &
  "print 'QYS deck: excavation must be insitu, sudden, gradual or none, got ${excavation}'" "quit 1"
if "$(is_defined(variable,break_x)) != $(is_defined(variable,break_y))" then &
  "print 'QYS deck: break_x and break_y go together (the lattice site of the particle to break): give both'" "quit 1"
if "${cave} != sealed && ${cave} != head" then "print 'QYS deck: cave must be sealed or head, got ${cave}'" "quit 1"
if "$(is_defined(variable,t_release)) == 1 && ${excavation} != gradual" then &
  "print 'QYS deck: t_release is the release time of -var excavation gradual, not of excavation ${excavation}'" "quit 1"
if "${excavation} == gradual && $(is_defined(variable,t_release)) == 0" then &
  "print 'QYS deck: excavation gradual needs -var t_release T, the release time in s (T > 0)'" "quit 1"
variable        t_release index 0                 # gradual: release time T (s), lambda = min(t/T, 1)
if "${excavation} == gradual && ${t_release} <= 0" then &
  "print 'QYS deck: t_release must be > 0 s, got ${t_release}'" "quit 1"
if "${faces} != split && ${faces} != full" then "print 'QYS deck: faces must be split or full, got ${faces}'" "quit 1"
if "${dx_fine} > 0 && (${dx_fine} >= ${dx} || ${dx_fine} < $(0.25*v_dx))" then &
  "print 'QYS deck: dx_fine = ${dx_fine} must lie in [dx/4, dx) = [$(0.25*v_dx), ${dx})'" "quit 1"
variable        nbands equal ternary(${dx_fine}>0,ternary(${dx_fine}<0.5*${dx}*(1-1e-6),3,2),1)   # as cdsph/bands counts its shells
variable        dxm equal 2*${dx_fine}            # the shell's spacing (three bands)

# geometry
variable        xt equal 0.5*${L}                 # tunnel axis
variable        yf equal 30.5                     # floor
variable        ys equal ${yf}+4.0                # springline
variable        yk equal ${ys}+5.0                # crown
if "${side} == roof" then &
  "variable xcv equal ${xt}" "variable ycv equal ${yk}+${gap}+${R_cave}" &
  "variable xp equal ${xt}" "variable yp equal ${yk}+0.5*${gap}" &
elif "${side} == bottom" &
  "variable xcv equal ${xt}" "variable ycv equal ${yf}-${gap}-${R_cave}" &
  "variable xp equal ${xt}" "variable yp equal ${yf}-0.5*${gap}" &
elif "${side} == left" &
  "variable xcv equal ${xt}-5.0-${gap}-${R_cave}" "variable ycv equal ${ys}+0.5" &
  "variable xp equal ${xt}-5.0-0.5*${gap}" "variable yp equal ${ys}+0.5" &
elif "${side} == right" &
  "variable xcv equal ${xt}+5.0+${gap}+${R_cave}" "variable ycv equal ${ys}+0.5" &
  "variable xp equal ${xt}+5.0+0.5*${gap}" "variable yp equal ${ys}+0.5" &
else "print 'QYS deck: side must be roof, bottom, left or right, got ${side}'" "quit 1"
if "${dip} < 0 || ${dip} > 90" then "print 'QYS deck: dip must be in [0, 90] deg, got ${dip}'" "quit 1"
variable        loadbalance index none            # or shift: LAMMPS' static balance before the first run (below)
if "${loadbalance} != none && ${loadbalance} != shift" then "print 'QYS deck: loadbalance must be none or shift, got ${loadbalance}'" "quit 1"

variable        h equal ${hfac}*${dx}
variable        hw equal ${hfac_w}*${dx}
variable        dxw equal ternary(${dx_fine}>0,${dx_fine},${dx})   # the spacing of the windows (water, IPs near the openings)
variable        hf equal ${hfac}*${dxw}
variable        hwf equal ${hfac_w}*${dxw}
variable        m equal ${rho_r}*${dx}^2
variable        pt equal 3*${dx}                  # boundary thickness
variable        K1 equal ${E1}/(3*(1-2*${nu1}))   # bulk moduli of the stress monitor below
variable        K2 equal ${E2}/(3*(1-2*${nu2}))
variable        kn1 equal ${kfac}*${E1}
variable        kn2 equal ${kfac}*${E2}

region          box block -5 75 -5 75 -0.5 0.5 units box
variable        ntypes equal 2*${nbands}+1
create_box      ${ntypes} box
lattice         sq ${dx} origin 0.5 0.5 0.0
region          all block -${pt} $(v_L+v_pt) -${pt} $(v_L+v_pt) INF INF units box
if "${dx_fine} > 0" then "include qys_windows.inc" else "create_atoms 1 region all"
region          c1 block INF 0 INF 0 INF INF units box
region          c2 block ${L} INF INF 0 INF INF units box
region          c3 block INF 0 ${L} INF INF INF units box
region          c4 block ${L} INF ${L} INF INF INF units box
region          corner union 4 c1 c2 c3 c4 units box
group           corner region corner
if "${faces} == split" then "delete_atoms group corner"
mass            1*2 $(v_rho_r*v_dxw^2)
mass            3 $(1000.0*v_dxw^2)
if "${dx_fine} > 0" then "mass 4*5 ${m}"
if "${nbands} == 3" then "mass 6*7 $(v_rho_r*v_dxm^2)"
reset_atoms     id sort yes
# faces full: each face spans its side with the corner blocks (a corner particle belongs to two
# faces, each constraining its own normal) and has that length as its area; split (the default)
# loses part of the load to the rows of the perpendicular faces (docs/qys.md, bench/face_load.py)
if "${faces} == full" then "variable flo equal -${pt}" "variable fhi equal ${L}+${pt}" "variable area equal ${L}+2*${pt}" &
  else "variable flo equal 0" "variable fhi equal ${L}" "variable area equal ${L}"
region          bot block ${flo} ${fhi} INF 0 INF INF units box
region          top block ${flo} ${fhi} ${L} INF INF INF units box
region          lft block INF 0 ${flo} ${fhi} INF INF units box
region          rgt block ${L} INF ${flo} ${fhi} INF INF units box
group           bot region bot
group           top region top
group           lft region lft
group           rgt region rgt
group           faces union bot top lft rgt
group           rock subtract all faces
neighbor        $(0.3*v_hwf) bin                  # the finest water band's: a coarse skin would triple the fine particles' lists
neigh_modify    every 1 delay 0 check yes

include         ../cdsph_state.inc
if "${fracture} == softening" then "include ../cdsph_residual.inc" &
  "variable fopts string 'smooth no mode softening energy * ${G_I} ${G_II} residual incremental'" &
  else "variable fopts string 'smooth yes'"
set             group all i_phase 1
set             group all sph/rho ${rho_r}
set             group all d_rho0 ${rho_r}
set             group all d_wfac 1.0

# bedding, then the cave (the water overwrites bedding particles inside it)
# (reference point a quarter spacing off the domain centre, so that no band edge falls on a
# lattice row: with edges on rows, a 1 m band at dx = 1 m takes two rows instead of one)
# (several resolutions: each band its own bedding type, its reference point a quarter of its own
# spacing off the centre)
if "${dx_fine} > 0" then &
  "group rock_fine intersect rock window_atoms" &
  "group rock_coarse subtract rock window_atoms shell_atoms" &
  "fix bedding rock_fine cdsph/eps type 2 layers ${dip} ${spacing} ${thick} $(v_xt+0.25*v_dxw) $(0.5*v_L+0.25*v_dxw)" &
  "fix bedding_coarse rock_coarse cdsph/eps type 5 layers ${dip} ${spacing} ${thick} $(v_xt+0.25*v_dx) $(0.5*v_L+0.25*v_dx)" &
  "fix cave rock_fine cdsph/eps water 3 ${p_cave} disc ${xcv} ${ycv} ${R_cave}" &
else &
  "fix bedding rock cdsph/eps type 2 layers ${dip} ${spacing} ${thick} $(v_xt+0.25*v_dx) $(0.5*v_L+0.25*v_dx)" &
  "fix cave rock cdsph/eps water 3 ${p_cave} disc ${xcv} ${ycv} ${R_cave}"
if "${nbands} == 3" then &
  "group rock_mid intersect rock shell_atoms" &
  "fix bedding_mid rock_mid cdsph/eps type 7 layers ${dip} ${spacing} ${thick} $(v_xt+0.25*v_dxm) $(0.5*v_L+0.25*v_dxm)"

pair_style      hybrid/overlay sph/rock-damage kernel ${kernel} artstress 0.3 4 &
                sph/dp-contact start ${contact_start} neighbors ${contact_list} &
                sph/fluid-lj kernel cubic delta 0.1
if "${dx_fine} > 0" then "include qys_windows_pairs.inc" else &
  "pair_coeff * * sph/rock-damage ${rho_r} ${E1} ${nu1} ${h} beta1 1 beta2 2 dp ${dx}" &
  "pair_coeff 2 2 sph/rock-damage ${rho_r} ${E2} ${nu2} ${h} beta1 1 beta2 2 dp ${dx}" &
  "pair_coeff * * sph/dp-contact ${kn1} ${kn1} ${mu1} ${dx}" &
  "pair_coeff * 2 sph/dp-contact ${kn2} ${kn2} ${mu2} ${dx}" &
  "pair_coeff * 3 sph/dp-contact 0 0 0 ${dx}"
# water: the pairs with water only (the rock pairs keep the rock's cutoff)
pair_coeff      * 3 sph/fluid-lj 1000.0 ${c0w} ${hwf} r0 ${dxw}
fix             integrate all cdsph/integrate rock ${rock_update}
fix             grav all gravity 9.81 vector 0 -1 0
if "${dx_fine} > 0" then "variable coarse_strength string 'strength 4 ${c1} ${phi1} ${sigt1} strength 5 ${c2} ${phi2} ${sigt2}'" &
  else "variable coarse_strength string ''"
if "${nbands} == 3" then "variable coarse_strength string '${coarse_strength} strength 6 ${c1} ${phi1} ${sigt1} strength 7 ${c2} ${phi2} ${sigt2}'"
fix             frac rock cdsph/fracture strength 1 ${c1} ${phi1} ${sigt1} &
                strength 2 ${c2} ${phi2} ${sigt2} ${coarse_strength} weibull ${m_weibull} ${seed} ${fopts} switch off

# ------------------------------------------------------------------ (1) in-situ stress
if "${excavation} == insitu" then "include qys_dig.inc"
# servo gain (m/s per unit relative stress error) and top speed, drag relaxation time tau
variable        gain index 2.0
variable        vmax index 0.5
variable        tau index 0.05
fix             lbot bot cdsph/load velocity 0 0 0 normal y - area ${area} tangential free
fix             llft lft cdsph/load velocity 0 0 0 normal x - area ${area} tangential free
fix             ltop top cdsph/load servo y + target ${sv} gain ${gain} vmax ${vmax} area ${area} &
                tol 0.01 hold 200 tangential free
fix             lrgt rgt cdsph/load servo x + target ${sh} gain ${gain} vmax ${vmax} area ${area} &
                tol 0.01 hold 200 tangential free
# drag of relaxation time tau (the period of the domain's fundamental mode is 4 L / c_p = 0.12 s)
fix             drag rock viscous $(v_m/v_tau)
# time step: the one rule (cdsph/timestep, in the log): min(0.25 h, 0.3 dx)/c_p of the matrix
# or the DP-DP contact limit 0.2 sqrt(m_eff/k_n), m_eff = m/2, whichever is smaller
cdsph/timestep
variable        dt equal dt
variable        nsteps equal round(${t_end}/${dt})
variable        t equal time
variable        s_top equal f_ltop[1]
variable        s_rgt equal f_lrgt[1]
variable        s_bot equal f_lbot
variable        s_lft equal f_llft
variable        pass_step index 0                 # the step a servo pass began at (below)
variable        stopped equal (f_ltop[3]==0)*(f_lrgt[3]==0)*(step>v_pass_step+10)
print           "# ${out} in-situ stress: dx = ${dx} m, targets ${sv} Pa (top), ${sh} Pa (right)" file ${out}.balance.dat screen no
fix             bout all print $(ternary(round(v_dt_out/v_dt)>1,round(v_dt_out/v_dt),1)) &
                "${t} ${s_top} ${s_rgt} ${s_bot} ${s_lft}" append ${out}.balance.dat screen no &
                title "# time sigma_top sigma_right sigma_bottom sigma_left"
fix             balanced all halt 10 v_stopped == 1 error continue
thermo          200
thermo_style    custom step time v_s_top v_s_rgt v_s_bot v_s_lft cpu cpuremain
thermo_modify   flush yes
# -var loadbalance none|shift: LAMMPS' static load balance among the ranks before the first run
# (the windows put most particles in a small part of the box): none (default, LAMMPS' regular
# processor grid) or shift (the grid's planes moved until no rank holds more than 1.05 of the
# mean: balance 1.05 shift xy 20 1.05); docs/qys.md "Many ranks". (rcb needs comm_style tiled,
# which refuses the reverse communication of a fix variable the scene uses.)
if "${loadbalance} == shift" then "balance 1.05 shift xy 20 1.05"
run             $(round(v_t_balance/v_dt))
# A servo stops for good once within tol for `hold` steps; if the other face is still loading,
# Poisson's ratio then moves the stopped face's stress (with 0.35 m windows the right face
# stopped at 5 MPa at 0.07 s and ended at 6.45 MPa). While both have stopped and a servo face is
# more than 5% off its target, the two servos start again from where they are (up to two more
# passes, each at most t_balance; at dx 1 and 0.5 m the first pass ends within 2.5%: no second
# one, the answers unchanged).
variable        insitu_pass loop 2
label           insitu_pass_next
variable        face_off equal "abs(f_ltop[1]/v_sv-1) > 0.05 || abs(f_lrgt[1]/v_sh-1) > 0.05"
if "${face_off} == 0 || $(v_stopped) == 0" then "jump SELF insitu_pass_done"
print           "QYS in-situ stress: a face is more than 5% off its target (top $(f_ltop[1]:%.4g) Pa, right $(f_lrgt[1]:%.4g) Pa): servo pass $(v_insitu_pass+1)"
unfix           ltop
unfix           lrgt
fix             ltop top cdsph/load servo y + target ${sv} gain ${gain} vmax ${vmax} area ${area} &
                tol 0.01 hold 200 tangential free
fix             lrgt rgt cdsph/load servo x + target ${sh} gain ${gain} vmax ${vmax} area ${area} &
                tol 0.01 hold 200 tangential free
variable        pass_step delete
variable        pass_step equal $(step)
run             $(round(v_t_balance/v_dt))
next            insitu_pass
jump            SELF insitu_pass_next
label           insitu_pass_done
variable        insitu_pass delete
if "$(v_stopped) == 0" then "print 'WARNING: QYS in-situ stress: the servos had not stopped by t_balance = ${t_balance} s (run longer with -var t_balance); the excavation starts from the stress reached'"
unfix           balanced
unfix           bout
unfix           drag
print           "QYS in-situ stress phase ended at t = $(time:%.4f) s: top $(f_ltop[1]:%.4g) Pa, right $(f_lrgt[1]:%.4g) Pa, bottom $(f_lbot:%.4g) Pa, left $(f_llft:%.4g) Pa; cracks during the in-situ phase: $(f_frac)"
# the face stresses the in-situ phase ended with (the .dat's header)
variable        insitu_top equal $(f_ltop[1])
variable        insitu_rgt equal $(f_lrgt[1])
variable        insitu_bot equal $(f_lbot)
variable        insitu_lft equal $(f_llft)
if "${far_field} == absorb" then "include qys_far_field.inc"

if "${cave} == head" then "include qys_cave_head.inc"

# ------------------------------------------------------------------ (2) strengths on, time 0
if "${excavation} == gradual" then "reset_timestep 0 time 0.0" "include qys_gradual.inc"
fix_modify      frac switch on
reset_timestep  0 time 0.0

# ------------------------------------------------------------------ (3) excavation
if "${excavation} == sudden" then "include qys_dig.inc"
# diagnostic: -var break_x X -var break_y Y, a particle made a DP at t = 0 (qys_break.inc)
if "$(is_defined(variable,break_x)) || $(is_defined(variable,break_y))" then "include qys_break.inc"

# monitors
compute         rh all property/atom rho
region          probe sphere ${xp} ${yp} 0 ${r_probe} side in units box
group           probe region probe
compute         dsp probe displace/atom
variable        isip atom i_phase==1
variable        Ka atom ternary(type==2||type==5||type==7,${K2},${K1})
variable        syy atom v_isip*((c_rh/d_rho0-1)*v_Ka-d2_S[2])
variable        sxx atom v_isip*((c_rh/d_rho0-1)*v_Ka-d2_S[1])
compute         pr all reduce/region probe sum v_isip v_syy v_sxx
variable        sigma_v equal c_pr[2]/ternary(c_pr[1]>0,c_pr[1],1)
variable        sigma_h equal c_pr[3]/ternary(c_pr[1]>0,c_pr[1],1)
variable        dmag atom c_dsp[4]
compute         pd probe reduce ave v_dmag
variable        disp equal c_pd
variable        nt equal f_frac[1]
variable        ns equal f_frac[2]
region          cave sphere ${xcv} ${ycv} 0 ${R_cave} side in units box
variable        isw atom i_phase==0
variable        pw atom v_isw*(1000.0*${c0w}^2/7*((c_rh/1000.0)^7-1))
variable        vw atom v_isw*sqrt(vx^2+vy^2)
compute         cw all reduce/region cave sum v_isw v_pw v_vw
variable        cave_p equal c_cw[2]/ternary(c_cw[1]>0,c_cw[1],1)
variable        cave_v equal c_cw[3]/ternary(c_cw[1]>0,c_cw[1],1)
# the rock probe (issue 17 item 5): the mean over every rock particle in the same disc, IPs
# (i_phase 1) with their rock stress and DPs (i_phase 2) with the stress their contacts carry
# (compute cdsph/atom, dp contact: the default with sph/dp-contact), compression positive; it
# equals sigma_v/sigma_h while no DP is in the disc (mode brittle: no damage) and does not read 0
# once its IPs have cracked. n_ip, n_dp: the numbers of IPs and DPs in the disc.
compute         cds all cdsph/atom syy sxx
variable        isrk atom (i_phase==1)||(i_phase==2)
variable        isdp atom i_phase==2
variable        syyr atom -v_isrk*c_cds[1]
variable        sxxr atom -v_isrk*c_cds[2]
compute         prr all reduce/region probe sum v_isrk v_syyr v_sxxr v_isdp
variable        sigma_v_rock equal c_prr[2]/ternary(c_prr[1]>0,c_prr[1],1)
variable        sigma_h_rock equal c_prr[3]/ternary(c_prr[1]>0,c_prr[1],1)
variable        n_ip equal c_pr[1]
variable        n_dp equal c_prr[4]
# mode softening: a damaged IP keeps its elastic trial stress S in d2_S while the momentum
# equation takes the degraded one, so the monitor above would read the trial stress (it rose
# to 480 MPa in roof_90 at 0.25 m while the rock carried 0.5 MPa, and no stage III could
# follow: docs/speed_accuracy.md, "The softening check"); there the IPs' monitor is the stress
# the rock carries (compute cdsph/atom, degraded by D). Mode brittle has no damage: unchanged.
if "${fracture} == softening" then &
  "variable syy atom -v_isip*c_cds[1]" &
  "variable sxx atom -v_isip*c_cds[2]"
variable        every equal ternary(round(${dt_out}/${dt})>1,round(${dt_out}/${dt}),1)
print           "# ${out}: side ${side}, dip ${dip} deg, dx = ${dx} m, h = ${h} m (water ${hw} m), dt = ${dt} s, cave ${xcv} ${ycv} R ${R_cave}, probe ${xp} ${yp} r ${r_probe}" file ${out}.dat screen no
print           "# in-situ: top $(v_insitu_top:%.6g) right $(v_insitu_rgt:%.6g) bottom $(v_insitu_bot:%.6g) left $(v_insitu_lft:%.6g) Pa; strength factor ${sfac}; stresses compression positive (Pa), disp (m), cave_p (Pa), cave_v (m/s)" append ${out}.dat screen no
fix             out all print ${every} "${t} ${sigma_v} ${sigma_h} ${disp} ${nt} ${ns} ${cave_p} ${cave_v} ${sigma_v_rock} ${sigma_h_rock} ${n_ip} ${n_dp}" &
                append ${out}.dat screen no &
                title "# time sigma_v sigma_h disp cracks_tensile cracks_shear cave_p cave_v sigma_v_rock sigma_h_rock n_ip n_dp"
include         ../cdsph_dump.inc
thermo          $(ternary(round(0.02/v_dt)>1,round(0.02/v_dt),1))
thermo_style    custom step time v_sigma_v v_sigma_h v_disp v_nt v_ns v_cave_p v_cave_v cpu cpuremain
thermo_modify   flush yes
run             ${nsteps}
include         ../cdsph_dump_end.inc
