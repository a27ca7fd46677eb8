/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: pair style sph/dp-contact

   Contact of discontinuous particles (DPs) with intact rock (IPs), with each other and, with
   "walls yes" (default), with fixed boundary particles (paper Eqs. 9-13). For a pair i, j at
   distance d with unit normal n = (x_i - x_j)/d:
     penetration  U_n = d0 - d,  d0 = (R_i + R_j)/2 (pair_coeff, the contact distance);
                  with 'start unloaded' U_n = d_1 - d, d_1 = min(d0, d at the contact's first
                  touch): a contact that begins closer than d0, as every contact of a particle
                  that has just become a DP, starts without force instead of with k_n (d0 - d)
                  (docs/validation_rock.md, "Energy made at DP creation")
     normal       F_n = max(0, k_n U_n - c_n v_n),  v_n = (v_i - v_j) . n,
                  c_n = 2 zeta sqrt(m_eff k_n) (zeta: fraction of critical damping, default 0)
     shear        F_s <- |F_s| (F_s - (F_s . n) n) / |F_s - (F_s . n) n|   (rotate the stored
                  force into the current tangent plane, magnitude kept)
                  F_s <- F_s - k_s v_t dt,  v_t = (v_i - v_j) - v_n n
                  F_s <- mu F_n F_s / |F_s|  if |F_s| > mu F_n   (Coulomb cap, Eq. 13)
     force on i   F_n n + F_s; on j the opposite (Newton's third law: momentum is conserved)
   The shear force F_s of each contact is stored per neighbour pair by fix NEIGH_HISTORY (the
   GRANULAR package's fix neigh/history): it follows the pair through neighbour-list rebuilds,
   migrates between ranks with the atom and is written to restart files. Velocities are the
   velocity estimate vest of fix cdsph/integrate (the same the SPH pair styles use).
   Pairs of two IPs (the SPH rock pair's), of two boundary particles and any pair with water
   are skipped.
------------------------------------------------------------------------- */

#include "pair_sph_dp_contact.h"

#include "atom.h"
#include "cdsph_checks.h"
#include "cdsph_contact.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace LAMMPS_NS;
using namespace CDSPH;

/* ---------------------------------------------------------------------- */

PairSPHDPContact::PairSPHDPContact(LAMMPS *lmp) :
    Pair(lmp), walls(1), trim(1), start_unloaded(0), kn(nullptr), ks(nullptr), mu(nullptr),
    d0(nullptr), zeta(nullptr), phase_index(-1), size_history(3), fix_dummy(nullptr),
    fix_history(nullptr), master(nullptr), contacts(nullptr), ncontact(0.0), virial_wanted(0),
    cvir_max(0), cvir_summed(0), cvir_step(-1), cvir(nullptr), dt_limit({0.0, 0.0, ""})
{
  comm_reverse = 6;    // contact_virial()
  // compute pair sph/dp-contact: the energy the Coulomb slip and the normal damping have
  // dissipated on this rank since the style was defined (J), and the shear springs' energy now
  nextra = 3;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = pvector[2] = 0.0;
  single_enable = 0;
  restartinfo = 1;
  // under pair hybrid, no list trimmed at one cutoff (pair_modify neigh/trim no): LAMMPS' trim
  // keeps every pair within the style's longest type-pair cutoff, which with particles of several
  // spacings gave the fine ones ten times the pairs they have (docs/speed_accuracy.md, section 7);
  // the lists LAMMPS builds per type pair hold what each type pair needs
  trim_flag = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  // the history of a pair is kept while the pair is in the neighbour list, not only while the
  // neighbour build marks it as touching (a plain half list marks nothing)
  beyond_contact = 1;
  // history[j][i] = -history[i][j] for the shear force, +history[i][j] for d_1
  nondefault_history_transfer = 1;
  // placeholder for FixNeighHistory, so that the final fix order follows the input script
  fix_dummy = dynamic_cast<FixDummy *>(
      modify->add_fix("NEIGH_HISTORY_DPC_DUMMY" + std::to_string(instance_me) + " all DUMMY"));
}

/* ---------------------------------------------------------------------- */

PairSPHDPContact::~PairSPHDPContact()
{
  if (copymode) return;
  delete[] pvector;
  memory->destroy(cvir);
  delete contacts;
  if (!fix_history)
    modify->delete_fix("NEIGH_HISTORY_DPC_DUMMY" + std::to_string(instance_me));
  else
    modify->delete_fix("NEIGH_HISTORY_DPC" + std::to_string(instance_me));
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kn);
    memory->destroy(ks);
    memory->destroy(mu);
    memory->destroy(d0);
    memory->destroy(zeta);
  }
}

// a pair that no longer touches has no history: its shear force (and d_1) go
static inline void forget(int &touch, double *fs, int n)
{
  if (!touch) return;
  touch = 0;
  for (int k = 0; k < n; k++) fs[k] = 0.0;
}

/* ----------------------------------------------------------------------
   the contact virial for compute cdsph/atom, local and ghost rows, zeroed for this force call;
   nullptr when no compute asks for it
------------------------------------------------------------------------- */

double **PairSPHDPContact::clear_contact_virial()
{
  if (!virial_wanted) return nullptr;
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > cvir_max) {
    cvir_max = atom->nmax;
    memory->destroy(cvir);
    memory->create(cvir, cvir_max, 6, "pair:cvir");
  }
  if (nall > 0) memset(&cvir[0][0], 0, sizeof(double) * 6 * nall);
  cvir_step = update->ntimestep;
  cvir_summed = 0;
  return cvir;
}

