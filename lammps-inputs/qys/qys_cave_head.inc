# -var cave head (qys_scene.inc, docs/qys.md): at the end of the in-situ phase the cave water is
# set back to the aquifer head, p_cave at the cave centre and hydrostatic about it,
# p = p_cave + rho_w g (ycv - y), by giving each water particle the Tait density of that pressure
# (rho0 1000, c0 = c0w, gamma 7: the EOS of pair sph/fluid-lj and of the cave_p monitor). Without
# it (cave sealed, the default) the water keeps the squeeze of the in-situ phase.
variable        B_head equal 1000.0*${c0w}^2/7
variable        rho_head atom 1000.0*(1.0+(${p_cave}+1000.0*9.81*(${ycv}-y))/${B_head})^(1.0/7.0)
group           cave_water type 3
set             group cave_water sph/rho v_rho_head
print           "QYS cave head: the cave water reset to ${p_cave} Pa at the cave centre (hydrostatic about it, c0 ${c0w} m/s)"
