/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: command cdsph/timestep, the one time-step rule

   cdsph/timestep [safety S] [courant C]

   Sets the time step (as the timestep command) to S times the smallest stable step that the
   CDSPH pair styles in use report (CDSPH::PhysicsStyle::timestep_limit, cdsph_materials.h):
     sph/rock-damage  min(0.25 h, 0.3 dp) / c_p
     sph/fluid-lj     0.15 h / c0
     sph/dp-contact   0.2 sqrt(m_eff / k_n) of the particles present
   With 'courant C' the SPH styles take C h / c instead of their own limit (a Courant-number
   sweep, or a deck that keeps a smaller step than the limit), the contact keeps its limit.
   S defaults to 1 (the limits are the measured stability boundaries with their margin), C to
   none. Like write_data it initialises LAMMPS first, so that the styles know their coefficients
   and particles: give it after the pair coefficients, the atoms and their per-atom state, and
   again after anything that changes them (a new pair_coeff, deleted or added particles).
   The step is in the thermo keyword dt: 'variable n equal round(v_t_end/dt)'.
------------------------------------------------------------------------- */

#include "cdsph_timestep.h"

#include "cdsph_interface.h"
#include "cdsph_util.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace CDSPH;

void CDSPHTimestep::command(int narg, char **arg)
{
  require_si(FLERR, error, update->unit_style, "cdsph/timestep");
  double safety = 1.0, courant = 0.0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "safety") == 0 || strcmp(arg[iarg], "courant") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, std::string("cdsph/timestep ") + arg[iarg], error);
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(v > 0.0) || !(v <= 10.0))
        error->all(FLERR, "cdsph/timestep {}: expected a number in (0, 10], got {}", arg[iarg],
                   arg[iarg + 1]);
      (strcmp(arg[iarg], "safety") == 0 ? safety : courant) = v;
      iarg += 2;
    } else
      error->all(FLERR, "cdsph/timestep: unknown keyword '{}', expected safety or courant",
                 arg[iarg]);
  }
  if (!force->pair || physics_styles(force).empty())
    error->all(FLERR,
               "cdsph/timestep: no CDSPH pair style (sph/rock-damage, sph/fluid-lj, "
               "sph/dp-contact) is defined: give the pair style and its coefficients first");

  lmp->init();    // the styles compute their limits from their coefficients and particles
  double dt = 0.0;
  std::string parts;
  for (auto s : physics_styles(force)) {
    const TimestepLimit lim = s->timestep_limit();
    if (!(lim.dt > 0.0)) continue;
    const bool scaled = courant > 0.0 && lim.courant_time > 0.0;
    const double one = scaled ? courant * lim.courant_time : lim.dt;
    parts += fmt::format(
        "\n    {}{}", lim.what,
        scaled ? fmt::format(" -> courant {} x {:.6g} s = {:.6g} s", courant, lim.courant_time, one)
               : "");
    if (dt == 0.0 || one < dt) dt = one;
  }
  if (!(dt > 0.0))
    error->all(FLERR,
               "cdsph/timestep: no CDSPH pair style reports a time step limit: are its "
               "coefficients and particles defined?");
  dt *= safety;
  if (comm->me == 0)
    utils::logmesg(lmp, "cdsph/timestep: dt = {:.6g} s = safety {} x the smallest of:{}\n", dt,
                   safety, parts);
  // 15 digits, as the timestep command gets a deck variable: the dt in the log is the dt used
  input->one(fmt::format("timestep {:.15g}", dt));
}