/* ---------------------------------------------------------------------- */

void PairSPHDPContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **v = atom->vest;
  double **f = atom->f;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *phase = atom->ivector[phase_index];
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;
  // no shear increment in setup: a force call without a time step (run 0, restart) must not
  // change the history
  const bool shearupdate = (update->setupflag == 0);

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firstshear = fix_history->firstvalue;

  double **cv = clear_contact_virial();

  int touching = 0;
  double slip = 0.0, damp = 0.0, shear = 0.0;    // losses and shear energy (compute pair)
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const int pi = phase[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = firsttouch[i];
    double *allshear = firstshear[i];
    const double mi = rmass ? rmass[i] : mass[itype];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *fs = &allshear[size_history * jj];
      // not touching: no history. fix neigh/history gives a pair that did not touch at the last
      // list build zero values, so only a pair that touched last step has anything to clear.
      // Most neighbours in a rock mass are intact-intact pairs that never touch: the phase
      // test comes first, before the coordinates are loaded
      if (!eligible(pi, phase[j])) {
        forget(touch[jj], fs, size_history);
        continue;
      }
      const int jtype = type[j];
      const double k_n = kn[itype][jtype];
      const double dx = x[i][0] - x[j][0];
      const double dy = x[i][1] - x[j][1];
      const double dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double dc = d0[itype][jtype];
      if (k_n == 0.0 || rsq >= dc * dc || rsq == 0.0) {
        forget(touch[jj], fs, size_history);
        continue;
      }
      const double r = sqrt(rsq);
      // a set-up force call repeats the last step's state and must leave the history as that
      // step left it (the next step rotates and increments it): it works on a copy
      double copy[4];
      if (!shearupdate) {
        for (int k = 0; k < size_history; k++) copy[k] = fs[k];
        fs = copy;
      }
      double dref = dc;
      if (start_unloaded) {
        // the first touch sets d_1 (0: not set; a new pair's history is 0)
        if (!(fs[3] > 0.0)) fs[3] = r;
        dref = fs[3];
      }
      touch[jj] = 1;
      if (r >= dref) {    // unloaded contact opened past d_1: no force, no shear spring
        fs[0] = fs[1] = fs[2] = 0.0;
        continue;
      }
      touching++;
      const double rinv = 1.0 / r;
      const double nx = dx * rinv, ny = dy * rinv, nz = dz * rinv;
      const double un = dref - r;

      // relative velocity of i with respect to j, normal and tangential parts
      const double vx = v[i][0] - v[j][0];
      const double vy = v[i][1] - v[j][1];
      const double vz = v[i][2] - v[j][2];
      const double vn = vx * nx + vy * ny + vz * nz;
      const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;

      // normal force: spring and optional viscous damping, never attractive
      const double z = zeta[itype][jtype];
      double meff = 0.0;
      if (z > 0.0)
        meff =
            contact_mass(mi, rmass ? rmass[j] : mass[jtype], pi == BOUNDARY, phase[j] == BOUNDARY);
      const double fn = normal_force(k_n, un, z, meff, vn);

      // shear force: rotate the stored force into the current tangent plane, keep its size;
      // the elastic increment; the Coulomb cap (Eq. 13)
      const double nv[3] = {nx, ny, nz};
      rotate_shear(fs, nv);
      if (shearupdate) {
        const double vt[3] = {vtx, vty, vtz};
        increment_shear(fs, ks[itype][jtype] * dt, vt);
      }
      // the Coulomb cap; what the slip dissipates, cap x the slip (|F_trial| - cap) / k_s,
      // and the normal damping, (k_n U_n - F_n) v_n dt (c v_n^2 dt; the spring energy a clamped
      // force does not return when F_n would be attractive)
      const double k_s = ks[itype][jtype], cap = mu[itype][jtype] * fn;
      const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;
      if (shearupdate) {
        slip += share * slip_loss(fs, cap, k_s);
        damp += share * (k_n * un - fn) * vn * dt;
      }
      coulomb_cap(fs, cap);
      shear += share * shear_spring_energy(fs, k_s);

      const double fx = fn * nx + fs[0];
      const double fy = fn * ny + fs[1];
      const double fz = fn * nz + fs[2];
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) {
        const double evdwl = eflag ? 0.5 * k_n * un * un : 0.0;    // normal spring energy
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, dx, dy, dz);
      }
      if (cv) {
        const double d[3] = {dx, dy, dz}, fc[3] = {fx, fy, fz};
        tally_virial(cv, i, j, newton_pair || j < nlocal, d, fc);
      }
    }
  }
  ncontact = touching;
  pvector[0] += slip;
  pvector[1] += damp;
  pvector[2] = shear;
}

