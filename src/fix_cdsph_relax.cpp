/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix cdsph/relax

   fix ID group cdsph/relax N C [cap f]

   N iterations of particle shifting (Xu et al. 2009, Lind et al. 2012) done once, at the start
   of the next run (its set-up, before the first force call; a 'run 0' does only this): each
   iteration moves every particle i of the group by

       dx_i = -C h_i^2 sum_j V_j grad W_ij(h_ij),   V_j = m_j / rho_j,

   limited to f V_i^(1/d) (cap, default 0.05 of the particle's spacing). The sum runs over all
   particles (those outside the group are neighbours and do not move); the kernel and h_ij are
   those of the CDSPH pair style that models particle i (sph/fluid-lj for water, sph/rock-damage
   for rock and DPs; for other phases the first of them with a smoothing length for the type
   pair), mixed pairs with the mean h of 'pair_modify mix arithmetic'. At a lattice of one
   spacing the sum is zero; where two spacings meet it is not, and the pressure or stress sums
   of the pair styles are not zero-order consistent there (docs/fix_cdsph_relax.md).

   Ghost positions are refreshed every iteration (forward communication); once a particle has
   moved half the neighbour skin since the last neighbour build, the atoms are re-sorted to
   processors and the lists rebuilt (as the set-up of a run does). Only positions change:
   densities, masses, stresses and velocities are left as they are.

   Global vector of 5: the largest h_i |sum_j V_j grad W_ij| over the group before and after the
   relaxation, the iterations done, the neighbour rebuilds, the largest shift of one iteration
   in spacings.
------------------------------------------------------------------------- */

#include "fix_cdsph_relax.h"

#include "atom.h"
#include "cdsph_interface.h"
#include "cdsph_kernels.h"
#include "cdsph_phase.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace CDSPH;

/* ---------------------------------------------------------------------- */

FixCDSPHRelax::FixCDSPHRelax(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), niter(0), coef(0.0), cap(0.05), done(0), phase_index(-1), list(nullptr),
    ntab(0), shift(nullptr), xhold(nullptr), nmax(0), nrebuild(0)
{
  if (narg < 5)
    error->all(FLERR,
               "Illegal fix cdsph/relax command: expected 'fix ID group cdsph/relax N C "
               "[cap f]'");
  niter = utils::inumeric(FLERR, arg[3], false, lmp);
  if (niter < 0)
    error->all(FLERR, "Fix cdsph/relax: N = {}: expected the number of iterations, N >= 0", niter);
  coef = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(coef > 0.0))
    error->all(FLERR,
               "Fix cdsph/relax: C = {}: expected a positive shifting coefficient (e.g. 0.1)",
               arg[4]);
  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "cap") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "Fix cdsph/relax: 'cap' needs a value");
      cap = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(cap > 0.0))
        error->all(FLERR,
                   "Fix cdsph/relax: cap = {}: expected the largest shift of one iteration as a "
                   "positive fraction of the particle spacing (e.g. 0.05)",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Fix cdsph/relax: unknown keyword '{}': expected 'cap'", arg[iarg]);
  }
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0;
  for (double &r : result) r = 0.0;
}

/* ---------------------------------------------------------------------- */

FixCDSPHRelax::~FixCDSPHRelax()
{
  memory->destroy(shift);
  memory->destroy(xhold);
}

/* ---------------------------------------------------------------------- */

