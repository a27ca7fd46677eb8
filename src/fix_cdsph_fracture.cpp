/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix cdsph/fracture, the fracture switch (paper Eqs. 7-8)

   fix ID group cdsph/fracture [criterion NAME] strength T p1 p2 ... [strength ...]
                                [weibull m seed] [switch on|off] [smooth yes|no] [every N]

   After each step every intact rock particle (phase ROCK) of the group is checked with the
   principal stresses sigma_1 >= sigma_2 >= sigma_3 (tension positive) of sigma = -P I + S by
   the strength criterion (cdsph_strength.h; default mohr-coulomb with the parameters c phi
   sigma_t):
     tension cut-off   sigma_1 >= w sigma_t                                  -> tensile crack
     Mohr-Coulomb      -sigma_3 >= -sigma_1 N + 2 w c sqrt(N), N = (1 + sin phi)/(1 - sin phi)
                                                                            -> shear crack
   with w the particle's strength factor (d_wfac; Weibull with shape m and mean 1 if asked for, drawn
   from the atom ID so that it is the same on any number of ranks). A failed particle becomes a
   discontinuous particle (phase DP, psi = 0 to all its kernel neighbours) with i_crack 1 or 2.
   With 'smooth yes' the stress tested is the kernel-smoothed one of the rock pair style
   (sum_b V_b sigma_b W_ab / sum_b V_b W_ab), which filters particle-level stress noise.
   Global vector: number of tensile and shear cracks; scalar: their sum. 'switch off' (or
   fix_modify ID switch off) suspends the checks, e.g. while in-situ stress balances.
------------------------------------------------------------------------- */

#include "fix_cdsph_fracture.h"

#include "atom.h"
#include "cdsph_rock_terms.h"
#include "cdsph_util.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_sph_rock_damage.h"
#include "update.h"

#include <cmath>
#include <cstdint>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace CDSPH;

/* ---------------------------------------------------------------------- */

FixCDSPHFracture::FixCDSPHFracture(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), strength_on(1), smooth(0), rock(nullptr), weibull_flag(0), seed(0),
    wm(0.0), phase_index(-1), crack_index(-1), wfac_index(-1), s_index(-1)
{
  const int n = atom->ntypes;
  memory->create(typeset, n + 1, "cdsph/fracture:typeset");
  for (int i = 0; i <= n; i++) typeset[i] = 0;
  count[0] = count[1] = 0;
  nevery = 1;

  // the criterion first: it says how many parameters 'strength' takes
  std::string cname = "mohr-coulomb";
  for (int iarg = 3; iarg + 1 < narg; iarg++)
    if (strcmp(arg[iarg], "criterion") == 0) cname = arg[iarg + 1];
  criterion = make_strength_criterion(cname);
  if (!criterion)
    error->all(FLERR, "Fix cdsph/fracture criterion: unknown criterion '{}', expected one of: {}",
               cname, utils::join_words(strength_criterion_names(), ", "));
  criterion->resize(n);
  const auto pnames = criterion->parameters();
  const int np = (int) pnames.size();

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "criterion") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/fracture criterion", error);
      iarg += 2;
    } else if (strcmp(arg[iarg], "strength") == 0) {
      if (iarg + 2 + np > narg)
        utils::missing_cmd_args(FLERR,
                                fmt::format("fix cdsph/fracture strength (type, then {}: {})",
                                            cname, utils::join_words(pnames, ", ")),
                                error);
      int lo, hi;
      utils::bounds(FLERR, arg[iarg + 1], 1, n, lo, hi, error);
      std::vector<double> p(np);
      for (int k = 0; k < np; k++) p[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
      for (int i = lo; i <= hi; i++) {
        int which = -1;
        const std::string bad = criterion->set(i, p.data(), which);
        if (!bad.empty())
          error->all(FLERR, "Fix cdsph/fracture strength: {}, got {}", bad,
                     arg[iarg + 2 + (which >= 0 ? which : 0)]);
        typeset[i] = 1;
      }
      iarg += 2 + np;
    } else if (strcmp(arg[iarg], "weibull") == 0) {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "fix cdsph/fracture weibull (m seed)", error);
      wm = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      seed = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (wm <= 0.0)
        error->all(FLERR, "Fix cdsph/fracture weibull: shape m must be > 0, got {}", arg[iarg + 1]);
      // below 1 the factors span decades (m 0.001: 607 of 680 particles failed at step 0), not
      // a rock's scatter (m of about 3 to 50)
      if (wm < 1.0)
        error->all(FLERR,
                   "Fix cdsph/fracture weibull: shape m = {} < 1 spreads the strength factors "
                   "over decades: expected m >= 1 (rock: about 3 to 50)",
                   arg[iarg + 1]);
      if (seed <= 0)
        error->all(FLERR, "Fix cdsph/fracture weibull: seed must be a positive integer, got {}",
                   arg[iarg + 2]);
      weibull_flag = 1;
      iarg += 3;
    } else if (strcmp(arg[iarg], "switch") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/fracture switch", error);
      strength_on = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "smooth") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/fracture smooth", error);
      smooth = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "every") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/fracture every", error);
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery <= 0)
        error->all(FLERR, "Fix cdsph/fracture every: expected a step interval > 0, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR,
                 "Fix cdsph/fracture: unknown keyword '{}', expected criterion, strength, weibull, "
                 "switch, smooth or every",
                 arg[iarg]);
  }
  int any = 0;
  for (int i = 1; i <= n; i++) any |= typeset[i];
  if (!any)
    error->all(FLERR, "Fix cdsph/fracture needs at least one 'strength type {}'",
               criterion->usage());

  vector_flag = 1;
  size_vector = 2;
  scalar_flag = 1;
  global_freq = 1;
  extvector = 0;
  extscalar = 0;
  comm_forward = 2;
}

