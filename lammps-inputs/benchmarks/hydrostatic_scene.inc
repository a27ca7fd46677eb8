# Shared scene of hydrostatic.in and hydrostatic_stock.in: a 2D tank 1 m wide holding water
# 1 m deep, three layers of fixed boundary particles (type 2) on the floor and sides.
# Expects dx, t_end, out and hfac to be set; defines h, c0, rho0, B, m and the Courant number cfl (the decks set dt = cfl h/c0 and nsteps).
units           si
dimension       2
atom_style      sph
boundary        f f p
atom_modify     map array
newton          on

variable        H equal 1.0                       # water depth (m)
variable        W equal 1.0                       # tank width (m)
variable        g equal 9.81
variable        rho0 equal 1000.0
variable        c0 equal 40.0                     # 10 x sqrt(gH) rounded up: density varies < 1%
variable        h equal ${hfac}*${dx}             # smoothing length (support 2h)
variable        B equal ${c0}^2*${rho0}/7
variable        m equal ${rho0}*${dx}^2           # per unit thickness (2D)
variable        cfl index 0.125                   # Courant number on h (0.2 diverges in the dam break)

# dx must divide the depth and the width: a lattice that does not fit leaves the column short
# of its reference mass (dx = 0.08 m, 12.5 rows: +6.5% at the bottom probe)
if "$(abs(round(v_H/v_dx)*v_dx-v_H)) > $(1e-6*v_H) || $(abs(round(v_W/v_dx)*v_dx-v_W)) > $(1e-6*v_W)" then &
  "print 'ERROR: hydrostatic deck: dx = ${dx} must divide the depth H = ${H} m and the width W = ${W} m (1/n m)'" "quit 1"
variable        lo equal -4*${dx}
variable        xhi equal ${W}+4*${dx}
variable        yhi equal ${H}+6*${dx}
region          box block ${lo} ${xhi} ${lo} ${yhi} -0.5 0.5 units box
create_box      2 box
lattice         sq ${dx} origin 0.5 0.5 0.0
region          water block 0 ${W} 0 ${H} INF INF units box
variable        wlo equal -3*${dx}
variable        wxhi equal ${W}+3*${dx}
region          outer block ${wlo} ${wxhi} ${wlo} ${yhi} INF INF units box
region          inner block 0 ${W} 0 ${yhi} INF INF units box side out
region          walls intersect 2 outer inner
create_atoms    1 region water
create_atoms    2 region walls
group           water type 1
group           walls type 2
mass            * ${m}
reset_atoms     id sort yes                       # the same IDs on any number of ranks
# Verlet skin a quarter of the kernel support (2h), rebuilt when needed
neighbor        $(0.5*v_h) bin
neigh_modify    every 1 delay 0 check yes

include         ../cdsph_state.inc
set             group all d_wfac 1.0
set             type 1 d_rho0 ${rho0}
set             type 2 d_rho0 ${rho0}
set             type 1 i_phase 0
set             type 2 i_phase 3
# Start at rest in exact compressible hydrostatic equilibrium. With the Tait EOS and
# dP/dd = rho g at depth d, P(d) = B ((1 + 6 k d / 7)^(7/6) - 1) and rho = rho0 (1 + 6 k d / 7)^(1/6),
# k = rho0 g / B. Each lattice layer keeps its mass (m = rho0 dx^2) and is moved down so that the
# mass above it, rho0 d_lat, equals P(d)/g: d = 7/(6k) ((1 + k d_lat)^(6/7) - 1). The floor layer
# stays in place and the free surface sinks from H to Hc = d(H) (0.3% at c0 = 40 m/s).
variable        k equal ${rho0}*${g}/${B}
variable        Hc equal 7/(6*${k})*((1+${k}*${H})^(6/7)-1)
variable        dy atom ${Hc}-7/(6*${k})*((1+${k}*(${H}-y))^(6/7)-1)-y
displace_atoms  water move 0 v_dy 0 units box
variable        rhoh atom ${rho0}*(1+6*${k}*(${Hc}-y)*(y<${Hc})/7)^(1/6)
set             group all sph/rho v_rhoh
