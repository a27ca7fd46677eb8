# The particle dump of every deck (2D decks; include after the time step is set, before the run,
# and cdsph_dump_end.inc after the last run):
#   <out>.dump    every t_dump s (the deck's default; -var t_dump 0: none), LAMMPS text dump with
#                 the columns id type mass x y z vx vy vz rho pressure sigma_vm sigma1 sigma2
#                 damage volume radius i_phase i_crack (SI units; stresses tension positive,
#                 pressure compression positive), the last frame the state at the end of the run.
#                 Pressure, stress and damage come from compute cdsph/atom (docs/compute_cdsph_atom.md);
#                 radius = sqrt(volume)/2 is a display size (half the particle's spacing).
#                 MDAnalysis opens it: mda.Universe(dump, format='LAMMPSDUMP', additional_columns=True);
#                 OVITO and cdsph vtk (XML VTK for ParaView) too.
#   -var dump_time 1  adds the time of each frame to its header (dump_modify time yes: OVITO's
#                 "Time" attribute, cdsph vtk's time series); MDAnalysis 2.11 cannot read such a
#                 dump (its reader expects ITEM: TIMESTEP first), so it is off by default
#   -var image 1  also <out>.<step>.png at the same steps (the end of the run included): the crack
#                 pattern (dump image, looking down z): intact rock grey, tensile cracks red, shear
#                 cracks blue, water light blue, boundary particles dark grey, each drawn with its
#                 spacing as diameter
# Expects out, t_dump and the equal-style variable dt; the stock water decks set tait_rho0 and
# tait_c0 (their pair sph/taitwater is not a CDSPH style: compute cdsph/atom tait rho0 c0).
variable        t_dump index 0.1
variable        image index 0
variable        dump_time index 0
variable        tait_rho0 index 0
variable        tait_c0 index 0
if "${tait_rho0} > 0" then "variable cdsph_atom_args string 'tait ${tait_rho0} ${tait_c0}'" &
  else "variable cdsph_atom_args string ''"
variable        cdsph_every equal ternary(round(${t_dump}/${dt})>1,round(${t_dump}/${dt}),1)
compute         cdsph_atom all cdsph/atom rho pressure sigma_vm sigma1 sigma2 damage volume ${cdsph_atom_args}
variable        cdsph_radius atom 0.5*sqrt(c_cdsph_atom[7])
variable        cdsph_cols string "id type mass x y z vx vy vz c_cdsph_atom[1] c_cdsph_atom[2] c_cdsph_atom[3] c_cdsph_atom[4] c_cdsph_atom[5] c_cdsph_atom[6] c_cdsph_atom[7] v_cdsph_radius i_phase i_crack"
variable        cdsph_mods string "colname c_cdsph_atom[1] rho colname c_cdsph_atom[2] pressure colname c_cdsph_atom[3] sigma_vm colname c_cdsph_atom[4] sigma1 colname c_cdsph_atom[5] sigma2 colname c_cdsph_atom[6] damage colname c_cdsph_atom[7] volume colname v_cdsph_radius radius"
if "${dump_time} == 1" then "variable cdsph_mods string '${cdsph_mods} time yes'"
if "${t_dump} > 0" then &
  "dump cdsph all custom ${cdsph_every} ${out}.dump ${cdsph_cols}" &
  "dump_modify cdsph sort id ${cdsph_mods}"
# the crack pattern: 0 intact rock, 1 tensile crack, 2 shear crack (i_crack), 3 water, 4 boundary
variable        cdsph_state atom ternary(i_phase==0,3,ternary(i_phase==3,4,i_crack))
variable        cdsph_diam atom sqrt(c_cdsph_atom[7])
# the view: centred on the particles as they are now, which fill 90% of the image (dump image
# scales an orthographic view to twice the largest box length, z included)
variable        cdsph_w equal bound(all,xmax)-bound(all,xmin)
variable        cdsph_h equal bound(all,ymax)-bound(all,ymin)
variable        cdsph_izoom equal $(2*ternary(lx>ly,ternary(lx>lz,lx,lz),ternary(ly>lz,ly,lz))/(1.1*ternary(v_cdsph_w>v_cdsph_h,v_cdsph_w,v_cdsph_h)))
variable        cdsph_icx equal $((0.5*(bound(all,xmin)+bound(all,xmax))-xlo)/lx)
variable        cdsph_icy equal $((0.5*(bound(all,ymin)+bound(all,ymax))-ylo)/ly)
variable        cdsph_image string "v_cdsph_state v_cdsph_diam size 1024 1024 box no 0.0"
variable        cdsph_imods string "pad 9 backcolor white amap 0 4 da 0.0 5 -0.5 0.5 gray 0.5 1.5 red 1.5 2.5 blue 2.5 3.5 deepskyblue min max dimgray"
if "${t_dump} > 0 && ${image} == 1" then &
  "dump cdsph_image all image ${cdsph_every} ${out}.*.png ${cdsph_image} center s ${cdsph_icx} ${cdsph_icy} 0.5 zoom ${cdsph_izoom}" &
  "dump_modify cdsph_image ${cdsph_imods}"
