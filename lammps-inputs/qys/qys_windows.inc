# Several resolutions for qys_scene.inc (-var dx_fine D; issue 16), placed by the command
# cdsph/bands (docs/cdsph_bands.md): particles of spacing D in two square windows, one around
# the tunnel's outline and one around the cave's, each reaching `margin` beyond the opening's
# bounding box; with three bands (D < dx/2) a shell `shell` wide around them at 2 D; spacing dx
# outside. The command puts every band edge on a multiple of Lw, the smallest multiple of dx
# that is also one of D (and of 2 D with three bands), so that each band's rows meet every edge
# half a spacing away and no two particles of neighbouring bands come closer than their mean
# spacing (with edges on multiples of dx only, D = 0.35 or 0.4 m put pairs at 0.64-0.71 D and
# broke the in-situ state: docs/qys.md, "Band edges"); it refuses Lw > 10 dx (choose D with
# D/dx a simple ratio). Neither a window nor the shell is kept inside the rock: with Lw >= 7 m
# they can reach into the face rows (0.35 m, roof: the shell fills y 70-73 m for x 7-63 m),
# which then have its spacing. Types 1 (matrix) in the windows, 6 in the shell and 4 outside;
# fix cdsph/eps makes the bedding (2, 7, 5) and the cave water (3) afterwards. Expects dx,
# dx_fine, nbands, margin, shell, the tunnel (xt, yf, ys, yk), the cave (xcv, ycv, R_cave) and
# the region `all`; defines the groups window_atoms and shell_atoms.
region          tunnel_wall block $(v_xt-5.0) $(v_xt+5.0) ${yf} ${ys} INF INF units box
region          tunnel_arch_half block INF INF ${ys} INF INF INF units box
region          tunnel_arch_disc cylinder z ${xt} ${ys} 5.0 INF INF units box
region          tunnel_arch intersect 2 tunnel_arch_disc tunnel_arch_half units box
region          tunnel_outline union 2 tunnel_wall tunnel_arch units box
region          cave_outline sphere ${xcv} ${ycv} 0 ${R_cave} units box
if "${nbands} == 3" then &
  "cdsph/bands all ${dx} 4 fine ${dx_fine} 1 around tunnel_outline around cave_outline margin ${margin} shell ${shell} 6" &
else &
  "cdsph/bands all ${dx} 4 fine ${dx_fine} 1 around tunnel_outline around cave_outline margin ${margin}"
group           window_atoms type 1
if "${nbands} == 3" then "group shell_atoms type 6" else "group shell_atoms empty"
