/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix cdsph/fracture, the fracture switch (paper Eqs. 7-8)

   fix ID group cdsph/fracture [criterion NAME] strength T p1 p2 ... [strength ...]
                                [weibull m seed] [vref V] [mode brittle|softening]
                                [energy T G_I G_II ...] [band B] [open dp|ip]
                                [switch on|off] [smooth yes|no] [every N]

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
   Scalar: the number of cracked particles. 'switch off' (or
   fix_modify ID switch off) suspends the checks, e.g. while in-situ stress balances.
   'vref V' scales the Weibull factors with the particle volume V_p (m/rho0) as a weakest link:
   w = W (V / V_p)^(1/m), so that the weakest link of a sample, not of a particle, has the
   strength of volume V whatever the spacing.
   'mode brittle' (default) is the paper's switch above. 'mode softening' (cdsph_damage.h) makes
   the criterion the onset of a linear softening regularised by the fracture energies G_I
   (tension) and G_II (shear) of 'energy' in a crack band of B particle spacings (default 1): the
   particle's damage D grows from 0 to 1 while it dissipates G/b per unit volume, the rock pair
   style degrades its stress (closed cracks keep compression and friction), and a particle at
   D = 1 becomes a DP once its effective mean stress is tensile (the crack has opened), with
   'open dp' (default where pair sph/dp-contact is in use), or stays an IP without strength with
   'open ip' (default otherwise: a DP would interact with nothing).
   Global vector: tensile and shear cracks (particles with damage begun), broken particles
   (D = 1 or DP) and the fracture energy dissipated (J; 0 in mode brittle).
------------------------------------------------------------------------- */

#include "fix_cdsph_fracture.h"

#include "atom.h"
#include "cdsph_damage.h"
#include "cdsph_rock_terms.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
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
    wm(0.0), vref(0.0), softening(0), band(1.0), open_dp(-1), open_to_dp(0), phase_index(-1),
    crack_index(-1), wfac_index(-1), s_index(-1), dmg_index(-1), kappa_index(-1), gdiss_index(-1),
    residual_state(0), dres_index(-1), friction(0.0), nbroken(0), dissipated(0.0), nsnap(0)
{
  const int n = atom->ntypes;
  memory->create(typeset, n + 1, "cdsph/fracture:typeset");
  memory->create(gf1, n + 1, "cdsph/fracture:gf1");
  memory->create(gf2, n + 1, "cdsph/fracture:gf2");
  for (int i = 0; i <= n; i++) {
    typeset[i] = 0;
    gf1[i] = gf2[i] = -1.0;
  }
  count[0] = count[1] = 0;
  int mode_given = 0, energy_given = 0;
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
      type_bounds(FLERR, arg[iarg + 1], n, lo, hi, error, "Fix cdsph/fracture strength");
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
    } else if (int used = softening_keyword(iarg, narg, arg, mode_given, energy_given)) {
      iarg += used;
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
                 "vref, mode, energy, band, open, switch, smooth or every",
                 arg[iarg]);
  }
  int any = 0;
  for (int i = 1; i <= n; i++) any |= typeset[i];
  if (!any)
    error->all(FLERR, "Fix cdsph/fracture needs at least one 'strength type {}'",
               criterion->usage());
  if (vref > 0.0 && !weibull_flag)
    error->all(FLERR, "Fix cdsph/fracture vref: scales the Weibull factors, give 'weibull m seed'");
  if (softening) {
    for (int i = 1; i <= n; i++)
      if (typeset[i] && gf1[i] < 0.0)
        error->all(FLERR,
                   "Fix cdsph/fracture mode softening: type {} has strength parameters but no "
                   "fracture energy: add 'energy {} G_I G_II' (J/m^2)",
                   i, i);
  } else if (!softening_only.empty())
    error->all(FLERR,
               "Fix cdsph/fracture {}: used by 'mode softening' only (mode brittle switches "
               "particles to DPs at once)",
               softening_only);
  else if (energy_given)
    error->all(FLERR,
               "Fix cdsph/fracture energy: fracture energies are used by 'mode softening' only{}",
               mode_given ? " (mode brittle given)" : ": add 'mode softening'");

  vector_flag = 1;
  size_vector = 5;
  scalar_flag = 1;
  global_freq = 1;
  extvector = 0;
  extscalar = 0;
  comm_forward = residual_state ? 9 : 3;
}