int FixCDSPHRelax::setmask()
{
  int mask = 0;
  mask |= PRE_EXCHANGE;    // for setup_pre_exchange(): the set-up, before the first force call
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixCDSPHRelax::init()
{
  if (!atom->rho_flag)
    error->all(FLERR, "Fix cdsph/relax requires atom style sph (the density rho of V = m/rho)");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Fix cdsph/relax", 0);

  // the CDSPH pair styles with a smoothing length per type pair and their kernels
  struct Model {
    PhysicsStyle *style;
    double **h;
    int kernel;
  };
  std::vector<Model> models;
  for (auto s : physics_styles(force)) {
    auto p = dynamic_cast<Pair *>(s);
    if (!p) continue;
    int dim = 0;
    auto h = (double **) p->extract("h", dim);
    if (!h || dim != 2) continue;
    auto k = (int *) p->extract("kernel", dim);
    if (!k || dim != 0) continue;
    models.push_back({s, h, *k});
  }
  if (models.empty())
    error->all(FLERR,
               "Fix cdsph/relax requires a CDSPH pair style with a smoothing length (sph/fluid-lj "
               "or sph/rock-damage, alone or under pair hybrid): got pair style {}",
               force->pair_style ? force->pair_style : "none");

  const int n = ntab = atom->ntypes;
  const int dim = domain->dimension;
  const int size = NPHASE * (n + 1) * (n + 1);
  tab_h.assign(size, 0.0);
  tab_fac.assign(size, 0.0);
  tab_kernel.assign(size, CUBIC);
  for (int p = 0; p < NPHASE; p++)
    for (int ti = 1; ti <= n; ti++) {
      // the style that models particle i: the one that gives it a sound speed
      int own = -1;
      for (int m = 0; m < (int) models.size() && own < 0; m++)
        if (models[m].style->sound_speed(p, ti) > 0.0) own = m;
      for (int tj = 1; tj <= n; tj++) {
        int use = -1;
        if (own >= 0 && models[own].h[ti][tj] > 0.0) use = own;
        for (int m = 0; m < (int) models.size() && use < 0; m++)
          if (models[m].h[ti][tj] > 0.0) use = m;
        if (use < 0) continue;
        const double h = models[use].h[ti][tj];
        const int k = slot(p, ti, tj);
        tab_h[k] = h;
        tab_kernel[k] = models[use].kernel;
        tab_fac[k] = kernel_sigma(models[use].kernel, dim) / std::pow(h, dim + 2);
      }
    }

  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
}

/* ---------------------------------------------------------------------- */

void FixCDSPHRelax::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   the atoms to their processors, ghosts and neighbour lists for the current positions, as the
   set-up of a run (Verlet::setup) does them
------------------------------------------------------------------------- */

void FixCDSPHRelax::reneighbor()
{
  if (domain->triclinic) domain->x2lamda(atom->nlocal);
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  if (domain->triclinic) domain->lamda2x(atom->nlocal + atom->nghost);
  // build() marks the occasional lists out of date; build_one() then builds ours
  neighbor->build(1);
  neighbor->build_one(list);

  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(shift);
    memory->destroy(xhold);
    memory->create(shift, nmax, 3, "cdsph/relax:shift");
    memory->create(xhold, nmax, 3, "cdsph/relax:xhold");
  }
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++) xhold[i][d] = x[i][d];
}

/* ----------------------------------------------------------------------
   sum_j V_j grad W_ij of the group's local particles; with move, shift them by
   -C h_i^2 times it (capped). Returns the largest h_i |sum| over the group (all ranks);
   stepmax: the largest shift of this call in spacings (all ranks)
------------------------------------------------------------------------- */

double FixCDSPHRelax::sweep(int move, double &stepmax)
{
  double **x = atom->x;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int *phase = atom->ivector[phase_index];
  const int dim = domain->dimension;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  double gmax = 0.0, smax = 0.0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int ti = type[i];
    const int p = valid_phase(phase[i]) ? phase[i] : BOUNDARY;
    const int *jlist = firstneigh[i];
    double g[3] = {0.0, 0.0, 0.0};
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int k = slot(p, ti, type[j]);
      const double h = tab_h[k];
      if (h <= 0.0) continue;
      const double dx = x[i][0] - x[j][0];
      const double dy = x[i][1] - x[j][1];
      const double dz = (dim == 3) ? x[i][2] - x[j][2] : 0.0;
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= SUPPORT * SUPPORT * h * h || rsq == 0.0) continue;
      double w, dwq;
      shape_q(tab_kernel[k], std::sqrt(rsq) / h, w, dwq);
      // grad W = sigma / h^(d+2) w'(q)/q (x_i - x_j), V_j = m_j / rho_j
      const double f = (rmass ? rmass[j] : mass[type[j]]) / rho[j] * tab_fac[k] * dwq;
      g[0] += f * dx;
      g[1] += f * dy;
      g[2] += f * dz;
    }
    const double hi = tab_h[slot(p, ti, ti)];
    gmax = MAX(gmax, hi * std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
    if (!move) continue;
    const double spacing = std::pow((rmass ? rmass[i] : mass[ti]) / rho[i], 1.0 / dim);
    double s[3];
    for (int d = 0; d < 3; d++) s[d] = -coef * hi * hi * g[d];
    const double len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    const double lim = cap * spacing;
    const double scale = (len > lim) ? lim / len : 1.0;
    for (int d = 0; d < 3; d++) shift[i][d] = scale * s[d];
    smax = MAX(smax, scale * len / spacing);
  }
  if (move)
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      if (!(mask[i] & groupbit)) continue;
      for (int d = 0; d < dim; d++) x[i][d] += shift[i][d];
    }
  double all[2], mine[2] = {gmax, smax};
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MAX, world);
  stepmax = all[1];
  return all[0];
}