FixCDSPHFracture::~FixCDSPHFracture()
{
  memory->destroy(typeset);
}

int FixCDSPHFracture::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixCDSPHFracture::init()
{
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Fix cdsph/fracture", 1);
  crack_index = find_custom_or_die(atom, error, "crack", 1, "Fix cdsph/fracture", 1);
  wfac_index = find_custom_or_die(atom, error, "wfac", 0, "Fix cdsph/fracture", 0);
  int flag, cols;
  s_index = atom->find_custom("S", flag, cols);
  if (s_index < 0 || flag != 1 || cols != 6)
    error->all(FLERR,
               "Fix cdsph/fracture requires the per-atom array 'S' of 6 columns: include "
               "lammps-inputs/cdsph_state.inc");
  rock = dynamic_cast<PairSPHRockDamage *>(force->pair_match("sph/rock-damage", 0, 0));
  if (!rock) error->all(FLERR, "Fix cdsph/fracture requires pair style sph/rock-damage");
  if (smooth) rock->request_smoothed_stress();
}

/* ----------------------------------------------------------------------
   strength factors: Weibull by atom ID (mean 1), or 1
------------------------------------------------------------------------- */

double FixCDSPHFracture::weibull(int seed, tagint id, double m)
{
  // splitmix64 of (seed, id): a uniform u in (0,1) that depends only on them
  uint64_t z = ((uint64_t) seed << 32) ^ (uint64_t) id;
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const double u = ((double) (z >> 11) + 0.5) / 9007199254740992.0;
  return pow(-log(1.0 - u), 1.0 / m) / tgamma(1.0 + 1.0 / m);
}

void FixCDSPHFracture::setup(int /*vflag*/)
{
  double *wfac = atom->dvector[wfac_index];
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) wfac[i] = weibull_flag ? weibull(seed, tag[i], wm) : 1.0;
  check();
}

void FixCDSPHFracture::end_of_step()
{
  check();
}

int FixCDSPHFracture::check()
{
  int *phase = atom->ivector[phase_index];
  int *crack = atom->ivector[crack_index];
  const double *wfac = atom->dvector[wfac_index];
  double **S = atom->darray[s_index];
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double **ssm = smooth ? rock->smoothed_stress() : nullptr;
  int changed = 0;
  if (strength_on) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit) || phase[i] != ROCK) continue;
      const int t = type[i];
      if (!typeset[t]) continue;
      double ev[3];
      if (ssm)
        principal_stresses(ssm[i], 0.0, ev);    // already sigma = -P I + S, kernel-smoothed
      else
        principal_stresses(
            S[i], rock_pressure(rock->bulk_modulus(t), rho[i], rock->reference_density(t)), ev);
      const int fail = criterion->test(t, ev, wfac[i]);
      if (fail) {
        phase[i] = DP;
        crack[i] = fail;
        changed = 1;
      }
    }
  }
  int any;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) comm->forward_comm(this);    // ghosts must see the new DPs before the next force call

  bigint mine[2] = {0, 0};
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && (crack[i] == 1 || crack[i] == 2)) mine[crack[i] - 1]++;
  MPI_Allreduce(mine, count, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  return any;
}

/* ---------------------------------------------------------------------- */

int FixCDSPHFracture::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "switch") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify cdsph/fracture switch", error);
    strength_on = utils::logical(FLERR, arg[1], false, lmp);
    return 2;
  }
  return 0;
}

double FixCDSPHFracture::compute_vector(int n)
{
  return (double) count[n];
}

double FixCDSPHFracture::compute_scalar()
{
  return (double) (count[0] + count[1]);
}

int FixCDSPHFracture::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const int *phase = atom->ivector[phase_index];
  const int *crack = atom->ivector[crack_index];
  int m = 0;
  for (int i = 0; i < n; i++) {
    buf[m++] = phase[list[i]];
    buf[m++] = crack[list[i]];
  }
  return m;
}

void FixCDSPHFracture::unpack_forward_comm(int n, int first, double *buf)
{
  int *phase = atom->ivector[phase_index];
  int *crack = atom->ivector[crack_index];
  int m = 0;
  for (int i = first; i < first + n; i++) {
    phase[i] = (int) buf[m++];
    crack[i] = (int) buf[m++];
  }
}