// half of r_ij f_ij on each partner of a contact (compute cdsph/atom's DP stress)
void PairSPHDPContact::tally_virial(double **cv, int i, int j, bool both, const double *d,
                                    const double *fc)
{
  const double w[6] = {0.5 * d[0] * fc[0], 0.5 * d[1] * fc[1], 0.5 * d[2] * fc[2],
                       0.5 * d[0] * fc[1], 0.5 * d[0] * fc[2], 0.5 * d[1] * fc[2]};
  for (int k = 0; k < 6; k++) cv[i][k] += w[k];
  if (both)
    for (int k = 0; k < 6; k++) cv[j][k] += w[k];
}

/* ---------------------------------------------------------------------- */

double **PairSPHDPContact::contact_virial()
{
  if (!cvir || cvir_step < 0) return nullptr;
  if (!cvir_summed && force->newton_pair) comm->reverse_comm(this);
  cvir_summed = 1;
  return cvir;
}

int PairSPHDPContact::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 6; k++) buf[m++] = cvir[i][k];
  return m;
}

void PairSPHDPContact::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 6; k++) cvir[list[i]][k] += buf[m++];
}

/* ---------------------------------------------------------------------- */

void PairSPHDPContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(kn, n + 1, n + 1, "pair:kn");
  memory->create(ks, n + 1, n + 1, "pair:ks");
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(d0, n + 1, n + 1, "pair:d0");
  memory->create(zeta, n + 1, n + 1, "pair:zeta");
  // type pairs without coefficients of this style (under hybrid) stay without contact
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) kn[i][j] = ks[i][j] = mu[i][j] = d0[i][j] = zeta[i][j] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style sph/dp-contact [walls yes|no] [start overlap|unloaded] [neighbors contact|all]
------------------------------------------------------------------------- */

