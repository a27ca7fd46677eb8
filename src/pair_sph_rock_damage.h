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

#include <vector>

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
  enum { ART_MONAGHAN = 0, ART_EXCESS = 1 };
  int art_form;    // f^n (Monaghan 2000) or its excess over the initial spacing, max(f^n - 1, 0)
  int correct;     // 1: kernel-gradient-corrected velocity gradient (default), 0: standard

  // per type
  double *rho0, *K, *G, *cp, *E, *nu;
  // per type pair
  double **h, **beta1, **beta2, **dp, **cut;
  double **ihh, **wfac, **ffac, **iwdp;    // 1/h, sigma/h^d, sigma/h^(d+2), 1/w(dp/h)
  double w_self;                           // shape w(0)

  int phase_index, s_index, ds_index;
  int nmax;
  static constexpr int NACC = 22;
  static constexpr double CORR_MIN_DET = 0.05;    // det(A) below which a particle is not corrected
  double **acc;       // pass-1 sums (reverse-communicated): L raw (0-8), A (9-14), smoothed
                      // Cauchy stress (15-20) and its Shepard weight (21)
  double **cauchy;    // Cauchy stress -P I + S (6: xx yy zz xy xz yz), local and ghost
  // pass-2 record per local and ghost rock particle: sigma/rho^2 (S), artificial stress R and
  // the correction B (each xx yy zz xy xz yz, slots PK_S/PK_R/PK_B: the 2D components first),
  // velocity, density, mass
  enum { P_SXX, P_SYY, P_SXY, P_RXX, P_RYY, P_RXY, P_BXX, P_BYY, P_BXY, P_VX, P_VY, P_RHO, P_M,
         P_VZ, P_SZZ, P_SXZ, P_SYZ, P_RZZ, P_RXZ, P_RYZ, P_BZZ, P_BXZ, P_BYZ, PK };
  static constexpr int PK_S[6] = {P_SXX, P_SYY, P_SZZ, P_SXY, P_SXZ, P_SYZ};
  static constexpr int PK_R[6] = {P_RXX, P_RYY, P_RZZ, P_RXY, P_RXZ, P_RYZ};
  static constexpr int PK_B[6] = {P_BXX, P_BYY, P_BZZ, P_BXY, P_BXZ, P_BYZ};
  double **pk;
  struct TypePair {
    double h, b1, b2, cbar, iwdp;
  };
  std::vector<TypePair> tpair;
  double **ssm;       // kernel-smoothed Cauchy stress (6) and the Shepard weight (7th), local
  double *vol;        // m / rho
  double **bcorr;     // kernel-gradient correction B = A^-1 (6, symmetric), local and ghost
  int commflag;
  int smooth_wanted;    // 1: accumulate the smoothed stress (fix cdsph/fracture smooth yes)

  struct RockPair {    // 48 bytes: |d|^2 is recomputed where it is needed (pass 2, rarely)
    int i, j;
    double d[3], w, F;
  };
  RockPair *pairs;
  int npairs, maxpairs;

  void allocate();
  void grow(int);
  void artificial_stress(const double *c, double ir2, double *r) const;
  static bool invert3(const double a[3][3], double b[3][3], double dmin);
};

}    // namespace LAMMPS_NS

#endif
#endif
