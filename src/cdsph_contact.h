/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: contact sub-models of the discontinuous particles (paper Eqs. 9-13).

   For a pair i, j at distance d with unit normal n = (x_i - x_j)/d, overlap U_n = d0 - d:
     normal       F_n = max(0, k_n U_n - c_n v_n),  c_n = 2 zeta sqrt(m_eff k_n)   (normal_force)
     shear        the stored force is rotated into the current tangent plane, magnitude kept
                  (rotate_shear), incremented F_s <- F_s - k_s v_t dt (increment_shear), and
                  capped at mu F_n (Coulomb, Eq. 13: coulomb_cap)
   Like the GRANULAR package's gran_sub_mod_* these are small and separate; unlike them they are
   inline functions, not virtual calls, because they sit in the pair loop.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_CONTACT_H
#define LMP_CDSPH_CONTACT_H

#include <cmath>

namespace LAMMPS_NS {
namespace CDSPH {

  // spring k_n U_n with viscous damping of fraction zeta of critical, never attractive
  inline double normal_force(double kn, double un, double zeta, double meff, double vn)
  {
    double fn = kn * un;
    if (zeta > 0.0) fn -= 2.0 * zeta * sqrt(meff * kn) * vn;
    return fn < 0.0 ? 0.0 : fn;
  }

  // effective mass of the pair; a fixed boundary particle takes none
  inline double contact_mass(double mi, double mj, bool i_fixed, bool j_fixed)
  {
    double meff = mi * mj / (mi + mj);
    if (j_fixed) meff = mi;
    if (i_fixed) meff = mj;
    return meff;
  }

  // rotate the stored shear force fs into the plane normal to n, keeping its magnitude
  inline void rotate_shear(double *fs, const double *n)
  {
    const double old = sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
    if (!(old > 0.0)) return;
    const double fsn = fs[0] * n[0] + fs[1] * n[1] + fs[2] * n[2];
    fs[0] -= fsn * n[0];
    fs[1] -= fsn * n[1];
    fs[2] -= fsn * n[2];
    const double now = sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
    const double scale = (now > 0.0) ? old / now : 0.0;
    fs[0] *= scale;
    fs[1] *= scale;
    fs[2] *= scale;
  }

  // elastic shear increment over one step: F_s -= k_s dt v_t
  inline void increment_shear(double *fs, double ks_dt, const double *vt)
  {
    fs[0] -= ks_dt * vt[0];
    fs[1] -= ks_dt * vt[1];
    fs[2] -= ks_dt * vt[2];
  }

  // Coulomb cap: sliding keeps |F_s| = cap = mu F_n
  inline void coulomb_cap(double *fs, double cap)
  {
    const double fsmag = sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
    if (fsmag > cap) {
      const double s = (fsmag > 0.0) ? cap / fsmag : 0.0;
      fs[0] *= s;
      fs[1] *= s;
      fs[2] *= s;
    }
  }

  // the energy the Coulomb cap dissipates when it caps the trial shear force fs: cap x the
  // slip (|F_trial| - cap) / k_s; 0 below the cap or without shear stiffness
  inline double slip_loss(const double *fs, double cap, double ks)
  {
    if (ks <= 0.0) return 0.0;
    const double ftrial = sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
    return ftrial > cap ? cap * (ftrial - cap) / ks : 0.0;
  }

  // the energy of a shear spring that carries fs: |F_s|^2 / 2 k_s
  inline double shear_spring_energy(const double *fs, double ks)
  {
    return ks > 0.0 ? 0.5 * (fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]) / ks : 0.0;
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
