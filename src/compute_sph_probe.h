/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: kernel-weighted (Shepard) probe of SPH pressure and density at a point
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/probe,ComputeSPHProbe);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_PROBE_H
#define LMP_COMPUTE_SPH_PROBE_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSPHProbe : public Compute {
 public:
  ComputeSPHProbe(class LAMMPS *, int, char **);
  ~ComputeSPHProbe() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  double xp[3], h, rho0, c0, B;
  int kernel;
};

}    // namespace LAMMPS_NS

#endif
#endif
