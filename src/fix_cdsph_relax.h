/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: particle relaxation (shifting) before a run, for multi-resolution lattices
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(cdsph/relax,FixCDSPHRelax);
// clang-format on
#else

#ifndef LMP_FIX_CDSPH_RELAX_H
#define LMP_FIX_CDSPH_RELAX_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixCDSPHRelax : public Fix {
 public:
  FixCDSPHRelax(class LAMMPS *, int, char **);
  ~FixCDSPHRelax() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_pre_exchange() override;
  void pre_exchange() override {}
  double compute_vector(int) override;

 private:
  int niter;      // iterations
  double coef;    // C of x -= C h_i^2 sum_j V_j grad W_ij
  double cap;     // largest shift of one iteration, in spacings (V_i^(1/d))
  int done;       // 1 once the relaxation of the next run is done
  int phase_index;
  class NeighList *list;

  // per (phase of i, type of i, type of j): h_ij of the style that models i (0: no pair),
  // sigma_d / h_ij^(d+2) and the kernel
  int ntab;
  std::vector<double> tab_h, tab_fac;
  std::vector<int> tab_kernel;

  double **shift, **xhold;
  int nmax;
  int nrebuild;
  double result[5];

  int slot(int p, int ti, int tj) const { return (p * (ntab + 1) + ti) * (ntab + 1) + tj; }
  void reneighbor();
  double sweep(int move, double &stepmax);
};

}    // namespace LAMMPS_NS

#endif
#endif
