# The tunnel of the QYS scene (qys_scene.inc): the horseshoe's rock particles deleted by fix
# cdsph/eps at the setup of the next run. Included before the in-situ run (-var excavation
# insitu), or after it (sudden, the default; gradual, from qys_gradual.inc).
region          arch block INF INF ${ys} INF INF INF units box
fix             dig1 rock cdsph/eps delete polygon 4 $(v_xt-5) ${yf} $(v_xt+5) ${yf} &
                $(v_xt+5) ${ys} $(v_xt-5) ${ys}
fix             dig2 rock cdsph/eps delete disc ${xt} ${ys} 5.0 region arch
