/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: the terms of the SPH water (paper Eqs. 2-3, 16-18), one function each.

   With grad_a W_ab = x_ab F (F = (dW/dr)/r < 0), ir2 = 1/(r^2 + eta^2), eta^2 = 0.01 h^2:
     pressure + Monaghan viscosity   P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab, Pi_ab rhobar =
                 -alpha cbar h mu_ab + beta h^2 mu_ab^2, mu_ab = min(v_ab.x_ab, 0) ir2, with
                 1/rhobar the mean of 1/rho_a and 1/rho_b           (pressure_viscosity_term)
     Morris laminar viscosity        (mu_a + mu_b)/(rho_a rho_b) F r^2 ir2 v_ab   (morris_factor)
     delta-SPH (Molteni & Colagrossi 2009, hydrostatic part removed as Fourtakas et al. 2019)
                 2 delta h cbar (rho_b - rho_a - rho^H_ba) F m_b/rho_b          (delta_density)
     XSPH        eps m_b / rhobar_ab (v_b - v_a) W_ab                        (xsph_weight)
     repulsion   chi [(r0/r)^12 - (r0/r)^4] / r^2 for r < r0, along x_ab (Eq. 18, Monaghan 1994)
                 (eq18_repulsion): the water-DP force and the water-wall safety net
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_FLUID_TERMS_H
#define LMP_CDSPH_FLUID_TERMS_H

namespace LAMMPS_NS {
namespace CDSPH {

  // scale [(r0/r)^12 - (r0/r)^4] / r^2 (the caller checks 0 < r^2 < r0^2); scale = chi for the
  // acceleration of the water particle, m chi for the force
  inline double eq18_repulsion(double r0sq, double rsq, double scale)
  {
    const double q4 = r0sq * r0sq / (rsq * rsq);
    return scale * (q4 * q4 * q4 - q4) / rsq;
  }

  // P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab with avc = 2 alpha cbar h, avb = 2 beta h^2
  inline double pressure_viscosity_term(double prho2_a, double prho2_b, double vdotr, double ir2,
                                        double avc, double avb, double irho_a, double irho_b)
  {
    const double muab = (vdotr < 0.0 ? vdotr : 0.0) * ir2;    // times h, folded into avc, avb
    return prho2_a + prho2_b + (-avc + avb * muab) * muab * 0.25 * (irho_a + irho_b);
  }

  // the Morris factor along v_ab (musum = mu_a + mu_b)
  inline double morris_factor(double musum, double irho_a, double irho_b, double F, double rsq,
                              double ir2)
  {
    return musum * irho_a * irho_b * F * rsq * ir2;
  }

  // delta-SPH: coefficient of the density diffusion, times m_b/rho_b for a and -m_a/rho_a for b
  // (dfac = 2 delta h cbar, drh = rho_b - rho_a - rho^H_ba)
  inline double delta_density(double dfac, double drh, double F)
  {
    return -dfac * drh * F;
  }

  // XSPH weight eps/2 (1/rho_a + 1/rho_b) W_ab (wfac = sigma/h^d)
  inline double xsph_weight(double wfac, double w, double eps, double irho_a, double irho_b)
  {
    return 0.5 * wfac * w * eps * (irho_a + irho_b);
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