void PairSPHDPContact::settings(int narg, char **arg)
{
  walls = 1;
  int neighbors_contact = 1;
  int unloaded = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "walls") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/dp-contact walls", error);
      walls = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "start") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/dp-contact start", error);
      if (strcmp(arg[iarg + 1], "overlap") == 0)
        unloaded = 0;
      else if (strcmp(arg[iarg + 1], "unloaded") == 0)
        unloaded = 1;
      else
        error->all(FLERR,
                   "Pair style sph/dp-contact start: expected 'overlap' or 'unloaded', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "neighbors") == 0) {
      // not 'list': pair hybrid would read it as pair style list
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/dp-contact neighbors", error);
      if (strcmp(arg[iarg + 1], "contact") == 0)
        neighbors_contact = 1;
      else if (strcmp(arg[iarg + 1], "all") == 0)
        neighbors_contact = 0;
      else
        error->all(FLERR,
                   "Pair style sph/dp-contact neighbors: expected 'contact' or 'all', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(
          FLERR,
          "Pair style sph/dp-contact: unknown keyword '{}', expected walls, start or neighbors",
          arg[iarg]);
  }
  set_start(unloaded);
  // the history fix's values belong to the list it was kept on
  if (fix_history && neighbors_contact != trim)
    error->all(FLERR,
               "Pair style sph/dp-contact neighbors: cannot change from '{}' to '{}' after a run "
               "(the contact history belongs to its list): define the pair style anew with clear",
               trim ? "contact" : "all", neighbors_contact ? "contact" : "all");
  trim = neighbors_contact;
}

// the history holds the shear force (3) and, with 'start unloaded', d_1; its size is fixed once
// the history fix exists
void PairSPHDPContact::set_start(int unloaded)
{
  if (fix_history && unloaded != start_unloaded)
    error->all(FLERR,
               "Pair style sph/dp-contact start: cannot change from '{}' to '{}' after a run "
               "(the contact history has its size): define the pair style anew with clear",
               start_unloaded ? "unloaded" : "overlap", unloaded ? "unloaded" : "overlap");
  start_unloaded = unloaded;
  size_history = unloaded ? 4 : 3;
}

