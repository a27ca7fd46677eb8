# Shared monitors of dam_break.in and dam_break_stock.in: surge front (largest x of any water
# particle, m from the left wall) and water height at the left wall (largest y of the water
# particles within dx of the wall).
compute         xmax water reduce max x
variable        xw equal ${dx}
region          leftstrip block 0 ${xw} INF INF INF INF units box
compute         hleft water reduce/region leftstrip max y
variable        front equal c_xmax+0.5*${dx}
variable        height equal c_hleft+0.5*${dx}
variable        t equal time
variable        every equal ternary(round(0.005/${dt})>1,round(0.005/${dt}),1)
print           "# dam break: a = ${a} m, column a x 2a, tank 4a x 3a, dx = ${dx} m, h = ${h} m, c0 = $(v_c0:%.6g) m/s" file ${out}.dat screen no
print           "# front = largest water x + dx/2 (m); height = largest water y in the wall column + dx/2 (m)" append ${out}.dat screen no
fix             out all print ${every} "${t} ${front} ${height}" append ${out}.dat screen no title "# time front height"
compute         rho all sph/rho/atom
variable        dumpevery index 0
if "${dumpevery} > 0" then "dump snap water custom ${dumpevery} ${out}.lammpstrj id type x y vx vy c_rho"
variable        t_dump index 0.1                   # <out>.dump interval (s; ../cdsph_dump.inc)
include         ../cdsph_dump.inc
thermo          $(ternary(round(0.05/v_dt)>1,round(0.05/v_dt),1))
thermo_style    custom step time v_front v_height ke cpu
run             ${nsteps}
include         ../cdsph_dump_end.inc
write_dump      all custom ${out}.final.dump id type x y z vx vy vz c_rho modify sort id format float %.16g
