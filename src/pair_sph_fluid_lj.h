/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: weakly compressible SPH water (paper Eqs. 2-3)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/fluid-lj,PairSPHFluidLJ);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_FLUID_LJ_H
#define LMP_PAIR_SPH_FLUID_LJ_H

#include "cdsph_interface.h"
#include "pair.h"

#include <vector>

namespace LAMMPS_NS {

class PairSPHFluidLJ : public Pair, public CDSPH::PhysicsStyle {
 public:
  PairSPHFluidLJ(class LAMMPS *);
  ~PairSPHFluidLJ() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;    // set-up checks of the lengths against the spacing (first run)
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract(const char *, int &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // XSPH velocity correction of local atoms from the last force call (nullptr when off)
  double **xsph_correction() const { return xsph_eps > 0.0 ? xsph : nullptr; }

  // CDSPH::PhysicsStyle: c0 for water of a type with coefficients; the Courant limit
  double sound_speed(int phase, int type) const override;
  CDSPH::TimestepLimit timestep_limit() const override { return dt_limit; }
  // Tait constants of a water type (false: the type has none), for fix cdsph/eps water
  bool water_type(int type, double &rho0, double &B) const;
  double max_smoothing_length() const;

 protected:
  int kernel;          // CDSPH::CUBIC or CDSPH::WENDLAND
  double delta;        // delta-SPH coefficient (0 = off)
  int hydro_flag;      // subtract the hydrostatic density difference in the delta term
  double *gptr;        // gravity acceleration vector in use (nullptr: none)
  int gravity_mode;    // 0: from fix gravity, 1: none, 2: given in pair_style
  double gexp[3];      // gravity given in pair_style
  double xsph_eps;     // XSPH coefficient (0 = off)
  int noslip;          // walls: no-slip (1) or free-slip (0) for the laminar viscosity
  int ip_mode;         // water-IP coupling: 0 none, 1 pressure (Eqs. 16-17)
  int dp_mode;         // water-DP coupling: 0 none, 1 repulsion (Eq. 18), 2 pressure + repulsion
  double dprange;      // water-DP repulsion range as a fraction of the pair's r0 (default 1)

  // per type
  double *rho0, *c0, *B, *mu;
  int *typeset;
  // per type pair
  double **h, **alpha, **beta, **cut;
  double **chi, **r0;    // water-wall repulsion chi [(r0/r)^12 - (r0/r)^4] x / r^2 (paper Eq. 18)
  double **chi_set, **r0_set;    // as given by pair_coeff (< 0: default, resolved in init_one)
  // per type pair, derived in init_one for the hot loop
  double **ihsq, **wfac, **gfac, **eta2, **avc, **avb, **musum, **dfac, **r0sq;

  int phase_index;          // index of i_phase in atom->ivector
  int setup_checked = 0;    // setup()'s checks done
  int rho0_index;    // index of d_rho0 in atom->dvector (-1: none; solids then use the type's rho0)
  // The per-particle state of the pair loop is kept for the members only: the particles of a
  // water pair of the neighbour list (the water and the solids beside it) on any rank, found at
  // each neighbour build (build_members); slot[i] is atom i's index in the compact arrays below
  // (-1: not a member), members[k] the atom of slot k
  int nmax;     // atoms the atom-indexed arrays (slot, xsph) hold
  int *slot;    // local and ghost atoms: their slot, or -1
  std::vector<int> members;
  int nw, nwmax;          // members now, and the slots the compact arrays hold
  bigint member_build;    // neighbor->ncalls (reset every run) when the members were found
  double *pres;           // pressure of the members
  // what the pair loop reads of atom j inside the cutoff, packed into one 80-byte record
  struct PairAtom {
    double m;        // mass in the pair terms (walls: rho_w V0, fixed volume V0 = m/rho0)
    double v[3];     // velocity estimate vest
    double irho;     // 1 / rho
    double prho2;    // P / rho^2
    double rho;      // density in the pair terms (walls: extrapolated)
    double hrho;     // -rho0 d rho / d P = -rho0 rho / (7 (B + P)) (Tait), for the hydrostatic part
    int type, role;    // role: WATER_R, SOLID_R (pressure-coupled), REPEL_R (Eq. 18 only), SKIP_R
  };
  PairAtom *pk;    // members
  struct PairAcc {
    double f[3], drho;
  };
  PairAcc *acc;     // force and drho/dt accumulated by the loop, added to atom->f, drho after
  double **xsph;    // XSPH correction sum_b m_b / rho_ab (v_b - v_a) W_ab (by atom, xsph > 0)
  double **wsum;    // wall sums: W, P W, rho (g . r_wf) W, v W (x3) (members)
  double **wvel;    // wall velocity for the laminar viscosity (no-slip: -Shepard fluid velocity)
                    // (members)
  double **wcheck = nullptr;    // setup()'s wall check: S, G (3), D (3), S_w
  int commflag;                 // which arrays the pack/unpack comm functions move
  int uniform_type;    // >0: every set type pair has the constants of (t,t); 0: not; -1: unknown
  std::vector<int> wpairs;    // (wall, fluid) atom pairs of the list (build_members)

  CDSPH::TimestepLimit dt_limit;

  // the pair loop and its two kinds of pair (pair_sph_fluid_lj.cpp)
  struct WaterI;
  struct TypeRow;
  struct UniformConst;
  struct Loop;
  template <int KERNEL, int DELTA, int UNI, int DIM> void eval();
  template <int DIM>
  void repel_pair(const Loop &, WaterI &, int i, int j, int sj, const double *d, double rsq);
  template <int KERNEL, int DELTA, int UNI, int DIM>
  void sph_pair(const Loop &, WaterI &, int i, int j, int sj, const double *d, double rsq,
                const UniformConst &, const TypeRow &);
  template <int DIM>
  bool wall_terms(const Loop &, const WaterI &, int sj, double rsq, double *lv, double &frw);
  void find_uniform();
  void wall_check();
  int role_of(int phase) const;
  template <int KERNEL> void wall_state(const double *);
  void grow(int);
  void grow_members(int);
  void build_members();
  void allocate();
  void set_type_property(int, double, double, double);
};

}    // namespace LAMMPS_NS

#endif
#endif