void PairSPHDPContact::transfer_history(double *source, double *target, int, int)
{
  for (int k = 0; k < 3; k++) target[k] = -source[k];
  if (size_history > 3) target[3] = source[3];
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn ks mu d0 [damp zeta]
------------------------------------------------------------------------- */

void PairSPHDPContact::coeff(int narg, char **arg)
{
  if (narg < 3)
    utils::missing_cmd_args(FLERR, "pair_coeff sph/dp-contact (I J kn ks mu d0)", error);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  type_bounds(FLERR, arg[0], atom->ntypes, ilo, ihi, error, "Pair coeff sph/dp-contact");
  type_bounds(FLERR, arg[1], atom->ntypes, jlo, jhi, error, "Pair coeff sph/dp-contact");
  if (coeff_mix(narg, arg, ilo, ihi, jlo, jhi, setflag, error, "sph/dp-contact")) return;
  if (narg < 6)
    utils::missing_cmd_args(FLERR, "pair_coeff sph/dp-contact (I J kn ks mu d0)", error);
  const double kn_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double ks_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double mu_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double d0_one = utils::numeric(FLERR, arg[5], false, lmp);
  if (kn_one < 0.0)
    error->all(
        FLERR,
        "Pair coeff sph/dp-contact: normal stiffness kn must be >= 0 (0: no contact), got {}",
        arg[2]);
  if (ks_one < 0.0)
    error->all(FLERR, "Pair coeff sph/dp-contact: shear stiffness ks must be >= 0, got {}", arg[3]);
  if (mu_one < 0.0)
    error->all(FLERR, "Pair coeff sph/dp-contact: friction coefficient mu must be >= 0, got {}",
               arg[4]);
  if (d0_one <= 0.0)
    error->all(
        FLERR,
        "Pair coeff sph/dp-contact: contact distance d0 = (R_i + R_j)/2 must be > 0 (m), got {}",
        arg[5]);
  double zeta_one = 0.0;
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damp") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_coeff sph/dp-contact damp", error);
      zeta_one = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (zeta_one < 0.0 || zeta_one >= 1.0)
        error->all(FLERR,
                   "Pair coeff sph/dp-contact damp: expected a fraction of critical damping in "
                   "[0, 1), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Pair coeff sph/dp-contact: unknown keyword '{}', expected damp",
                 arg[iarg]);
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kn[i][j] = kn_one;
      ks[i][j] = ks_one;
      mu[i][j] = mu_one;
      d0[i][j] = d0_one;
      zeta[i][j] = zeta_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "Pair coeff sph/dp-contact: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairSPHDPContact::init_style()
{
  require_si(FLERR, error, update->unit_style, "Pair style sph/dp-contact");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Pair style sph/dp-contact", 1);
  if (!atom->vest_flag)
    error->all(FLERR, "Pair style sph/dp-contact requires atom_style sph (per-atom vest)");

  // 'neighbors contact': the history lives on the style's own list (init_list), so LAMMPS' list
  // needs no history flag and is a skip list of the master (no second list built from the bins)
  neighbor->add_request(this, trim ? 0 : NeighConst::REQ_HISTORY);
  // the contact list holds the pairs within d0 + skin at a build: it misses none only if a build
  // comes before any atom has moved half the skin
  if (trim && (neighbor->every > 1 || neighbor->delay > 0 || !neighbor->dist_check) &&
      comm->me == 0)
    error->warning(FLERR,
                   "Pair style sph/dp-contact neighbors contact: with neigh_modify every {} delay "
                   "{} check {} atoms may move more than half the skin between builds and contacts "
                   "be missed; use neigh_modify every 1 delay 0 check yes, or neighbors all",
                   neighbor->every, neighbor->delay, neighbor->dist_check ? "yes" : "no");

  // the first init replaces the placeholder by the history fix (the shear force, and d_1 with
  // start unloaded)
  if (fix_history == nullptr) {
    auto cmd =
        fmt::format("NEIGH_HISTORY_DPC{} all NEIGH_HISTORY/CDSPH {}", instance_me, size_history);
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix("NEIGH_HISTORY_DPC_DUMMY" + std::to_string(instance_me), cmd, 1));
    fix_history->pair = this;
  } else {
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->get_fix_by_id("NEIGH_HISTORY_DPC" + std::to_string(instance_me)));
    if (!fix_history) error->all(FLERR, "Pair style sph/dp-contact: lost its fix neigh/history");
  }

  // time step limit 0.2 sqrt(m_eff / k_n) of the stiffest, lightest contact in use (m_eff = m_i
  // against a fixed boundary particle; water takes no part)
  const int n = atom->ntypes;
  const double none = std::numeric_limits<double>::max();    // no atom of the type
  std::vector<double> mloc(n + 1, none), mmin(n + 1, none);
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *phase = atom->ivector[phase_index];
  // fixed boundary particles do not move (no mass) and water is no contact partner
  for (int i = 0; i < atom->nlocal; i++)
    if (phase[i] != BOUNDARY && phase[i] != WATER)
      mloc[type[i]] = MIN(mloc[type[i]], rmass ? rmass[i] : mass[type[i]]);
  MPI_Allreduce(mloc.data(), mmin.data(), n + 1, MPI_DOUBLE, MPI_MIN, world);
  double dtmax = 0.0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      // a mixed pair (init_one, after this) takes the mean stiffness of its two types
      const bool mix = mixed_pair(setflag, mix_flag == ARITHMETIC, i, j);
      if (!setflag[i][j] && !mix) continue;
      const double kij = mix ? mix_mean(kn, i, j) : kn[i][j];
      if (kij <= 0.0) continue;
      const double mi = mmin[i], mj = mmin[j];
      if (mi == none && mj == none) continue;
      const double meff = (mi == none) ? mj : (mj == none) ? mi : mi * mj / (mi + mj);
      const double dt = contact_timestep(meff, kij);
      if (dtmax == 0.0 || dt < dtmax) dtmax = dt;
    }
  dt_limit = {dtmax, 0.0,
              fmt::format("sph/dp-contact: contact limit {} sqrt(m_eff/k_n) = {:.6g} s",
                          CONTACT_STEP_FRACTION, dtmax)};
  if (comm->me == 0 && dtmax > 0.0) {
    utils::logmesg(
        lmp,
        "  sph/dp-contact: walls {}, start {}; contact time step limit 0.2 sqrt(m_eff/k_n) = "
        "{:.6g} s\n",
        walls ? "yes" : "no", start_unloaded ? "unloaded" : "overlap", dtmax);
    if (timestep_exceeds(update->dt, dtmax))
      error->warning(FLERR,
                     "Pair style sph/dp-contact: timestep {} s exceeds the contact limit "
                     "0.2 sqrt(m_eff/k_n) = {:.6g} s",
                     update->dt, dtmax);
  }
}

