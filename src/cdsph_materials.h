/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: material laws and their stable time steps, each defined once.

   Water (weakly compressible, paper Eq. 3): Tait's equation of state with gamma = 7,
     P = B ((rho/rho0)^7 - 1),  B = c0^2 rho0 / 7.
   Rock (linear elastic, paper Eq. 5): from Young's modulus E and Poisson's ratio nu,
     K = E / (3 (1 - 2 nu)),  G = E / (2 (1 + nu)),  c_p = sqrt((K + 4 G / 3) / rho0),
     pressure P = K (rho/rho0 - 1).
   Stable time steps (each measured, see the constants):
     rock     dt <= min(0.25 h, 0.3 dp) / c_p
     water    dt <= 0.15 h / c0
     contact  dt <= 0.2 sqrt(m_eff / k_n)
   The pair styles report these limits (cdsph_interface.h) and fix cdsph/integrate 'dt auto'
   takes the smallest of them.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_MATERIALS_H
#define LMP_CDSPH_MATERIALS_H

#include <cmath>

namespace LAMMPS_NS {
namespace CDSPH {

  /* ---------------- water: Tait ---------------- */

  inline double tait_B(double c0, double rho0)
  {
    return c0 * c0 * rho0 / 7.0;
  }

  // P = B ((rho/rho0)^7 - 1)
  inline double tait_pressure(double rho, double rho0, double B)
  {
    const double t = rho / rho0;
    const double t2 = t * t;
    return B * (t2 * t2 * t2 * t - 1.0);
  }

  // inverse: the density at pressure P
  inline double tait_density(double p, double rho0, double B)
  {
    return rho0 * pow(1.0 + p / B, 1.0 / 7.0);
  }

  // -rho0 d rho / d P at (rho, P): the hydrostatic density step per unit rho0 g . x
  inline double tait_hydrostatic_slope(double rho, double rho0, double B, double p)
  {
    return -rho0 * rho / (7.0 * (B + p));
  }

  /* ---------------- rock: linear elasticity ---------------- */

  struct Elastic {
    double K, G, cp;    // bulk and shear modulus (Pa), P-wave speed (m/s)
  };

  inline double bulk_modulus(double E, double nu)
  {
    return E / (3.0 * (1.0 - 2.0 * nu));
  }

  inline double shear_modulus(double E, double nu)
  {
    return E / (2.0 * (1.0 + nu));
  }

  inline double p_wave_speed(double K, double G, double rho0)
  {
    return sqrt((K + 4.0 * G / 3.0) / rho0);
  }

  inline Elastic elastic_from(double E, double nu, double rho0)
  {
    Elastic m;
    m.K = bulk_modulus(E, nu);
    m.G = shear_modulus(E, nu);
    m.cp = p_wave_speed(m.K, m.G, rho0);
    return m;
  }

  // P = K (rho/rho0 - 1), compression positive
  inline double rock_pressure(double K, double rho, double rho0)
  {
    return K * (rho / rho0 - 1.0);
  }

  /* ---------------- stable time steps ---------------- */

  // Rock: measured on the oscillating plate (bench/stability_map.py, docs/speed_accuracy.md): at
  // h = 1.2 dp runs hold at 0.25 h/c_p and diverge at 0.3; at h = 1.5 dp they diverge at
  // 0.25 h/c_p and hold at 0.2, i.e. the step is set by the spacing, 0.3 dp/c_p, once h > 1.2 dp
  constexpr double ROCK_COURANT_H = 0.25;
  constexpr double ROCK_COURANT_DP = 0.3;
  inline double rock_timestep(double h, double dp, double cp)
  {
    const double a = ROCK_COURANT_H * h, b = ROCK_COURANT_DP * dp;
    return (a < b ? a : b) / cp;
  }

  // Water: the dam break with the Wendland kernel and h = 2 dx diverges after the impact on the
  // far wall at 0.2 h/c0 and runs to the end at 0.15 and 0.125 (docs/validation.md)
  constexpr double WATER_COURANT = 0.15;
  inline double water_timestep(double h, double c0)
  {
    return WATER_COURANT * h / c0;
  }

  // Contact spring: 0.2 of 1/omega = sqrt(m_eff/k_n), about 30 steps per contact period
  constexpr double CONTACT_STEP_FRACTION = 0.2;
  inline double contact_timestep(double meff, double kn)
  {
    return CONTACT_STEP_FRACTION * sqrt(meff / kn);
  }

  // true when the time step dt exceeds a style's stability limit; a deck that sets dt by the
  // style's own formula lands on the limit up to the last digit, which is not a violation
  inline bool timestep_exceeds(double dt, double limit)
  {
    return dt > limit * (1.0 + 1.0e-6);
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
