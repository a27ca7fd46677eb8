/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: contact of discontinuous particles (paper Eqs. 9-13)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/dp-contact,PairSPHDPContact);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_DP_CONTACT_H
#define LMP_PAIR_SPH_DP_CONTACT_H

#include "cdsph_interface.h"
#include "cdsph_util.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairSPHDPContact : public Pair, public CDSPH::PhysicsStyle {
 public:
  PairSPHDPContact(class LAMMPS *);
  ~PairSPHDPContact() override;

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
  double memory_usage() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void init_list(int, class NeighList *) override;

  // the contact list (the pairs of LAMMPS' list within d0 + skin of a type pair with k_n > 0,
  // in the same order), rebuilt by the history fix after each neighbour build; compute() and
  // the history walk it
  void trim_list();

  // the per-atom virial of the contacts (6: xx yy zz xy xz yz, half of r_ij f_ij per contact
  // and particle, N m per m of depth in 2D) of the last force call, for compute cdsph/atom's DP
  // stress: kept from the next force call on once wanted; contact_virial() sums the ghosts'
  // parts onto their owners (once per force call) and is null before the first force call
  void want_contact_virial() { virial_wanted = 1; }
  double **contact_virial();
  bigint contact_virial_step() const { return cvir_step; }

  // CDSPH::PhysicsStyle: no sound speed of its own; the contact spring's time step
  double sound_speed(int, int) const override { return 0.0; }
  CDSPH::TimestepLimit timestep_limit() const override { return dt_limit; }

 protected:
  int walls;    // 1: fixed boundary particles (phase BOUNDARY) are contact partners
  int trim;     // 1: walk the contact list (neighbors contact), 0: LAMMPS' list (all)
  // 'start unloaded': a contact starts without normal force, U_n = d_1 - d with d_1 =
  // min(d0, d at the first touch) kept as the 4th history value; 0: U_n = d0 - d (Eq. 10)
  int start_unloaded;
  // per type pair: normal and shear stiffness, friction, contact distance (R_i + R_j)/2,
  // fraction of critical normal damping
  double **kn, **ks, **mu, **d0, **zeta;
  int phase_index;
  int setup_checked = 0;    // setup()'s checks done
  int size_history;
  class FixDummy *fix_dummy;
  class FixNeighHistory *fix_history;
  class NeighList *master;    // the list LAMMPS builds for this style (hybrid: the master's pairs)
  class NeighList *contacts;    // its contact candidates: 'list' points here
  double ncontact;              // contacts touching on this rank at the last compute
  int virial_wanted;            // 1: accumulate cvir in compute()
  int cvir_max;                 // rows allocated in cvir
  int cvir_summed;              // 1: the ghosts' parts are on their owners
  bigint cvir_step;             // the step of the force call cvir holds (-1: none)
  double **cvir;                // per-atom contact virial, local and ghost

  void allocate();
  static void tally_virial(double **cv, int i, int j, bool both, const double *d, const double *fc);
  // pairs that can touch: anything with a DP, and rock on boundary particles with 'walls yes'
  // (in the header so that the pair loop inlines it: it was a call through the PLT per neighbour);
  // never water (cdsph_phase.h)
  void transfer_history(double *, double *, int, int) override;
  void set_start(int unloaded);
  double **clear_contact_virial();
  bool eligible(int pi, int pj) const { return CDSPH::contact_partners(pi, pj, walls != 0); }
  CDSPH::TimestepLimit dt_limit;
};

}    // namespace LAMMPS_NS

#endif
#endif