/* ----------------------------------------------------------------------
   the keywords of the Weibull scaling and of mode softening: the number of arguments used, 0
   when arg[iarg] is none of them
------------------------------------------------------------------------- */

int FixCDSPHFracture::softening_keyword(int iarg, int narg, char **arg, int &mode_given,
                                        int &energy_given)
{
  const char *kw = arg[iarg];
  // a value > 0 after kw; what it is and its unit, for the error
  auto positive = [&](const char *what, const char *unit) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix cdsph/fracture {}", kw), error);
    const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (v <= 0.0)
      error->all(FLERR, "Fix cdsph/fracture {}: expected {} > 0{}, got {}", kw, what, unit,
                 arg[iarg + 1]);
    return v;
  };
  // one of two words after kw: 0 for the first, 1 for the second
  auto pick = [&](const char *first, const char *second) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, fmt::format("fix cdsph/fracture {}", kw), error);
    if (strcmp(arg[iarg + 1], first) == 0) return 0;
    if (strcmp(arg[iarg + 1], second) != 0)
      error->all(FLERR, "Fix cdsph/fracture {}: expected {} or {}, got {}", kw, first, second,
                 arg[iarg + 1]);
    return 1;
  };
  if (!strcmp(kw, "band") || !strcmp(kw, "open") || !strcmp(kw, "residual")) softening_only = kw;
  if (strcmp(kw, "vref") == 0) {
    vref = positive("the Weibull reference volume", " (m^3; m^2 per unit thickness in 2D)");
    return 2;
  } else if (strcmp(kw, "band") == 0) {
    band = positive("the crack band width in particle spacings", "");
    return 2;
  } else if (strcmp(kw, "mode") == 0) {
    softening = pick("brittle", "softening");
    mode_given = 1;
    return 2;
  } else if (strcmp(kw, "open") == 0) {
    open_dp = 1 - pick("dp", "ip");
    return 2;
  } else if (strcmp(kw, "residual") == 0) {
    residual_state = pick("projection", "incremental");
    return 2;
  } else if (strcmp(kw, "energy") == 0) {
    if (iarg + 4 > narg)
      utils::missing_cmd_args(FLERR, "fix cdsph/fracture energy (type G_I G_II)", error);
    int lo, hi;
    type_bounds(FLERR, arg[iarg + 1], atom->ntypes, lo, hi, error, "Fix cdsph/fracture energy");
    const double g1 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    const double g2 = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
    if (g1 <= 0.0)
      error->all(FLERR,
                 "Fix cdsph/fracture energy: G_I must be > 0 (J/m^2; rock about 10-200), got {}",
                 arg[iarg + 2]);
    if (g2 <= 0.0)
      error->all(FLERR, "Fix cdsph/fracture energy: G_II must be > 0 (J/m^2), got {}",
                 arg[iarg + 3]);
    for (int i = lo; i <= hi; i++) {
      gf1[i] = g1;
      gf2[i] = g2;
    }
    energy_given = 1;
    return 4;
  }
  return 0;
}

FixCDSPHFracture::~FixCDSPHFracture()
{
  // the rock pair style may outlive this fix: it must not call a deleted damage model
  auto pair = force ? dynamic_cast<PairSPHRockDamage *>(force->pair_match("sph/rock-damage", 0, 0))
                    : nullptr;
  if (pair && pair->get_damage_model() == this) {
    pair->set_damage_model(nullptr);
    pair->set_residual_state(-1);
  }
  memory->destroy(typeset);
  memory->destroy(gf1);
  memory->destroy(gf2);
}

