/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: boundary loading (platens, servo-controlled boundaries)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(cdsph/load,FixCDSPHLoad);
// clang-format on
#else

#ifndef LMP_FIX_CDSPH_LOAD_H
#define LMP_FIX_CDSPH_LOAD_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCDSPHLoad : public Fix {
 public:
  FixCDSPHLoad(class LAMMPS *, int, char **);
  ~FixCDSPHLoad() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  int mode;         // 0 velocity, 1 servo, 2 absorb
  double vel[3];    // prescribed velocity (velocity mode)
  int dir;          // servo / reported normal direction (0, 1, 2)
  double sign;      // outward normal of the loaded face along dir (+1 or -1)
  double target, gain, vmax, tol;
  int hold, held, stopped;
  double area;
  int slide;        // 1: the face slides freely along the tangential directions
  double stress;    // normal reaction stress on the group, compression positive (Pa)
  // servo 'measure G': the servo follows the mean normal stress along dir (compression positive)
  // of the intact rock particles of group G instead of the face's reaction
  char *mgroup_name;
  int mgroup, mgroupbit, phase_index;
  double measured;    // the stress the servo follows (the reaction without 'measure')
  class PairSPHRockDamage *rock;
  double measure_stress();
  double disp;       // travel of the group along dir since the fix was defined (m)
  double vnow;       // current velocity along dir
  double ramp;       // velocity mode: duration of the smooth start (s), 0 = none
  double elapsed;    // time since the fix was defined (s)
  double work;       // work done on the particles by the face (J)
  // the velocity set at the last step and at the one before: a run's set-up force call repeats
  // the last step's, which saw the one before (velocity and servo modes; kept in restarts)
  double vlast[3], vprev[3];
  int nset;    // velocities recorded (the first set-up's, then each step's), capped at 2
  // absorb mode: impedances (Pa s/m) normal and tangential, whether the held forces are captured,
  // the per-atom store of those forces (fix STORE/ATOM, with restart) and the group's count
  double zn, zt;
  int captured;
  char *id_store;
  class FixStoreAtom *fstore;
  bigint ngroup;
  void absorb();
  int parse_choice(int, int, char **);
};

}    // namespace LAMMPS_NS

#endif
#endif
