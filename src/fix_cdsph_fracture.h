/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: fracture switch (paper Eqs. 7-8)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(cdsph/fracture,FixCDSPHFracture);
// clang-format on
#else

#ifndef LMP_FIX_CDSPH_FRACTURE_H
#define LMP_FIX_CDSPH_FRACTURE_H

#include "cdsph_interface.h"
#include "cdsph_strength.h"
#include "fix.h"

#include <memory>
#include <string>

namespace LAMMPS_NS {

class FixCDSPHFracture : public Fix, public CDSPH::DamageModel {
 public:
  FixCDSPHFracture(class LAMMPS *, int, char **);
  ~FixCDSPHFracture() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  int modify_param(int, char **) override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void update_damage() override;
  double compute_vector(int) override;
  double compute_scalar() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // Weibull factor of an atom: the same on any number of ranks
  static double weibull(int seed, tagint id, double m);

 private:
  std::unique_ptr<CDSPH::StrengthCriterion> criterion;    // from cdsph_strength.h's registry
  int *typeset;    // types with strength parameters (others never fail)
  int strength_on;
  int smooth;    // test the kernel-smoothed stress of the rock pair style
  class PairSPHRockDamage *rock;
  int weibull_flag, seed;
  double wm;
  double vref;       // Weibull reference volume (0: none, the factors do not scale with the volume)
  int softening;     // 0: the paper's brittle switch; 1: regularised softening (cdsph_damage.h)
  double band;       // crack band width / particle spacing
  int open_dp;       // -1 auto (dp with pair sph/dp-contact, else ip), 0 ip, 1 dp
  int open_to_dp;    // what init() decided
  int residual_state;    // 'residual incremental': the broken part's own state (cdsph_damage.h)
  int dres_index;        // its per-atom d2_dres (Delta 6, dissipation 1)
  double friction;       // the dissipation of its returns (J), summed
  std::string softening_only;    // a mode-softening keyword given (band, open, residual)
  double *gf1, *gf2;             // per type fracture energy in tension and shear (J/m^2)
  int phase_index, crack_index, wfac_index, s_index, dmg_index, kappa_index, gdiss_index;
  bigint count[2];      // tensile, shear (cumulative over the run history)
  bigint nbroken;       // softening: particles at D = 1
  double dissipated;    // softening: fracture energy dissipated (J)
  bigint nsnap;         // softening: particles whose crack band is too wide to soften (kf <= 1)

  int softening_keyword(int, int, char **, int &, int &);
  int check();
  int check_brittle();
  bool tested_stress(int, double **, double *) const;
  int open_cracks();
  double kappa_f(int i, int mode, double &f) const;
  void account();
};

}    // namespace LAMMPS_NS

#endif
#endif
