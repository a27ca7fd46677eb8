/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: set-up checks of lengths against the particles they act on. A smoothing
   length, a contact distance or a repulsion range given far from the particle spacing does not
   stop LAMMPS; it ends steps later in "Lost atoms" or a time-step message that names neither the
   cause nor the keyword (issue 18). The pair styles compare them with the spacing the particles'
   own mass and density give, (m / rho)^(1/dim), at the start of the first run.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_CHECKS_H
#define LMP_CDSPH_CHECKS_H

#include "atom.h"
#include "domain.h"
#include "utils.h"

#include <cmath>
#include <mpi.h>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace CDSPH {

  // spacing of a type from its particles' volume m / rho: s = (m/rho)^(1/dim) and s2 = sqrt(m/rho),
  // the spacing a 2D mass (rho dx^2) stands for, used to name that mistake in 3D
  struct Spacing {
    double s = 0.0, s2 = 0.0;
  };

  // per type (index 1..ntypes), from the mean m / rho of the particles of that type on all ranks
  // whose phase bit is in `phases` (bit 1 << i_phase) and whose density is > 0; zero where a type
  // has none. Collective.
  inline std::vector<Spacing> type_spacing(Atom *atom, int dim, MPI_Comm world, int phase_index,
                                           unsigned phases)
  {
    const int nt = atom->ntypes;
    std::vector<double> mine(2 * (nt + 1), 0.0), all(2 * (nt + 1), 0.0);
    const double *rho = atom->rho;
    const int *phase = phase_index >= 0 ? atom->ivector[phase_index] : nullptr;
    if (rho)
      for (int i = 0; i < atom->nlocal; i++) {
        if (phase && (phase[i] < 0 || phase[i] > 31 || !((phases >> phase[i]) & 1u))) continue;
        if (!(rho[i] > 0.0)) continue;
        const int t = atom->type[i];
        const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
        mine[2 * t] += m / rho[i];
        mine[2 * t + 1] += 1.0;
      }
    MPI_Allreduce(mine.data(), all.data(), 2 * (nt + 1), MPI_DOUBLE, MPI_SUM, world);
    std::vector<Spacing> out(nt + 1);
    for (int t = 1; t <= nt; t++)
      if (all[2 * t + 1] > 0.0 && all[2 * t] > 0.0) {
        const double v = all[2 * t] / all[2 * t + 1];
        out[t].s = std::pow(v, 1.0 / dim);
        out[t].s2 = std::sqrt(v);
      }
    return out;
  }

  // the mean of two types' spacings (a contact distance between particles of both)
  inline Spacing mean_spacing(const Spacing &a, const Spacing &b)
  {
    if (a.s <= 0.0) return b;
    if (b.s <= 0.0) return a;
    return {0.5 * (a.s + b.s), 0.5 * (a.s2 + b.s2)};
  }

  // empty when len / s lies in [lo, hi] (or nothing to compare with); otherwise the mismatch,
  // and in 3D the hint when 2D masses would explain it
  inline std::string spacing_mismatch(const std::string &what, double len, const Spacing &sp,
                                      int dim, double lo, double hi, const std::string &expected)
  {
    if (!(sp.s > 0.0) || !(len > 0.0)) return "";
    const double r = len / sp.s;
    if (r >= lo && r <= hi) return "";
    std::string msg =
        fmt::format("{} = {} m is {:.3g} particle spacings (m/rho)^(1/{}) = {:.4g} m: expected {}",
                    what, len, r, dim, sp.s, expected);
    const double r2 = len / sp.s2;
    if (dim == 3 && r2 >= lo && r2 <= hi)
      msg += fmt::format("; with 2D masses (m = rho dx^2) it would be {:.3g} spacings: in 3D the "
                         "mass is rho dx^3",
                         r2);
    return msg;
  }

  // empty when a kernel support fits the box along every dimension of the run, else which it
  // overflows (a support beyond the box reaches its own periodic images or ends in lost atoms)
  inline std::string support_vs_box(Domain *domain, double support)
  {
    static const char axis[] = "xyz";
    for (int k = 0; k < domain->dimension; k++)
      if (support > domain->prd[k])
        return fmt::format("the kernel support 2h = {} m exceeds the box's extent {} m along {}",
                           support, domain->prd[k], axis[k]);
    return "";
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
