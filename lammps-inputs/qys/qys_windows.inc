# Two resolutions for qys_scene.inc (-var dx_fine D; issue 16): particles of spacing D in two square
# windows, one around the tunnel and one around the cave, each margin beyond the opening's bounding
# box, with edges on multiples of dx (between the rows of both lattices); spacing dx outside.
# Types 1 (matrix) in the windows and 4 (matrix) outside; fix cdsph/eps makes the bedding (2 and 5)
# and the cave water (3) afterwards. Expects dx, dx_fine, margin, pt, the tunnel (xt, yf, yk) and
# the cave (xcv, ycv, R_cave) and the region `all`; defines the group window_atoms.
variable        wt_xlo equal floor((${xt}-5.0-${margin})/${dx})*${dx}
variable        wt_xhi equal ceil((${xt}+5.0+${margin})/${dx})*${dx}
variable        wt_ylo equal floor((${yf}-${margin})/${dx})*${dx}
variable        wt_yhi equal ceil((${yk}+${margin})/${dx})*${dx}
variable        wc_xlo equal floor((${xcv}-${R_cave}-${margin})/${dx})*${dx}
variable        wc_xhi equal ceil((${xcv}+${R_cave}+${margin})/${dx})*${dx}
variable        wc_ylo equal floor((${ycv}-${R_cave}-${margin})/${dx})*${dx}
variable        wc_yhi equal ceil((${ycv}+${R_cave}+${margin})/${dx})*${dx}
region          win_t block ${wt_xlo} ${wt_xhi} ${wt_ylo} ${wt_yhi} INF INF units box
region          win_c block ${wc_xlo} ${wc_xhi} ${wc_ylo} ${wc_yhi} INF INF units box
region          out_t block ${wt_xlo} ${wt_xhi} ${wt_ylo} ${wt_yhi} INF INF side out units box
region          out_c block ${wc_xlo} ${wc_xhi} ${wc_ylo} ${wc_yhi} INF INF side out units box
region          windows union 2 win_t win_c
region          in_windows intersect 2 all windows
region          outside intersect 3 all out_t out_c
create_atoms    4 region outside
lattice         sq ${dx_fine} origin 0.5 0.5 0.0
create_atoms    1 region in_windows
lattice         sq ${dx} origin 0.5 0.5 0.0
group           window_atoms region in_windows
print           "QYS two resolutions: dx_fine ${dx_fine} m in the windows [${wt_xlo}, ${wt_xhi}] x [${wt_ylo}, ${wt_yhi}] (tunnel) and [${wc_xlo}, ${wc_xhi}] x [${wc_ylo}, ${wc_yhi}] (cave), dx ${dx} m outside: $(count(window_atoms)) and $(count(all)-count(window_atoms)) particles"
