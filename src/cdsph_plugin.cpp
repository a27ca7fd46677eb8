/* ----------------------------------------------------------------------
   CDSPH for LAMMPS as a plugin: for a LAMMPS 4Feb2025 built with the PLUGIN and SPH packages
   and shared libraries, without this package compiled in.

     plugin load /path/to/cdsphplugin.so

   Every style of the package is registered here; a new style must be added below too.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "version.h"

#include "cdsph_bands.h"
#include "cdsph_timestep.h"
#include "compute_cdsph_atom.h"
#include "compute_sph_probe.h"
#include "fix_cdsph_eps.h"
#include "fix_cdsph_fracture.h"
#include "fix_cdsph_integrate.h"
#include "fix_cdsph_load.h"
#include "fix_cdsph_relax.h"
#include "fix_neigh_history_cdsph.h"
#include "pair_sph_dp_contact.h"
#include "pair_sph_fluid_lj.h"
#include "pair_sph_rock_damage.h"

using namespace LAMMPS_NS;

static Pair *fluid_lj_creator(LAMMPS *lmp)
{
  return new PairSPHFluidLJ(lmp);
}

static Pair *rock_damage_creator(LAMMPS *lmp)
{
  return new PairSPHRockDamage(lmp);
}

static Pair *dp_contact_creator(LAMMPS *lmp)
{
  return new PairSPHDPContact(lmp);
}

static Fix *integrate_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCDSPHIntegrate(lmp, argc, argv);
}

static Fix *fracture_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCDSPHFracture(lmp, argc, argv);
}

static Fix *eps_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCDSPHEPS(lmp, argc, argv);
}

static Fix *neigh_history_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixNeighHistoryCDSPH(lmp, argc, argv);
}

static Fix *load_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCDSPHLoad(lmp, argc, argv);
}

static Fix *relax_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCDSPHRelax(lmp, argc, argv);
}

static Command *timestep_creator(LAMMPS *lmp)
{
  return new CDSPHTimestep(lmp);
}

static Command *bands_creator(LAMMPS *lmp)
{
  return new CDSPHBands(lmp);
}

static Compute *probe_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeSPHProbe(lmp, argc, argv);
}

static Compute *cdsph_atom_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCDSPHAtom(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "CDSPH for LAMMPS developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/fluid-lj";
  plugin.info = "CDSPH weakly compressible SPH water (delta-SPH, Adami walls)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &fluid_lj_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/rock-damage";
  plugin.info = "CDSPH SPH rock (elastic core: Jaumann stress, artificial stress)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &rock_damage_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "sph/dp-contact";
  plugin.info = "CDSPH contact of discontinuous particles (Coulomb friction, shear history)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dp_contact_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "cdsph/integrate";
  plugin.info = "CDSPH phase-aware velocity-Verlet integrator";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &integrate_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/fracture";
  plugin.info = "CDSPH fracture switch (Mohr-Coulomb with tension cut-off, Weibull)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fracture_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/load";
  plugin.info = "CDSPH boundary loading (prescribed velocity, servo to a target stress)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &load_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/eps";
  plugin.info = "CDSPH explicit particle search (DPs, material, water or deletion along contours)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &eps_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/relax";
  plugin.info = "CDSPH particle relaxation (shifting) at the start of a run";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &relax_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "NEIGH_HISTORY/CDSPH";
  plugin.info = "CDSPH internal: fix neigh/history on the contact list of sph/dp-contact";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &neigh_history_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "sph/probe";
  plugin.info = "CDSPH kernel-weighted pressure/density probe";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &probe_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/atom";
  plugin.info = "CDSPH per-atom pressure, stress invariants and damage from the pair styles";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &cdsph_atom_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "command";
  plugin.name = "cdsph/timestep";
  plugin.info =
      "CDSPH time step: the smallest limit of the CDSPH pair styles, times a safety factor";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &timestep_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "cdsph/bands";
  plugin.info = "CDSPH multi-resolution particles: fine windows around regions, graded shells";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &bands_creator;
  (*register_plugin)(&plugin, lmp);
}
