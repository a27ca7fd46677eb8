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

#include "cdsph_strength.h"
#include "fix.h"

#include <memory>

namespace LAMMPS_NS {

class FixCDSPHFracture : public Fix {
 public:
  FixCDSPHFracture(class LAMMPS *, int, char **);
  ~FixCDSPHFracture() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  int modify_param(int, char **) override;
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
  int phase_index, crack_index, wfac_index, s_index;
  bigint count[2];    // tensile, shear (cumulative over the run history)

  int check();
};

}    // namespace LAMMPS_NS

#endif
#endif
