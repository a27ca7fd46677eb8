/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: compute cdsph/atom

   compute ID group cdsph/atom [attribute ...] [dp contact|frozen] [tait rho0 c0]

   The stress of each particle as the pair style that models it has it (tension positive):
     water (i_phase 0)     -P I, P the Tait pressure of pair sph/fluid-lj for the particle's type
                           (CDSPH::tait_pressure with the style's rho0 and B = c0^2 rho0 / 7)
     rock (1)              -P I + S, P = K (rho/rho0 - 1) of pair sph/rock-damage for the type,
                           degraded by the damage d_dmg (PairSPHRockDamage::particle_stress: the
                           stress its momentum equation takes)
     DP (2), dp contact    what its contacts carry (Love-Weber): -W_i / V_i, W_i the per-atom
                           virial of pair sph/dp-contact (half of r_ij f_ij per contact, summed
                           over ranks), V_i = m_i / rho_i; the default where sph/dp-contact is in
                           use
     DP (2), dp frozen     as rock: a DP's rho and S are frozen when it cracks (fix
                           cdsph/integrate), so this is the stress it had then (the default
                           without sph/dp-contact)
     boundary (3)          none (0): the water style extrapolates a wall pressure inside its own
                           force call only
   'dp contact|frozen': which DP stress (above).
   'tait rho0 c0': particles of phase water or boundary that no CDSPH pair style models (the stock
   pair sph/taitwater) get -P I with the Tait pressure of these constants, as compute sph/probe.
   From the stress: pressure -tr(sigma)/3, von Mises sigma_vm = sqrt(3/2 s:s) of the deviator s of
   the full 3x3 tensor (2D runs are plane strain: szz included), principal stresses (descending;
   2D: the two in-plane ones). damage: d_dmg of rock particles, 1 for DPs, 0 otherwise.
------------------------------------------------------------------------- */

#include "compute_cdsph_atom.h"

#include "atom.h"
#include "cdsph_interface.h"
#include "cdsph_rock_terms.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_sph_dp_contact.h"
#include "pair_sph_fluid_lj.h"
#include "pair_sph_rock_damage.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CDSPH;

namespace {
enum { DP_CONTACT, DP_FROZEN };
enum Attribute {
  RHO,
  VOLUME,
  PRESSURE,
  SIGMA_VM,
  SIGMA1,
  SIGMA2,
  SIGMA3,
  SXX,
  SYY,
  SZZ,
  SXY,
  SXZ,
  SYZ,
  DAMAGE,
  CRACK,
  PHASE,
  NATTR
};
const char *const attribute_names[NATTR] = {
    "rho", "volume", "pressure", "sigma_vm", "sigma1", "sigma2", "sigma3", "sxx",
    "syy", "szz",    "sxy",      "sxz",      "syz",    "damage", "crack",  "phase"};
const char *const attribute_list =
    "rho, volume, pressure, sigma_vm, sigma1, sigma2, sigma3, sxx, syy, szz, sxy, sxz, syz, "
    "damage, crack, phase or tait";
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeCDSPHAtom::ComputeCDSPHAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), phase_index(-1), crack_index(-1), dmg_index(-1), tait_flag(0),
    tait_rho0(0.0), tait_B(0.0), warned(0), rock(nullptr), water(nullptr), dp_mode(DP_FROZEN),
    dp_mode_given(0), contact(nullptr), cvir(nullptr)
{
  if (!atom->rho_flag)
    error->all(FLERR, "Compute cdsph/atom requires atom_style sph (per-atom rho)");
  const int dim = domain->dimension;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "tait") == 0) {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "compute cdsph/atom tait (rho0 c0)", error);
      tait_rho0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      const double c0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(tait_rho0 > 0.0))
        error->all(FLERR, "Compute cdsph/atom tait: expected rho0 > 0 (kg/m^3), got {}",
                   arg[iarg + 1]);
      if (!(c0 > 0.0))
        error->all(FLERR, "Compute cdsph/atom tait: expected c0 > 0 (m/s), got {}", arg[iarg + 2]);
      tait_B = CDSPH::tait_B(c0, tait_rho0);
      tait_flag = 1;
      iarg += 3;
      continue;
    }
    if (strcmp(arg[iarg], "dp") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute cdsph/atom dp", error);
      if (strcmp(arg[iarg + 1], "contact") == 0)
        dp_mode = DP_CONTACT;
      else if (strcmp(arg[iarg + 1], "frozen") == 0)
        dp_mode = DP_FROZEN;
      else
        error->all(FLERR, "Compute cdsph/atom dp: expected contact or frozen, got '{}'",
                   arg[iarg + 1]);
      dp_mode_given = 1;
      iarg += 2;
      continue;
    }
    int a = 0;
    while (a < NATTR && strcmp(arg[iarg], attribute_names[a]) != 0) a++;
    if (a == NATTR)
      error->all(FLERR, "Compute cdsph/atom: unknown attribute '{}', expected {}", arg[iarg],
                 attribute_list);
    if (a == SIGMA3 && dim == 2)
      error->all(FLERR,
                 "Compute cdsph/atom: sigma3 is the third principal stress of a 3D run; in 2D "
                 "sigma1 and sigma2 are the in-plane principal stresses and szz the out-of-plane "
                 "(plane strain) stress");
    which.push_back(a);
    iarg++;
  }
  if (which.empty()) {
    which = {PRESSURE, SIGMA_VM, SIGMA1, SIGMA2};
    if (dim == 3) which.push_back(SIGMA3);
    which.push_back(DAMAGE);
  }
  peratom_flag = 1;
  size_peratom_cols = which.size() == 1 ? 0 : (int) which.size();
}