/* ----------------------------------------------------------------------
   at the first run: each contact distance d0 of a pair with stiffness against the mean spacing
   (m/rho)^(1/dim) of the two types' particles (seen: d0 a tenth of the spacing lets a block sink
   into its plate; d0 far above it blows the particles apart and ends in "Lost atoms")
------------------------------------------------------------------------- */

void PairSPHDPContact::setup()
{
  if (setup_checked || !allocated) return;
  setup_checked = 1;
  const int dim = domain->dimension;
  const auto sp =
      type_spacing(atom, dim, world, phase_index, (1u << ROCK) | (1u << DP) | (1u << BOUNDARY));
  if (comm->me != 0) return;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j] || kn[i][j] <= 0.0 || sp[i].s <= 0.0 || sp[j].s <= 0.0) continue;
      const std::string bad = spacing_mismatch("d0", d0[i][j], mean_spacing(sp[i], sp[j]), dim, 0.5,
                                               2.0, "about 1 (d0 = (R_i + R_j)/2)");
      if (!bad.empty()) error->warning(FLERR, "Pair coeff sph/dp-contact {} {}: {}", i, j, bad);
    }
}

/* ----------------------------------------------------------------------
   LAMMPS' list holds every pair within the hybrid master list's cutoff of the type pair (the
   water's 3 dx + skin, the rock's 2h + skin), about 5 times the contact candidates; the history
   fix keeps its values for every pair of the list the pair style walks. The style walks a list
   of its own, trimmed from LAMMPS' list as LAMMPS' NPairTrim does (LAMMPS 4Feb2025 gives a
   custom cutoff only to lists longer than the shortest pairwise one, Neighbor::morph_unique).
------------------------------------------------------------------------- */

void PairSPHDPContact::init_list(int /*id*/, NeighList *ptr)
{
  master = ptr;
  if (!trim) {    // 'neighbors all': LAMMPS' list as it is (the history for every pair in it)
    list = master;
    return;
  }
  // pages as LAMMPS' lists have them (neigh_modify one/page may change between runs)
  if (contacts &&
      (contacts->pgsize != neighbor->pgsize || contacts->oneatom != neighbor->oneatom)) {
    delete contacts;
    contacts = nullptr;
  }
  if (!contacts) {
    contacts = new NeighList(lmp);
    contacts->setup_pages(neighbor->pgsize, neighbor->oneatom);
  }
  list = contacts;
}

