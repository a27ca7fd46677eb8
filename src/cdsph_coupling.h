/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: water-solid coupling (paper Eqs. 16-17; Adami, Hu & Adams 2012).

   A solid particle s (wall, IP, or DP with 'dp pressure') takes its state from the water f
   around it, from the Shepard sums over its water neighbours (shepard_add):
     s0 = sum W_sf,  s1 = sum P_f W_sf,  s2 = sum rho_f (g . x_sf) W_sf,  s3..5 = sum v_f W_sf
   and then (solid_state)
     pressure   P_s = max(0, (s1 + s2) / s0)        (solids push, never pull)
     no-slip    v_s^wall = 2 v_s - (s3, s4, s5) / s0 (fixed walls: v_s = 0)
     density    rho_s from the inverse Tait EOS at P_s (rho0 when P_s = 0)
   and enters the water's pair terms with mass rho_s V0, V0 = m / rho_ref (solid_mass).
   The kernel normalisation cancels in the Shepard ratios.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_COUPLING_H
#define LMP_CDSPH_COUPLING_H

#include "cdsph_materials.h"

namespace LAMMPS_NS {
namespace CDSPH {

  // add water particle f (pressure p, density rho, velocity v, g . x_sf = gdx) with kernel
  // shape w to the solid's six Shepard sums
  inline void shepard_add(double *s, double w, double p, double rho, double gdx, const double *v)
  {
    s[0] += w;
    s[1] += p * w;
    s[2] += rho * gdx * w;
    s[3] += v[0] * w;
    s[4] += v[1] * w;
    s[5] += v[2] * w;
  }

  // the solid's pressure (returned), density and no-slip velocity from its sums s, its own
  // velocity vs and the Tait constants of its type
  inline double solid_state(const double *s, const double *vs, double rho0, double B, double &rho,
                            double *vwall)
  {
    double p = 0.0;
    if (s[0] > 0.0) {
      p = (s[1] + s[2]) / s[0];
      vwall[0] = 2.0 * vs[0] - s[3] / s[0];
      vwall[1] = 2.0 * vs[1] - s[4] / s[0];
      vwall[2] = 2.0 * vs[2] - s[5] / s[0];
    } else
      vwall[0] = vwall[1] = vwall[2] = 0.0;
    if (p < 0.0) p = 0.0;    // solids push, never pull
    rho = (p > 0.0) ? tait_density(p, rho0, B) : rho0;
    return p;
  }

  // the solid's mass in the water's sums: rho_s V0 with V0 = m / rho_ref
  inline double solid_mass(double m, double rho, double rho_ref)
  {
    return m * (rho / rho_ref);
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