int FixCDSPHFracture::setmask()
{
  return END_OF_STEP | PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixCDSPHFracture::init()
{
  require_si(FLERR, error, update->unit_style, "Fix cdsph/fracture");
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
  if (softening) {
    dmg_index = find_custom_or_die(atom, error, "dmg", 0, "Fix cdsph/fracture mode softening", 1);
    kappa_index =
        find_custom_or_die(atom, error, "kappa", 0, "Fix cdsph/fracture mode softening", 0);
    gdiss_index =
        find_custom_or_die(atom, error, "gdiss", 0, "Fix cdsph/fracture mode softening", 0);
    if (rock->damage_index() != dmg_index)
      error->all(FLERR,
                 "Fix cdsph/fracture mode softening: pair style sph/rock-damage does not "
                 "see the per-atom 'dmg' (define fix property/atom d_dmg before the pair style is "
                 "initialised)");
    for (int t = 1; t <= atom->ntypes; t++)
      if (typeset[t]) rock->set_residual_friction(t, criterion->residual_friction(t));
    if (rock->get_damage_model() && rock->get_damage_model() != this)
      error->all(FLERR,
                 "Fix cdsph/fracture {} mode softening: another fix cdsph/fracture in mode "
                 "softening already drives the damage of pair sph/rock-damage: use one fix "
                 "(strength and energy take per-type values)",
                 id);
    rock->set_damage_model(this);
    dres_index = -1;
    if (residual_state) {
      int flag, cols;
      dres_index = atom->find_custom("dres", flag, cols);
      if (dres_index < 0 || flag != 1 || cols != 7)
        error->all(FLERR,
                   "Fix cdsph/fracture residual incremental: needs the per-atom array 'dres' of 7 "
                   "columns: include lammps-inputs/cdsph_residual.inc after cdsph_state.inc");
    }
    rock->set_residual_state(dres_index);
    comm_forward = residual_state ? 9 : 3;
    // an opened crack becomes a DP where something makes DPs interact (pair sph/dp-contact);
    // without it a DP would interact with nothing and its neighbours would lose its support
    const int contact = force->pair_match("sph/dp-contact", 0, 0) != nullptr;
    open_to_dp = (open_dp < 0) ? contact : open_dp;
    if (open_to_dp && !contact && comm->me == 0)
      error->warning(FLERR,
                     "Fix cdsph/fracture open dp without pair style sph/dp-contact: an opened "
                     "crack's DP interacts with nothing");
    if (comm->me == 0 && open_dp < 0)
      utils::logmesg(lmp, "fix cdsph/fracture: opened cracks become {} ({})\n",
                     open_to_dp ? "DPs" : "IPs without strength",
                     contact ? "pair sph/dp-contact is in use" : "no pair sph/dp-contact");
  } else if (rock->get_damage_model() == this)
    rock->set_damage_model(nullptr);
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

// the strength factors before the set-up force call (mode softening updates the damage in it)
void FixCDSPHFracture::setup_pre_force(int /*vflag*/)
{
  double *wfac = atom->dvector[wfac_index];
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    wfac[i] = weibull_flag ? weibull(seed, tag[i], wm) : 1.0;
    if (vref > 0.0) {
      // weakest link: a particle of volume V_p is (V / V_p)^(1/m) as strong as volume V
      const double vp = (rmass ? rmass[i] : mass[type[i]]) / rock->reference_density(type[i]);
      wfac[i] *= pow(vref / vp, 1.0 / wm);
    }
  }
}

// mode brittle checks the initial state; mode softening has updated the damage in the set-up
// force call already (and does not open cracks here: the step's pre_force does)
void FixCDSPHFracture::setup(int /*vflag*/)
{
  if (softening)
    account();
  else
    check();
}

void FixCDSPHFracture::end_of_step()
{
  if (softening)
    account();
  else
    check();
}

// mode softening: broken particles whose crack has opened become DPs before the force call
void FixCDSPHFracture::pre_force(int /*vflag*/)
{
  if (!softening || !open_to_dp) return;
  const int changed = open_cracks();
  int any;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) comm->forward_comm(this);
}

int FixCDSPHFracture::check()
{
  const int changed = check_brittle();
  int any;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) comm->forward_comm(this);    // ghosts must see the new DPs before the next force call
  account();
  return any;
}

// the principal stresses the criterion tests for local particle i (kernel-smoothed with
// 'smooth yes': already sigma = -P I + S); false for particles it does not test
bool FixCDSPHFracture::tested_stress(int i, double **ssm, double *ev) const
{
  const int t = atom->type[i];
  if (!(atom->mask[i] & groupbit) || atom->ivector[phase_index][i] != ROCK || !typeset[t])
    return false;
  if (ssm)
    principal_stresses(ssm[i], 0.0, ev);
  else
    principal_stresses(
        atom->darray[s_index][i],
        rock_pressure(rock->bulk_modulus(t), atom->rho[i], rock->reference_density(t)), ev);
  return true;
}