ComputeCDSPHAtom::~ComputeCDSPHAtom()
{
  memory->destroy(vector_atom);
  memory->destroy(array_atom);
}

/* ----------------------------------------------------------------------
   the CDSPH pair styles in use and the per-atom state; particles that no style models read 0:
   say how many, once
------------------------------------------------------------------------- */

void ComputeCDSPHAtom::init()
{
  require_si(FLERR, error, update->unit_style, "Compute cdsph/atom");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Compute cdsph/atom", 0);
  crack_index = find_custom_optional(atom, "crack", 1, 0, 0);
  dmg_index = find_custom_optional(atom, "dmg", 0, 0, 0);
  rock = nullptr;
  water = nullptr;
  for (auto s : physics_styles(force)) {
    if (!rock) rock = dynamic_cast<PairSPHRockDamage *>(s);
    if (!water) water = dynamic_cast<PairSPHFluidLJ *>(s);
  }
  contact = nullptr;
  for (auto s : physics_styles(force))
    if (!contact) contact = dynamic_cast<PairSPHDPContact *>(s);
  if (dp_mode_given && dp_mode == DP_CONTACT && !contact)
    error->all(FLERR,
               "Compute cdsph/atom dp contact: needs pair style sph/dp-contact (alone or as a "
               "hybrid sub-style); without it a DP touches nothing");
  if (!dp_mode_given) dp_mode = contact ? DP_CONTACT : DP_FROZEN;
  if (dp_mode != DP_CONTACT) contact = nullptr;
  if (contact) contact->want_contact_virial();
  cvir = nullptr;
  if (warned) return;
  // local particles of the group without a model, by phase (water, rock, DP)
  bigint none[3] = {0, 0, 0};
  const int *mask = atom->mask;
  const int *phase = atom->ivector[phase_index];
  double sigma[6];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int p = phase[i];
    if ((p == WATER || p == ROCK || p == DP) && !state_of(i, sigma)) none[p]++;
  }
  bigint all[3];
  MPI_Allreduce(none, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] + all[1] + all[2] > 0) {
    warned = 1;
    if (comm->me == 0)
      error->warning(FLERR,
                     "Compute cdsph/atom {}: {} water, {} rock and {} DP particles are of types "
                     "that no CDSPH pair style models (pair sph/fluid-lj for water, "
                     "sph/rock-damage for rock and DPs; 'tait rho0 c0' for the stock water "
                     "styles): their pressure and stress read 0",
                     id, all[0], all[1], all[2]);
  }
}

/* ----------------------------------------------------------------------
   the stress (6: xx yy zz xy xz yz, tension positive) of local particle i from the style that
   models it; false (and 0) when none does
------------------------------------------------------------------------- */