/* ----------------------------------------------------------------------
   the relaxation, once: before the exchange of the first run set-up after the fix is defined
   (the set-up then sends the atoms to their processors and builds the lists for the new
   positions, as for any run)
------------------------------------------------------------------------- */

void FixCDSPHRelax::setup_pre_exchange()
{
  if (done) return;
  done = 1;
  nrebuild = 0;
  reneighbor();

  // every particle of the relaxation needs a volume m/rho and a smoothing length
  {
    const int *mask = atom->mask;
    const int *type = atom->type;
    const int *phase = atom->ivector[phase_index];
    tagint bad = 0, noh = 0;
    for (int i = 0; i < atom->nlocal + atom->nghost; i++) {
      if (!(atom->rho[i] > 0.0)) bad = MAX(bad, atom->tag[i]);
      if (i < atom->nlocal && (mask[i] & groupbit)) {
        const int p = valid_phase(phase[i]) ? phase[i] : BOUNDARY;
        if (!(tab_h[slot(p, type[i], type[i])] > 0.0)) noh = MAX(noh, atom->tag[i]);
      }
    }
    tagint all[2], mine[2] = {bad, noh};
    MPI_Allreduce(mine, all, 2, MPI_LMP_TAGINT, MPI_MAX, world);
    if (all[0])
      error->all(FLERR,
                 "Fix cdsph/relax: atom {} has density rho <= 0: set sph/rho of every particle "
                 "before the run (the volume of a neighbour is m/rho)",
                 all[0]);
    if (all[1])
      error->all(FLERR,
                 "Fix cdsph/relax: atom {} of the group has no smoothing length: its type needs a "
                 "pair_coeff of sph/fluid-lj or sph/rock-damage",
                 all[1]);
  }

  const double triggersq = 0.25 * neighbor->skin * neighbor->skin;
  double stepmax = 0.0, largest = 0.0;
  result[0] = sweep(0, stepmax);
  for (int it = 0; it < niter; it++) {
    sweep(1, stepmax);
    largest = MAX(largest, stepmax);
    // a particle that moved half the skin since the last build may have new neighbours
    double **x = atom->x;
    double dmax = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      const double dx = x[i][0] - xhold[i][0];
      const double dy = x[i][1] - xhold[i][1];
      const double dz = x[i][2] - xhold[i][2];
      dmax = MAX(dmax, dx * dx + dy * dy + dz * dz);
    }
    double all;
    MPI_Allreduce(&dmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    if (all > triggersq) {
      reneighbor();
      nrebuild++;
    } else
      comm->forward_comm();
  }
  result[1] = sweep(0, stepmax);
  result[2] = niter;
  result[3] = nrebuild;
  result[4] = largest;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Fix cdsph/relax {}: {} iterations of C = {}: max h_i |sum_j V_j grad W_ij| "
                   "{:.6g} -> {:.6g}, largest step {:.4g} spacings, {} neighbour rebuilds\n",
                   id, niter, coef, result[0], result[1], largest, nrebuild);
}

/* ---------------------------------------------------------------------- */

double FixCDSPHRelax::compute_vector(int n)
{
  return result[n];
}
