/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: regularised softening of the fracture switch (fix cdsph/fracture mode
   softening), one scalar damage D per particle.

   The stress that pair sph/rock-damage integrates (S from the Jaumann rate, P from the density)
   is the effective, undamaged stress. The loading ratio r of the strength criterion (r = 1 on
   its surface, w included) drives a history kappa = max(1, max over time of r); the damage follows
   a linear softening in the criterion's equivalent stress (Hillerborg's cohesive crack in a crack
   band of width b, Bazant & Oh 1983):
     equivalent stress  f (kf - kappa) / (kf - 1) for 1 <= kappa <= kf, 0 beyond
     D(kappa)           1 - (kf / kappa - 1) / (kf - 1)
     kf                 2 E G_f / (f^2 b)      (f: w sigma_t in tension, w UCS in shear)
   so that a particle dissipates G_f / b per unit volume before it has no strength left, and a
   band of particles one spacing wide dissipates G_f per unit crack area, whatever the spacing.
   In uniaxial stress the energy released, (psi(sigma) - psi(r)) dD with psi the elastic energy
   density, sums to G_f / b at kappa = kf; in other states it is what the law gives, not G_f / b
   exactly (damage_dissipation). kf <= 1 (b >= 2 E G_f / f^2, the crack band too wide for the
   energy: snap-back) cannot soften: such a particle breaks at once.

   The nominal stress (momentum and artificial stress) keeps what a closed crack carries:
     sigma_n = (1 - D) sigma + D r(sigma)
   with r the residual stress of the principal stresses s1 >= s2 >= s3 (tension positive), in
   the same principal directions: r1 = min(s1, 0), r2 = max(min(s2, 0), N r1),
   r3 = max(s3, N r1), N = (1 + sin phi)/(1 - sin phi). So a broken particle carries no tension and
   compression up to N times its confinement (cohesionless Mohr-Coulomb, friction only), keeping
   the confinement its neighbours give it: under hydrostatic or well-confined compression it
   carries its whole stress, at a free surface (s1 = 0) nothing. (Scaling the deviator at
   constant pressure instead turns a free-surface particle's axial load into a lateral push:
   0.14 of the axial stress in the UCS sample, which blew the surface apart at 2-5 m/s.)

   'residual incremental' (fix cdsph/fracture): r above is a function of the effective stress,
   not a potential of the strain (bench/residual_energy.py: a crack that opens in tension and
   closes again gets r back without the work, so the energy account cannot close). With this
   option the broken part has a state of its own: the effective stress minus the part of it
   the crack has taken, Delta (per atom, d2_dres), R = r(c - Delta), and after each force call
   Delta = c - R (residual_return). So the opening of a crack goes into Delta, not into what the
   residual carries when it closes; the return's plastic work V D R : C^-1 (c - Delta_old - R)
   (backward Euler) is the friction (and opening) dissipation of the broken part, counted.
   (psi(c - Delta_old) - psi(R) instead would add half the square of each step's increment, which
   is not small for a broken particle's noisy strain rate: in ucs_progressive.in at dx 4 mm it
   claimed 84 J/m against the 10.6 J/m the platens paid.) Delta turns with the particle's spin
   as S does (pair sph/rock-damage's stress_rates()).
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_DAMAGE_H
#define LMP_CDSPH_DAMAGE_H

#include "cdsph_rock_terms.h"

#include <cmath>

namespace LAMMPS_NS {
namespace CDSPH {

  // kf of the linear softening (kappa at which the strength is gone)
  inline double softening_kappa_f(double E, double G_f, double f, double band)
  {
    return 2.0 * E * G_f / (f * f * band);
  }

  // damage of the linear softening at history kappa (>= 1 once the criterion is met)
  inline double softening_damage(double kappa, double kf)
  {
    if (kappa <= 1.0) return 0.0;
    if (kf <= 1.0 || kappa >= kf) return 1.0;
    return 1.0 - (kf / kappa - 1.0) / (kf - 1.0);
  }

  // elastic energy per unit volume of the Cauchy stress c (6 components): s:s / 4G + p^2 / 2K
  inline double elastic_energy_density(const double *c, double G, double K)
  {
    const double p = -(c[0] + c[1] + c[2]) / 3.0;
    const double s0 = c[0] + p, s1 = c[1] + p, s2 = c[2] + p;
    const double ss = s0 * s0 + s1 * s1 + s2 * s2 + 2.0 * (c[3] * c[3] + c[4] * c[4] + c[5] * c[5]);
    return ss / (4.0 * G) + p * p / (2.0 * K);
  }

  // what friction alone holds of the principal stresses s1 >= s2 >= s3 (tension positive): no
  // tension, and no compression beyond N times the least compressive one (cohesionless
  // Mohr-Coulomb with the confinement kept)
  inline void residual_principal(const double *ev, double N, double *out)
  {
    const double s1 = fmin(ev[0], 0.0);
    out[0] = s1;
    out[1] = fmax(fmin(ev[1], 0.0), N * s1);
    out[2] = fmax(fmin(ev[2], 0.0), N * s1);
  }

  // nominal Cauchy stress of the effective Cauchy stress c (6 components) at damage D:
  // (1 - D) c + D r, with r the residual of c (residual_principal, same principal directions),
  // also returned in res if asked for
  inline void damaged_stress(const double *c, double D, double N, double *out,
                             double *res = nullptr)
  {
    double m[3][3] = {{c[0], c[3], c[4]}, {c[3], c[1], c[5]}, {c[4], c[5], c[2]}};
    double ev[3], evec[3][3];
    MathEigen::jacobi3(m, ev, evec, -1);    // decreasing; column k is the k-th eigenvector
    double r[3];
    residual_principal(ev, N, r);
    double rm[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    static constexpr int ia[6] = {0, 1, 2, 0, 0, 1}, ib[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 3; k++)
      for (int q = 0; q < 6; q++) rm[q] += r[k] * evec[ia[q]][k] * evec[ib[q]][k];
    for (int q = 0; q < 6; q++) out[q] = (1.0 - D) * c[q] + D * rm[q];
    if (res)
      for (int q = 0; q < 6; q++) res[q] = rm[q];
  }

  // a : C^-1 b of two stresses (6 components) for isotropic elasticity: dev a : dev b / 2G +
  // p_a p_b / K with p = -tr/3
  inline double compliance_product(const double *a, const double *b, double G, double K)
  {
    const double pa = -(a[0] + a[1] + a[2]) / 3.0, pb = -(b[0] + b[1] + b[2]) / 3.0;
    double dd = 0.0;
    for (int k = 0; k < 3; k++) dd += (a[k] + pa) * (b[k] + pb);
    for (int k = 3; k < 6; k++) dd += 2.0 * a[k] * b[k];
    return dd / (2.0 * G) + pa * pb / K;
  }

  // the damage model's free energy per unit volume, (1 - D) psi(c) + D psi(r) (psi: the elastic
  // energy density, r the residual of c from damaged_stress): what a damaged particle stores,
  // the rock pair style's energy
  inline double damaged_energy_density(const double *c, const double *r, double D, double G,
                                       double K)
  {
    const double e = elastic_energy_density(c, G, K);
    return D > 0.0 ? (1.0 - D) * e + D * elastic_energy_density(r, G, K) : e;
  }

  // energy per unit volume released when D grows by dD at fixed strain: (psi(c) - psi(r)) dD,
  // the dissipation of the damage (fix cdsph/fracture's fracture energy); in uniaxial stress
  // with the linear softening it sums to G / b from kappa = 1 to kf
  inline double damage_dissipation(const double *c, double dD, double N, double G, double K)
  {
    double out[6], r[6];
    damaged_stress(c, 1.0, N, out, r);
    return (elastic_energy_density(c, G, K) - elastic_energy_density(r, G, K)) * dD;
  }

  // nominal stress with the residual of its own state (residual incremental): (1 - D) c + D R,
  // R = r(c - delta), also returned in res if asked for
  inline void damaged_stress_state(const double *c, const double *delta, double D, double N,
                                   double *out, double *res = nullptr)
  {
    double t[6], r[6], tmp[6];
    for (int k = 0; k < 6; k++) t[k] = c[k] - delta[k];
    damaged_stress(t, 1.0, N, tmp, r);
    for (int k = 0; k < 6; k++) out[k] = (1.0 - D) * c[k] + D * r[k];
    if (res)
      for (int k = 0; k < 6; k++) res[k] = r[k];
  }

  // the return of the broken part's state after a force call: R = r(c - delta), delta = c - R;
  // returns the energy per unit volume of the broken part the return removes,
  // psi(c - delta) - psi(R) (>= 0 where r lowers the energy), and R in res
  inline double residual_return(const double *c, double *delta, double N, double G, double K,
                                double *res)
  {
    double t[6], tmp[6];
    for (int k = 0; k < 6; k++) t[k] = c[k] - delta[k];
    damaged_stress(t, 1.0, N, tmp, res);
    for (int k = 0; k < 6; k++) delta[k] = c[k] - res[k];
    // the plastic work of the return, R : C^-1 (t - R) (backward Euler)
    double d[6];
    for (int k = 0; k < 6; k++) d[k] = t[k] - res[k];
    return compliance_product(res, d, G, K);
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
