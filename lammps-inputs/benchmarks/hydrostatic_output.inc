# Shared monitors of hydrostatic.in and hydrostatic_stock.in.
# Probes: bottom centre one support radius (2h) above the floor, so the kernel sees only water,
# and mid-depth. The reference is rho0 g (H - y) at the probe height.
variable        yb equal 2*${h}
variable        ym equal ${H}/2
variable        xc equal ${W}/2
compute         pb water sph/probe ${xc} ${yb} 0 ${h} ${rho0} ${c0}
compute         pm water sph/probe ${xc} ${ym} 0 ${h} ${rho0} ${c0}
variable        pb equal c_pb
variable        pm equal c_pm
variable        t equal time
variable        every equal ternary(round(0.01/${dt})>1,round(0.01/${dt}),1)
print           "# hydrostatic: 2D water column H = ${H} m, dx = ${dx} m, h = ${h} m, c0 = ${c0} m/s" file ${out}.dat screen no
variable        pref_b equal ${B}*((1+6*${k}*(${Hc}-${yb})/7)^(7/6)-1)
variable        pref_m equal ${B}*((1+6*${k}*(${Hc}-${ym})/7)^(7/6)-1)
print           "# surface at Hc = $(v_Hc:%.8g) m; reference (exact compressible hydrostatics) p_bottom = $(v_pref_b:%.8g) Pa at y = ${yb} m, p_mid = $(v_pref_m:%.8g) Pa at y = ${ym} m" append ${out}.dat screen no
fix             out all print ${every} "${t} ${pb} ${pm}" append ${out}.dat screen no title "# time p_bottom p_mid"
compute         rho all sph/rho/atom
thermo          $(ternary(round(0.1/v_dt)>1,round(0.1/v_dt),1))
thermo_style    custom step time c_pb c_pm ke cpu
# settle: damp the acoustic start-up transient (quarter period 2H/c0 = 0.05 s at c0 = 40 m/s) with
# a viscous drag of relaxation time 0.05 s for the first half, then run the second half undamped
variable        gamma equal ${m}/0.05
variable        t_dump index 0.5                   # <out>.dump interval (s; ../cdsph_dump.inc)
include         ../cdsph_dump.inc
variable        nsettle equal round(${nsteps}/2)
fix             settle water viscous ${gamma}
run             ${nsettle}
unfix           settle
run             $(v_nsteps-v_nsettle)
include         ../cdsph_dump_end.inc
write_dump      all custom ${out}.final.dump id type x y z vx vy vz c_rho modify sort id format float %.16g
