# Shared monitors of the UCS decks: axial strain = top platen travel / H, axial stress = mean of
# the two platens' reaction stresses (compression positive, Pa), crack counts.
variable        t equal time
variable        strain equal -f_ltop[2]/${H}
variable        stress equal 0.5*(f_ltop+f_lbot)
variable        nt equal f_frac[1]
variable        ns equal f_frac[2]
variable        nb equal f_frac[3]                # broken: D = 1 (softening) or DP
variable        gd equal f_frac[4]                # fracture energy dissipated (J per m thickness)
# kinetic and elastic (pair sph/rock-damage's energy) energy of the sample between the platens:
# their ratio says how quasi-static the test is
compute         keS sample ke
compute         peA sample pe/atom pair
compute         peS sample reduce sum c_peA
variable        kes equal c_keS
variable        pes equal c_peS
# energy account of all particles (platens included): the platens' work (fix cdsph/load) and the
# artificial stress's work (compute pair) against the change of kinetic and elastic energy, the
# fracture energy and the artificial viscosity's dissipation (compute pair); what is left
# (energy_residual, J per m of thickness) is the work of the terms not accounted: contact
# friction and damping, water, and the discrete stress power's departure from the rate of the
# elastic energy (docs/validation_rock.md#progressive-failure)
compute         keA all ke
compute         peAll all pe pair
compute         visc all pair sph/rock-damage
variable        work equal f_ltop[4]+f_lbot[4]
variable        visc equal c_visc[1]
variable        wart equal c_visc[2]                # the artificial stress's work
variable        rdiss equal f_frac[5]
# -var contact_terms 1 (the decks with pair sph/dp-contact): its slip and damping losses and its
# shear springs' energy (compute pair sph/dp-contact) enter the account; the water's are not in it
# (contact_normal_energy, the normal springs' energy, is printed; it is part of strain_energy)
variable        contact_terms index 0
if "${contact_terms} == 1" then "compute ctc all pair sph/dp-contact" "variable cslip equal c_ctc[1]" &
  "variable cdamp equal c_ctc[2]" "variable cshear equal c_ctc[3]" "variable cnorm equal c_ctc" &
  else "variable cslip equal 0" "variable cdamp equal 0" "variable cshear equal 0" "variable cnorm equal 0"
variable        eres equal v_work+v_wart-(c_keA+c_peAll)-f_frac[4]-v_visc-f_frac[5]-v_cslip-v_cdamp-v_cshear   # from rest, stress-free
# (f_frac[5]: what the returns of 'residual incremental' dissipate; 0 otherwise)
# time step: the one rule of cdsph/timestep (the smallest limit the pair styles report, in the log)
variable        dt_safety index 1                  # cdsph/timestep safety (1: the measured limits)
cdsph/timestep  safety ${dt_safety}
variable        dt equal dt
variable        nsteps equal round(${t_end}/${dt})
variable        dt_out index 2.0e-5                # output interval (s); calibration uses 1e-6
variable        every equal ternary(round(${dt_out}/${dt})>1,round(${dt_out}/${dt}),1)
print           "# ${label}: 76.2 x 152.4 mm, dx = ${dx} m, h = ${h} m, E = ${E} Pa, nu = ${nu}, c = ${c} Pa, phi = ${phi} deg, sigma_t = ${sigt} Pa, v = ${v_load} m/s" file ${out}.dat screen no
print           "# plane-strain modulus E/(1-nu^2) = $(v_E/(1-v_nu^2):%.6g) Pa; Mohr-Coulomb UCS 2c cos(phi)/(1-sin(phi)) = $(2*v_c*cos(v_phi*PI/180)/(1-sin(v_phi*PI/180)):%.6g) Pa" append ${out}.dat screen no
fix             out all print ${every} "${t} ${strain} ${stress} ${nt} ${ns} ${nb} ${gd} ${kes} ${pes} ${work} ${visc} ${wart} ${eres} ${rdiss} ${cslip} ${cdamp} ${cshear} ${cnorm}" append ${out}.dat screen no title "# time strain stress cracks_tensile cracks_shear broken fracture_energy kinetic_energy strain_energy work viscous artificial_stress_work energy_residual residual_dissipation contact_slip contact_damping contact_shear_energy contact_normal_energy"
# -var dump_dt T: the crack pattern (i_crack, d_dmg, i_phase) every T s in <out>.pattern.dump
variable        dump_dt index 0
if "${dump_dt} > 0" then "dump pattern all custom $(round(v_dump_dt/v_dt)) ${out}.pattern.dump id x y i_phase i_crack d_dmg" "dump_modify pattern sort id"
variable        t_dump index 2.5e-4                # <out>.dump interval (s; ../cdsph_dump.inc)
include         ../cdsph_dump.inc
thermo          $(ternary(round(1.0e-3/v_dt)>1,round(1.0e-3/v_dt),1))
thermo_style    custom step time v_strain v_stress v_nt v_ns cpu
# fragments thrown farther than a sample width from a broken sample leave the box: the run goes
# on without them, with LAMMPS' warning (they no longer touch the sample or the platens); after
# thermo_style, which resets it
thermo_modify   lost warn
run             ${nsteps}
include         ../cdsph_dump_end.inc
