/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: SPH rock, elastic core (paper Eqs. 1, 4-6)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/rock-damage,PairSPHRockDamage);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_ROCK_DAMAGE_H
#define LMP_PAIR_SPH_ROCK_DAMAGE_H

#include "pair.h"

namespace LAMMPS_NS {

class PairSPHRockDamage : public Pair {
 public:
  PairSPHRockDamage(class LAMMPS *);
  ~PairSPHRockDamage() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 protected:
  int kernel;
  double art_eps, art_n;    // Monaghan artificial stress: epsilon and exponent n

  // per type
  double *rho0, *K, *G, *cp, *E, *nu;
  // per type pair
  double **h, **beta1, **beta2, **dp, **cut;

  int phase_index, s_index, ds_index;
  int nmax;
  double **gradv;    // velocity gradient L^{ab} = dv^a/dx^b (9), local + ghost partial sums
  double **rart;     // artificial stress R (6: xx yy zz xy xz yz) of local and ghost atoms
  double **ssm;      // kernel-smoothed Cauchy stress (6) and the Shepard weight (7th), local
  int commflag;

  void allocate();
  void grow(int);
  void artificial_stress(int i, const double *s, double p, double rho, double *r) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