bool ComputeCDSPHAtom::state_of(int i, double *sigma)
{
  for (int k = 0; k < 6; k++) sigma[k] = 0.0;
  const int p = atom->ivector[phase_index][i];
  const int t = atom->type[i];
  double P = 0.0, r0, B;
  if (p == DP && dp_mode == DP_CONTACT) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[t];
    if (!cvir || !(atom->rho[i] > 0.0)) return true;    // init(): no virial yet
    const double vinv = atom->rho[i] / m;
    for (int k = 0; k < 6; k++) sigma[k] = -cvir[i][k] * vinv;
    return true;
  }
  if (p == ROCK || p == DP) {
    if (!rock || !rock->has_coefficients(t)) return false;
    rock->particle_stress(i, sigma);
    return true;
  }
  if (p == WATER && water && water->water_type(t, r0, B))
    P = tait_pressure(atom->rho[i], r0, B);
  else if ((p == WATER || p == BOUNDARY) && tait_flag)
    P = tait_pressure(atom->rho[i], tait_rho0, tait_B);
  else
    return false;
  sigma[0] = sigma[1] = sigma[2] = -P;
  return true;
}

/* ---------------------------------------------------------------------- */

void ComputeCDSPHAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  const int ncol = (int) which.size();
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (ncol == 1) {
      memory->destroy(vector_atom);
      memory->create(vector_atom, nmax, "cdsph/atom:vector");
    } else {
      memory->destroy(array_atom);
      memory->create(array_atom, nmax, ncol, "cdsph/atom:array");
    }
  }

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *phase = atom->ivector[phase_index];
  const int *crack = crack_index >= 0 ? atom->ivector[crack_index] : nullptr;
  const double *dmg = dmg_index >= 0 ? atom->dvector[dmg_index] : nullptr;
  const bool d3 = domain->dimension == 3;
  if (contact) {
    cvir = contact->contact_virial();
    if (!cvir || contact->contact_virial_step() != update->ntimestep)
      error->all(FLERR,
                 "Compute cdsph/atom {}: the DP contact stress is that of a force call, and "
                 "there was none on step {} (use the compute during or after a run, or 'dp "
                 "frozen')",
                 id, update->ntimestep);
  }

  for (int i = 0; i < nlocal; i++) {
    double *out = ncol == 1 ? &vector_atom[i] : array_atom[i];
    if (!(mask[i] & groupbit)) {
      for (int c = 0; c < ncol; c++) out[c] = 0.0;
      continue;
    }
    double s[6];
    state_of(i, s);
    // an isotropic stress (water, or none) exactly: its mean is its diagonal, its deviator 0
    const bool iso = s[0] == s[1] && s[1] == s[2] && s[3] == 0.0 && s[4] == 0.0 && s[5] == 0.0;
    const double mean = iso ? s[0] : (s[0] + s[1] + s[2]) / 3.0;
    const double d0 = s[0] - mean, d1 = s[1] - mean, d2 = s[2] - mean;
    const double ss =
        iso ? 0.0 : d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
    double ev[3] = {0.0, 0.0, 0.0};
    if (d3)
      principal_stresses(s, 0.0, ev);
    else {
      const double c = 0.5 * (s[0] + s[1]), r = hypot(0.5 * (s[0] - s[1]), s[3]);
      ev[0] = c + r;
      ev[1] = c - r;
    }
    const int p = phase[i];
    for (int c = 0; c < ncol; c++) {
      double v = 0.0;
      switch (which[c]) {
        case RHO:
          v = rho[i];
          break;
        case VOLUME:
          v = rho[i] > 0.0 ? (rmass ? rmass[i] : mass[type[i]]) / rho[i] : 0.0;
          break;
        case PRESSURE:
          v = 0.0 - mean;    // +0, not -0, where there is no stress
          break;
        case SIGMA_VM:
          v = sqrt(1.5 * ss);
          break;
        case SIGMA1:
        case SIGMA2:
        case SIGMA3:
          v = ev[which[c] - SIGMA1];
          break;
        case SXX:
        case SYY:
        case SZZ:
        case SXY:
        case SXZ:
        case SYZ:
          v = s[which[c] - SXX];
          break;
        case DAMAGE:
          v = p == DP ? 1.0 : (p == ROCK && dmg ? dmg[i] : 0.0);
          break;
        case CRACK:
          v = crack ? crack[i] : 0.0;
          break;
        case PHASE:
          v = p;
          break;
      }
      out[c] = v;
    }
  }
}

/* ---------------------------------------------------------------------- */

double ComputeCDSPHAtom::memory_usage()
{
  return (double) nmax * which.size() * sizeof(double);
}
