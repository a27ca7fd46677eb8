/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: compute sph/probe

   compute ID group sph/probe x y z h rho0 c0 [kernel cubic|wendland]

   Shepard interpolation over the particles of the group within 2h of the point (x,y,z):
     p(x) = sum_b P_b W(x - x_b) m_b/rho_b / sum_b W(x - x_b) m_b/rho_b,
   with P_b from the Tait EOS with the given rho0 and c0 (the same EOS as sph/fluid-lj and the
   stock sph/taitwater), so that one probe measures runs of either style alike.
   Scalar: pressure (Pa). Vector: pressure, density, sum of W m/rho (1 inside the bulk),
   number of particles within the support.
------------------------------------------------------------------------- */

#include "compute_sph_probe.h"

#include "atom.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CDSPH;

ComputeSPHProbe::ComputeSPHProbe(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg < 9) utils::missing_cmd_args(FLERR, "compute sph/probe (x y z h rho0 c0)", error);
  if (!atom->rho_flag)
    error->all(FLERR, "Compute sph/probe requires atom_style sph (per-atom rho)");
  for (int k = 0; k < 3; k++) xp[k] = utils::numeric(FLERR, arg[3 + k], false, lmp);
  h = utils::numeric(FLERR, arg[6], false, lmp);
  rho0 = utils::numeric(FLERR, arg[7], false, lmp);
  c0 = utils::numeric(FLERR, arg[8], false, lmp);
  if (h <= 0.0) error->all(FLERR, "Compute sph/probe: h must be > 0 (m), got {}", arg[6]);
  if (rho0 <= 0.0)
    error->all(FLERR, "Compute sph/probe: rho0 must be > 0 (kg/m^3), got {}", arg[7]);
  if (c0 <= 0.0) error->all(FLERR, "Compute sph/probe: c0 must be > 0 (m/s), got {}", arg[8]);
  B = c0 * c0 * rho0 / 7.0;
  kernel = CUBIC;
  int iarg = 9;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute sph/probe kernel", error);
      kernel = kernel_from_name(arg[iarg + 1]);
      if (kernel < 0)
        error->all(FLERR, "Compute sph/probe: unknown kernel '{}', expected 'cubic' or 'wendland'",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Compute sph/probe: unknown keyword '{}', expected kernel", arg[iarg]);
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  extscalar = 0;
  extvector = 0;
  vector = new double[4];
}

ComputeSPHProbe::~ComputeSPHProbe()
{
  delete[] vector;
}

/* ----------------------------------------------------------------------
   a probe that can see no particle reads 0: say so once, at the start of a run
------------------------------------------------------------------------- */

void ComputeSPHProbe::init()
{
  require_si(FLERR, error, update->unit_style, "Compute sph/probe");
  const bigint n = group->count(igroup);    // collective: every rank
  if (comm->me != 0) return;
  const int dim = domain->dimension;
  bool outside = false;
  for (int k = 0; k < dim; k++)
    if (xp[k] < domain->boxlo[k] || xp[k] > domain->boxhi[k]) outside = true;
  if (outside)
    error->warning(FLERR,
                   "Compute sph/probe {}: the point ({}, {}, {}) is outside the box: it will read "
                   "0 Pa",
                   id, xp[0], xp[1], xp[2]);
  if (n == 0)
    error->warning(FLERR, "Compute sph/probe {}: group {} is empty: it will read 0 Pa", id,
                   group->names[igroup]);
}

void ComputeSPHProbe::compute_vector()
{
  invoked_vector = update->ntimestep;
  double **x = atom->x;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const double cutsq = SUPPORT * SUPPORT * h * h;

  // local atoms only: each particle is counted once over all ranks
  double local[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double dx[3];
    for (int k = 0; k < 3; k++) dx[k] = x[i][k] - xp[k];
    if (dim == 2) dx[2] = 0.0;
    domain->minimum_image(dx[0], dx[1], dx[2]);
    const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
    if (rsq >= cutsq || !(rho[i] > 0.0)) continue;    // rho 0 (a hole, a ghost of nothing)
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double wv = kernel_w(kernel, dim, sqrt(rsq), h) * m / rho[i];
    local[0] += wv * tait_pressure(rho[i], rho0, B);
    local[1] += wv * rho[i];
    local[2] += wv;
    local[3] += 1.0;
  }
  double all[4];
  MPI_Allreduce(local, all, 4, MPI_DOUBLE, MPI_SUM, world);
  if (all[2] > 0.0) {
    vector[0] = all[0] / all[2];
    vector[1] = all[1] / all[2];
  } else {
    vector[0] = vector[1] = 0.0;
  }
  vector[2] = all[2];
  vector[3] = all[3];
}

double ComputeSPHProbe::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = vector[0];
  return scalar;
}
