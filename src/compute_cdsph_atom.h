/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: per-atom pressure, stress invariants and damage of the CDSPH particles,
   from the pair styles that model them
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cdsph/atom,ComputeCDSPHAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_CDSPH_ATOM_H
#define LMP_COMPUTE_CDSPH_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeCDSPHAtom : public Compute {
 public:
  ComputeCDSPHAtom(class LAMMPS *, int, char **);
  ~ComputeCDSPHAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  std::vector<int> which;    // the attributes, in output order
  int nmax;
  int phase_index, crack_index, dmg_index;
  int tait_flag;    // 1: Tait pressure for particles no CDSPH pair style models
  double tait_rho0, tait_B;
  int warned;
  class PairSPHRockDamage *rock;
  class PairSPHFluidLJ *water;
  int dp_mode;          // DP_CONTACT: a DP's stress from its contacts; DP_FROZEN: at its crack
  int dp_mode_given;    // 1: set by the keyword, 0: the default (contact where in use)
  class PairSPHDPContact *contact;    // pair sph/dp-contact (also a hybrid sub-style), dp contact
  double **cvir;                      // its per-atom contact virial on this step

  bool state_of(int i, double *sigma);
};

}    // namespace LAMMPS_NS

#endif
#endif
