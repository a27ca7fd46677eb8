# Shared scene of dam_break.in and dam_break_stock.in: a 2D water column a = 0.146 m wide and
# 2a tall against the left wall of a closed tank 4a wide and 3a tall (Koshizuka & Oka 1996;
# Martin & Moyce 1952 used the same aspect ratio). Walls are layers of fixed boundary particles
# (type 2), as thick as the kernel support. Expects dx, t_end, out and hfac to be set.
units           si
dimension       2
atom_style      sph
boundary        f f p
atom_modify     map array
newton          on

variable        a equal 0.146
variable        g equal 9.81
variable        rho0 equal 1000.0
variable        c0 equal 10*sqrt(2*${g}*2*${a})   # 10 x the free-fall speed from 2a: Mach <= 0.1
variable        h equal ${hfac}*${dx}
variable        B equal ${c0}^2*${rho0}/7
variable        m equal ${rho0}*${dx}^2
variable        cfl index 0.125                   # Courant number on h (0.2 diverges in the dam break)
variable        L equal 4*${a}
variable        Ht equal 3*${a}
variable        nl equal ceil(2*${hfac})            # wall layers: one kernel support
variable        wt equal ${nl}*${dx}

variable        lo equal -${wt}-${dx}
variable        xhi equal ${L}+${wt}+${dx}
variable        yhi equal ${Ht}+${wt}+${dx}
region          box block ${lo} ${xhi} ${lo} ${yhi} -0.5 0.5 units box
create_box      2 box
lattice         sq ${dx} origin 0.5 0.5 0.0
region          water block 0 ${a} 0 $(2*v_a) INF INF units box
region          outer block -${wt} $(v_L+v_wt) -${wt} $(v_Ht+v_wt) INF INF units box
region          inner block 0 ${L} 0 ${Ht} INF INF units box side out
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
# hydrostatic start in the column (P = rho0 g (2a - y)), rho0 elsewhere
variable        rhoh atom ${rho0}*(1+${rho0}*${g}*(2*${a}-y)*(y<2*${a})*(x<${a})/${B})^(1/7)
set             group all sph/rho v_rhoh