// the paper's switch: a particle that meets the criterion becomes a DP
int FixCDSPHFracture::check_brittle()
{
  int *phase = atom->ivector[phase_index];
  int *crack = atom->ivector[crack_index];
  const double *wfac = atom->dvector[wfac_index];
  const int *type = atom->type;
  const int nlocal = atom->nlocal;

  double **ssm = smooth ? rock->smoothed_stress() : nullptr;
  int changed = 0;
  if (!strength_on) return 0;
  for (int i = 0; i < nlocal; i++) {
    double ev[3];
    if (!tested_stress(i, ssm, ev)) continue;
    const int t = type[i];
    const int fail = criterion->test(t, ev, wfac[i]);
    if (fail) {
      phase[i] = DP;
      crack[i] = fail;
      changed = 1;
    }
  }
  return changed;
}

// kf of particle i for mechanism mode, and f, its equivalent stress at onset
double FixCDSPHFracture::kappa_f(int i, int mode, double &f) const
{
  const int t = atom->type[i];
  const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
  const double vp = m / rock->reference_density(t);
  const double b = band * pow(vp, 1.0 / domain->dimension);
  f = atom->dvector[wfac_index][i] * criterion->onset_stress(t, mode);
  const double g = (mode == TENSILE) ? gf1[t] : gf2[t];
  return softening_kappa_f(rock->youngs_modulus(t), g, f, b);
}

// mode softening, called by the rock pair style inside its force call (CDSPH::DamageModel): the
// criterion's loading ratio of this call's stress drives kappa and D (cdsph_damage.h); the
// ghosts get the new damage before the momentum pass
void FixCDSPHFracture::update_damage()
{
  int *crack = atom->ivector[crack_index];
  const double *wfac = atom->dvector[wfac_index];
  double *dmg = atom->dvector[dmg_index];
  double *kappa = atom->dvector[kappa_index];
  double *gdiss = atom->dvector[gdiss_index];
  double **S = atom->darray[s_index];
  double **dres = dres_index >= 0 ? atom->darray[dres_index] : nullptr;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  const int nlocal = atom->nlocal;

  // the particle's own effective stress c (6) and its volume
  auto own_stress = [&](int i, double *c) {
    const int t = type[i];
    const double p = rock_pressure(rock->bulk_modulus(t), atom->rho[i], rock->reference_density(t));
    for (int k = 0; k < 6; k++) c[k] = S[i][k] - (k < 3 ? p : 0.0);
    return (atom->rmass ? atom->rmass[i] : atom->mass[t]) / atom->rho[i];
  };

  // residual incremental: the broken part's return on this call's stress (every step, whatever
  // the criterion does). Not in a set-up call: it repeats the last step's stress (fix
  // cdsph/integrate rewinds it), whose return is done, and a return on the rewound stress, equal
  // to it only to rounding, would store that rounding in Delta (split runs would drift apart)
  if (dres && update->setupflag == 0)
    for (int i = 0; i < nlocal; i++) {
      if (!(atom->mask[i] & groupbit) || phase[i] != ROCK || !(dmg[i] > 0.0)) continue;
      const int t = type[i];
      double c[6], R[6];
      const double vol = own_stress(i, c);
      dres[i][6] += vol * dmg[i] *
          residual_return(c, dres[i], rock->residual_friction(t), rock->shear_modulus(t),
                          rock->bulk_modulus(t), R);
    }

  if (strength_on && update->ntimestep % nevery == 0) {
    double **ssm = smooth ? rock->smoothed_stress() : nullptr;
    for (int i = 0; i < nlocal; i++) {
      double ev[3];
      if (!tested_stress(i, ssm, ev)) continue;
      const int t = type[i];
      int mode;
      const double r = criterion->ratio(t, ev, wfac[i], mode);
      if (r <= kappa[i]) continue;    // no new damage below the history (unloading)
      kappa[i] = r;
      if (r >= 1.0 && crack[i] == INTACT) crack[i] = mode;    // damage begins: its mechanism
      if (crack[i] != INTACT) {
        double f;
        const double d = softening_damage(r, kappa_f(i, crack[i], f));
        if (d > dmg[i]) {
          // the energy released at fixed strain (cdsph_damage.h), on the particle's own stress
          double c[6];
          const double vol = own_stress(i, c);
          const double N = rock->residual_friction(t), G = rock->shear_modulus(t),
                       K = rock->bulk_modulus(t);
          if (dres) {
            // the broken part's state starts from r(c) where damage begins
            if (!(dmg[i] > 0.0)) {
              double R[6];
              for (int k = 0; k < 6; k++) dres[i][k] = 0.0;
              residual_return(c, dres[i], N, G, K, R);
            }
            double cn[6], R[6];
            damaged_stress_state(c, dres[i], 1.0, N, cn, R);
            gdiss[i] += vol * (elastic_energy_density(c, G, K) - elastic_energy_density(R, G, K)) *
                (d - dmg[i]);
          } else
            gdiss[i] += vol * damage_dissipation(c, d - dmg[i], N, G, K);
          dmg[i] = d;
        }
      }
    }
  }
  comm->forward_comm(this);
}