// a pair further apart than d0 + skin at a build cannot touch before the next one (the build
// comes once an atom has moved half the skin) and holds no history (forget() clears it beyond
// d0), so the contact forces and the history are those of the full list, summed in the same order
void PairSPHDPContact::trim_list()
{
  if (!master || !contacts || list != contacts) return;
  const int n = atom->ntypes;
  const double skin = neighbor->skin;
  std::vector<double> cut((n + 1) * (n + 1), -1.0);    // -1: no contact of the type pair
  for (int i = 1; i <= n; i++)
    for (int j = 1; j <= n; j++)
      if (kn[i][j] > 0.0) cut[i * (n + 1) + j] = (d0[i][j] + skin) * (d0[i][j] + skin);

  contacts->grow(atom->nlocal, atom->nlocal + atom->nghost);
  double **x = atom->x;
  const int *type = atom->type;
  MyPage<int> *ipage = contacts->ipage;
  ipage->reset();
  const int inum = master->inum;
  for (int ii = 0; ii < inum; ii++) {
    const int i = master->ilist[ii];
    const int *jlist = master->firstneigh[i];
    const int jnum = master->numneigh[i];
    const double *row = &cut[type[i] * (n + 1)];
    int *neighptr = ipage->vget();
    int m = 0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[i][0] - x[j][0];
      const double dy = x[i][1] - x[j][1];
      const double dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz < row[type[j]]) neighptr[m++] = jlist[jj];
    }
    contacts->ilist[ii] = i;
    contacts->firstneigh[i] = neighptr;
    contacts->numneigh[i] = m;
    ipage->vgot(m);
    if (ipage->status())
      error->one(FLERR, "Pair style sph/dp-contact: contact list overflow; raise neigh_modify one");
  }
  contacts->inum = inum;
  contacts->gnum = 0;
}

/* ---------------------------------------------------------------------- */

double PairSPHDPContact::init_one(int i, int j)
{
  did_mix = false;    // under pair hybrid nothing resets it between type pairs
  if (setflag[i][j] == 0 && !mixed_pair(setflag, mix_flag == ARITHMETIC, i, j))
    unset_pair(FLERR, error, "sph/dp-contact", i, j);
  if (mixed_pair(setflag, mix_flag == ARITHMETIC, i, j)) {
    check_mix_sources(FLERR, error, "sph/dp-contact", setflag, i, j);
    did_mix = true;
    // particles of two spacings: d0 = (R_i + R_j)/2 is the mean of d0_ii = R_i and d0_jj = R_j
    kn[i][j] = mix_mean(kn, i, j);
    ks[i][j] = mix_mean(ks, i, j);
    mu[i][j] = mix_mean(mu, i, j);
    d0[i][j] = mix_mean(d0, i, j);
    zeta[i][j] = mix_mean(zeta, i, j);
  }
  kn[j][i] = kn[i][j];
  ks[j][i] = ks[i][j];
  mu[j][i] = mu[i][j];
  d0[j][i] = d0[i][j];
  zeta[j][i] = zeta[i][j];
  return d0[i][j];
}

/* ---------------------------------------------------------------------- */

// one int: bit 0 walls, bit 1 start unloaded, bit 2 neighbors all (files written before
// 'start' read as overlap, before 'neighbors' as contact)
void PairSPHDPContact::write_restart_settings(FILE *fp)
{
  const int flags = walls | (start_unloaded << 1) | ((trim ? 0 : 1) << 2);
  fwrite(&flags, sizeof(int), 1, fp);
}

void PairSPHDPContact::read_restart_settings(FILE *fp)
{
  int flags = 0;
  if (comm->me == 0) utils::sfread(FLERR, &flags, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&flags, 1, MPI_INT, 0, world);
  walls = flags & 1;
  trim = ((flags >> 2) & 1) ? 0 : 1;
  set_start((flags >> 1) & 1);
}

void PairSPHDPContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  write_pair_values(fp, atom->ntypes, setflag, {kn, ks, mu, d0, zeta}, mix_flag == ARITHMETIC);
}

void PairSPHDPContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  read_pair_values(fp, atom->ntypes, setflag, {kn, ks, mu, d0, zeta}, comm->me, world, error);
}

/* ---------------------------------------------------------------------- */

void *PairSPHDPContact::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "kn") == 0) return (void *) kn;
  if (strcmp(str, "ks") == 0) return (void *) ks;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  if (strcmp(str, "d0") == 0) return (void *) d0;
  dim = 0;
  if (strcmp(str, "ncontact") == 0) return (void *) &ncontact;    // touching pairs on this rank
  return nullptr;
}

double PairSPHDPContact::memory_usage()
{
  double bytes = (double) cvir_max * 6 * sizeof(double);
  if (contacts) bytes += contacts->memory_usage();
  return bytes;
}
