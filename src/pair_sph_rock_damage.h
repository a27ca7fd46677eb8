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

#include "atom.h"
#include "cdsph_damage.h"
#include "cdsph_interface.h"
#include "cdsph_materials.h"
#include "cdsph_step_back.h"
#include "pair.h"

#include <vector>

namespace LAMMPS_NS {

class PairSPHRockDamage : public Pair, public CDSPH::PhysicsStyle {
 public:
  PairSPHRockDamage(class LAMMPS *);
  ~PairSPHRockDamage() override;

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

  // CDSPH::PhysicsStyle: c_p for IPs and DPs of a type with coefficients; the Courant limit
  double sound_speed(int phase, int type) const override;
  CDSPH::TimestepLimit timestep_limit() const override { return dt_limit; }

  // for fix cdsph/fracture and fix cdsph/eps
  double bulk_modulus(int type) const { return K[type]; }
  double reference_density(int type) const { return rho0[type]; }
  double youngs_modulus(int type) const { return E[type]; }
  double shear_modulus(int type) const { return G[type]; }
  double residual_friction(int type) const { return nres[type]; }
  // fix cdsph/fracture mode softening: the per-atom damage D (d_dmg) degrades the stress of the
  // momentum equation (CDSPH::damaged_stress), keeping friction N of the type
  int damage_index() const { return dmg_index; }
  void set_residual_friction(int type, double N) { nres[type] = N; }
  // 'residual incremental': the per-atom d2_dres (Delta, 6 columns, and the dissipation) of the
  // broken part's own state (cdsph_damage.h); -1: the residual is r(c)
  void set_residual_state(int index) { dres_index = index; }
  void set_damage_model(CDSPH::DamageModel *m) { damage_model = m; }
  CDSPH::DamageModel *get_damage_model() const { return damage_model; }
  void request_smoothed_stress() { smooth_wanted = 1; }
  double **smoothed_stress() const { return ssm; }    // 6 components + Shepard weight, local
  double max_smoothing_length() const;

  // for compute cdsph/atom, valid after init_style: whether a type has coefficients, and the
  // stress of particle i of such a type as the momentum equation takes it (Pa; xx yy zz xy xz yz,
  // tension positive): -P I + S with P = K (rho/rho0 - 1) of its type, degraded by its damage
  // d_dmg where that has begun (CDSPH::damaged_stress), as pack_records degrades it
  bool has_coefficients(int type) const
  {
    return allocated && type >= 1 && type <= atom->ntypes && setflag[type][type];
  }
  void particle_stress(int i, double *sigma) const
  {
    const int t = atom->type[i];
    const double p = CDSPH::rock_pressure(K[t], atom->rho[i], rho0[t]);
    const double *s = atom->darray[s_index][i];
    for (int k = 0; k < 6; k++) sigma[k] = k < 3 ? s[k] - p : s[k];
    const double D = dmg_index >= 0 ? atom->dvector[dmg_index][i] : 0.0;
    if (D > 0.0) {
      double c[6];
      for (int k = 0; k < 6; k++) c[k] = sigma[k];
      if (dres_index >= 0)
        CDSPH::damaged_stress_state(c, atom->darray[dres_index][i], D, nres[t], sigma);
      else
        CDSPH::damaged_stress(c, D, nres[t], sigma);
    }
  }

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

  int phase_index, s_index, ds_index, dmg_index;
  int dres_index = -1;                 // set_residual_state()
  int setup_checked = 0;               // setup()'s checks done
  std::vector<double> nres;            // per type: friction N of broken particles (damaged_stress)
  CDSPH::DamageModel *damage_model;    // fix cdsph/fracture mode softening, or nullptr
  double visc_dissipated;    // energy dissipated by the artificial viscosity on this rank (J)
  double artstress_work;     // work of the artificial stress on the particles of this rank (J)
  int nmax;
  int nacc, nrec;    // columns of acc and pk: 22 and 23 in 3D, 14 and 13 in 2D
  static constexpr double CORR_MIN_DET = 0.05;    // det(A) below which a particle is not corrected
  double **acc;       // pass-1 sums (reverse-communicated), layout CDSPH::AccSlots<dim>: L raw,
                      // A, smoothed Cauchy stress and its Shepard weight
  double **cauchy;    // Cauchy stress -P I + S (6: xx yy zz xy xz yz), local and ghost
  // pass-2 record per local and ghost rock particle (layout: CDSPH::RockRecord, the first
  // RockRecord::size(dim) slots), its correction B written by stress_rates and COMM_B
  double **pk;
  struct TypePair {
    double h, b1, b2, cbar, iwdp;
  };
  std::vector<TypePair> tpair;
  double **ssm;    // kernel-smoothed Cauchy stress (6) and the Shepard weight (7th), local;
                   // allocated only when fix cdsph/fracture asks for it (smooth yes)
  double *vol;     // m / rho
  int commflag;
  // fix cdsph/integrate rock leapfrog: this style advances rho and S of the fix's group a whole
  // step in its force call (stress_rates), from the half-step velocity atom->v
  int leapfrog, leapfrog_groupbit;
  // a set-up force call under the leapfrog (a new run, a restart): pass 1 of the uninterrupted
  // step saw rho and S before the step's update, so they are taken back by the last step for it
  // (from d_drho_last and d2_dS) and restored exactly in stress_rates
  class FixCDSPHIntegrate *leapfrog_fix;
  int drho_last_index;
  CDSPH::StepBack step_back;
  void leapfrog_step_back();
  int smooth_wanted;    // 1: accumulate the smoothed stress (fix cdsph/fracture smooth yes)

  // 24 bytes: the distance vector d = x_i - x_j is recomputed from the positions where it is
  // needed (the same subtraction as in collect_pairs, so the same bits), |d|^2 from d
  struct RockPair {
    int i, j;
    double w, F;
  };
  RockPair *pairs;
  int npairs, maxpairs;

  CDSPH::TimestepLimit dt_limit;

  void allocate();
  void grow(int);
  template <int KER> void collect_pairs();
  void cauchy_and_volume();
  template <int ND> void accumulate();
  void stress_rates();
  void pack_records();
  void tally_strain_energy(int, double, const double *);
  void type_pair_table();
  template <int ND, bool CORR> void momentum();
};

}    // namespace LAMMPS_NS

#endif
#endif
