/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: the step back of a run's set-up force call, shared by fix cdsph/integrate
   (the half step of rho and S) and pair sph/rock-damage (the leapfrog's whole step)
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_STEP_BACK_H
#define LMP_CDSPH_STEP_BACK_H

#include <cstddef>
#include <vector>

namespace LAMMPS_NS {
namespace CDSPH {

  // Run boundaries (fix cdsph/integrate, pair sph/rock-damage under the leapfrog): a new run's
  // set-up force call must see the state the uninterrupted step's force call saw, so rho (and S)
  // of chosen particles are taken back by dt times their last rates and restored exactly after it
  class StepBack {
   public:
    void begin(int nlocal)
    {
      kept.assign((size_t) 7 * nlocal, 0.0);
      what.assign(nlocal, 0);
      active = false;
    }
    // particle i: rho -= dt rho_rate and, with S, S -= dt S_rate (6 components)
    void take(int i, double dt, double &rho, double rho_rate, double *S = nullptr,
              const double *S_rate = nullptr)
    {
      double *k = &kept[(size_t) 7 * i];
      k[0] = rho;
      rho -= dt * rho_rate;
      what[i] = 1;
      if (S) {
        for (int c = 0; c < 6; c++) {
          k[1 + c] = S[c];
          S[c] -= dt * S_rate[c];
        }
        what[i] = 2;
      }
      active = true;
    }
    // the kept values, bit for bit; the buffers (57 bytes per particle) are given back: a step
    // back is needed once per run
    void restore(double *rho, double **S)
    {
      if (active)
        for (size_t i = 0; i < what.size(); i++) {
          if (!what[i]) continue;
          const double *k = &kept[7 * i];
          rho[i] = k[0];
          if (what[i] == 2)
            for (int c = 0; c < 6; c++) S[i][c] = k[1 + c];
        }
      active = false;
      std::vector<double>().swap(kept);
      std::vector<signed char>().swap(what);
    }
    bool active = false;

   private:
    std::vector<double> kept;
    std::vector<signed char> what;    // 0: untouched, 1: rho, 2: rho and S
  };

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