// broken (D = 1) intact particles whose effective pressure is tensile (the crack has opened)
// become DPs
int FixCDSPHFracture::open_cracks()
{
  int *phase = atom->ivector[phase_index];
  const double *dmg = atom->dvector[dmg_index];
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *mask = atom->mask;
  int changed = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || phase[i] != ROCK || dmg[i] < 1.0) continue;
    const int t = type[i];
    if (rock_pressure(rock->bulk_modulus(t), rho[i], rock->reference_density(t)) < 0.0) {
      phase[i] = DP;
      changed = 1;
    }
  }
  return changed;
}

// crack counts, broken particles and the fracture energy dissipated (a function of kappa alone)
void FixCDSPHFracture::account()
{
  const int *phase = atom->ivector[phase_index];
  const int *crack = atom->ivector[crack_index];
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  bigint mine[4] = {0, 0, 0, 0};
  double diss = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || (crack[i] != TENSILE && crack[i] != SHEAR)) continue;
    mine[crack[i] - 1]++;
    if (!softening) {
      mine[2]++;
      continue;
    }
    if (phase[i] == DP || atom->dvector[dmg_index][i] >= 1.0) mine[2]++;
    double f;
    const double kf = kappa_f(i, crack[i], f);
    if (kf <= 1.0) {
      mine[3]++;
      continue;
    }
    diss += atom->dvector[gdiss_index][i];
  }
  bigint all[4];
  MPI_Allreduce(mine, all, 4, MPI_LMP_BIGINT, MPI_SUM, world);
  count[0] = all[0];
  count[1] = all[1];
  nbroken = all[2];
  nsnap = all[3];
  MPI_Allreduce(&diss, &dissipated, 1, MPI_DOUBLE, MPI_SUM, world);
  double fr = 0.0;
  if (dres_index >= 0)
    for (int i = 0; i < nlocal; i++)
      if (mask[i] & groupbit) fr += atom->darray[dres_index][i][6];
  MPI_Allreduce(&fr, &friction, 1, MPI_DOUBLE, MPI_SUM, world);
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
  if (n < 2) return (double) count[n];
  if (n == 2) return (double) nbroken;
  if (n == 3) return dissipated;
  return friction;
}

double FixCDSPHFracture::compute_scalar()
{
  return (double) (count[0] + count[1]);
}

int FixCDSPHFracture::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const int *phase = atom->ivector[phase_index];
  const int *crack = atom->ivector[crack_index];
  const double *dmg = dmg_index >= 0 ? atom->dvector[dmg_index] : nullptr;
  int m = 0;
  for (int i = 0; i < n; i++) {
    buf[m++] = phase[list[i]];
    buf[m++] = crack[list[i]];
    buf[m++] = dmg ? dmg[list[i]] : 0.0;
    if (comm_forward == 9) {
      const double *d = atom->darray[dres_index][list[i]];
      for (int k = 0; k < 6; k++) buf[m++] = d[k];
    }
  }
  return m;
}

void FixCDSPHFracture::unpack_forward_comm(int n, int first, double *buf)
{
  int *phase = atom->ivector[phase_index];
  int *crack = atom->ivector[crack_index];
  double *dmg = dmg_index >= 0 ? atom->dvector[dmg_index] : nullptr;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    phase[i] = (int) buf[m++];
    crack[i] = (int) buf[m++];
    if (dmg)
      dmg[i] = buf[m++];
    else
      m++;
    if (comm_forward == 9) {
      double *d = atom->darray[dres_index][i];
      for (int k = 0; k < 6; k++) d[k] = buf[m++];
    }
  }
}
