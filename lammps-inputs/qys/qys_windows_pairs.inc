# Pair coefficients of the resolutions of qys_scene.inc (-var dx_fine; qys_windows.inc): each
# band's own h = hfac * spacing and spacing (types 1-3 at dx_fine, 4-5 at dx, 6-7 at 2 dx_fine),
# the pairs across mixed ("pair_coeff I J style mix": arithmetic means of h, dp, d0, k_n, mu; a
# pair within a band thus gets the band's h and dp, as the uniform scene's pair_coeff * *; under
# hybrid/overlay a sub-style acts on a type pair only through a pair_coeff of its own, so
# pair_modify mix alone would leave the pairs across the bands without rock and contact terms).
# Across the bands a matrix-bedding contact takes the mean of the two materials' k_n and mu
# (within a band: the bedding's, as the uniform scene).
pair_coeff      1 1 sph/rock-damage ${rho_r} ${E1} ${nu1} ${hf} beta1 1 beta2 2 dp ${dx_fine}
pair_coeff      2 2 sph/rock-damage ${rho_r} ${E2} ${nu2} ${hf} beta1 1 beta2 2 dp ${dx_fine}
pair_coeff      3 3 sph/rock-damage ${rho_r} ${E1} ${nu1} ${hf} beta1 1 beta2 2 dp ${dx_fine}
pair_coeff      4 4 sph/rock-damage ${rho_r} ${E1} ${nu1} ${h} beta1 1 beta2 2 dp ${dx}
pair_coeff      5 5 sph/rock-damage ${rho_r} ${E2} ${nu2} ${h} beta1 1 beta2 2 dp ${dx}
pair_coeff      1*3 1*3 sph/dp-contact ${kn1} ${kn1} ${mu1} ${dx_fine}
pair_coeff      1*3 2 sph/dp-contact ${kn2} ${kn2} ${mu2} ${dx_fine}
pair_coeff      4*5 4*5 sph/dp-contact ${kn1} ${kn1} ${mu1} ${dx}
pair_coeff      4*5 5 sph/dp-contact ${kn2} ${kn2} ${mu2} ${dx}
if "${nbands} == 3" then &
  "pair_coeff 6 6 sph/rock-damage ${rho_r} ${E1} ${nu1} $(v_hfac*v_dxm) beta1 1 beta2 2 dp ${dxm}" &
  "pair_coeff 7 7 sph/rock-damage ${rho_r} ${E2} ${nu2} $(v_hfac*v_dxm) beta1 1 beta2 2 dp ${dxm}" &
  "pair_coeff 6*7 6*7 sph/dp-contact ${kn1} ${kn1} ${mu1} ${dxm}" &
  "pair_coeff 6*7 7 sph/dp-contact ${kn2} ${kn2} ${mu2} ${dxm}" &
  "pair_coeff 4*5 6*7 sph/dp-contact mix"
pair_coeff      * 3 sph/dp-contact 0 0 0 ${dx_fine}          # water is not a contact partner
pair_coeff      1*${ntypes} 1*${ntypes} sph/rock-damage mix    # every pair of two types: the bands' means
pair_coeff      1*2 4*${ntypes} sph/dp-contact mix
