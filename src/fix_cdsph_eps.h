/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: explicit particle search (EPS, paper Sec. 2.4)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(cdsph/eps,FixCDSPHEPS);
// clang-format on
#else

#ifndef LMP_FIX_CDSPH_EPS_H
#define LMP_FIX_CDSPH_EPS_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCDSPHEPS : public Fix {
 public:
  FixCDSPHEPS(class LAMMPS *, int, char **);
  ~FixCDSPHEPS() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // one contour: kind and its numbers (see the .cpp header)
  struct Contour {
    int kind;
    std::string name;
    std::vector<double> p;
  };
  // is the point (x, y) covered by contour c with search radius rs
  static bool covers(const Contour &c, double x, double y, double rs);

 private:
  int action;         // DP_A, TYPE_A, WATER_A, DELETE_A
  int newtype;        // type, water
  double pressure;    // water
  double newrho0;     // type: d_rho0 and rho (< 0: keep)
  double radius;      // search radius R_s (< 0: h of the pair style, at init)
  int when;           // SETUP_W, TIME_W
  double t_act;       // TIME_W: physical time to act at
  int done;           // acted already (kept in restart files)
  int iregion_flag;
  std::string idregion;
  class Region *region;
  std::vector<Contour> contours;
  std::vector<double> counts;    // total, then per contour (last action)
  int phase_index, crack_index, rho0_index, s_index, ds_index;
  double water_rho;    // density of new water particles

  void act();
  double now() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
