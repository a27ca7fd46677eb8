/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix cdsph/load

   fix ID group cdsph/load velocity vx vy vz normal x|y|z +|- area A
   fix ID group cdsph/load servo x|y|z +|- target sigma gain G vmax V area A [tol f] [hold N]
   [measure G2]: the servo follows the volume-weighted mean normal stress along dir (compression
   positive) of the intact rock particles (phase ROCK) of group G2, as pair sph/rock-damage has
   it (V_i = m_i / rho_i, so that bands of different spacing count by area), instead of the
   face's reaction: the in-situ stress delivered to the interior, whatever share of the face's
   load the boundary rows carry
   [tangential fixed|free]: free leaves the tangential motion to the forces (frictionless face)
   [ramp T]: velocity mode only, the prescribed velocity rises as (1 - cos(pi t/T))/2 over the
   first T seconds after the fix is defined (no impact wave from a sudden start)
   fix ID group cdsph/load absorb x|y|z +|- impedance Z area A [shear Zt] [tangential fixed|free]

   absorb (a viscous, Lysmer-Kuhlemeyer, far-field boundary): at the fix's first set-up the force
   on each particle of the group is stored (the held face's reaction, per particle: the in-situ
   traction); from then on each particle gets that force back, opposed, plus a dashpot along dir,
   f_i -= f0_i + (Z A / N) v_i,dir (N the group's count; Z = rho c_p absorbs a plane P wave at
   normal incidence), and with 'shear Zt' (Zt = rho c_s) one along the tangential directions. The
   particles are integrated as any other; the components 'tangential free' leaves free get no
   stored force. The stored forces are kept in restart files.

   The particles of the group are boundary particles of a sample (for example a platen of rock
   particles): after the pair forces are computed, their total force is the reaction of the sample
   on the face; it is reported as a normal stress (compression positive) = sign * F_dir / area,
   where sign is the face's outward normal along dir. Then their force is zeroed and their velocity
   set: the prescribed one (velocity), or along dir the servo velocity
   v = -sign * clamp(G (sigma_target - sigma) / sigma_target, -V, V)
   that pushes the face inwards while the stress is below target. In servo mode, once the stress is
   within tol (default 0.01) of the target for N consecutive steps (hold, default 100), the face
   stops and stays. Global scalar: the stress; vector: stress, travel along dir, velocity along dir,
   the work done on the particles by the face since the fix was defined (J; J per m of
   thickness in 2D): the power of the force that holds the group's constrained velocity
   components against the pair forces, -sum_i f_i . v_set, summed step by step, and the stress
   the servo follows (the measure group's, or the reaction).
------------------------------------------------------------------------- */

#include "fix_cdsph_load.h"

#include "atom.h"
#include "cdsph_interface.h"
#include "cdsph_phase.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_store_atom.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair_sph_rock_damage.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static int parse_dir(const char *s)
{
  if (strcmp(s, "x") == 0) return 0;
  if (strcmp(s, "y") == 0) return 1;
  if (strcmp(s, "z") == 0) return 2;
  return -1;
}

FixCDSPHLoad::FixCDSPHLoad(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(0), dir(-1), sign(1.0), target(0.0), gain(0.0), vmax(0.0), tol(0.01),
    hold(100), held(0), stopped(0), area(0.0), slide(0), stress(0.0), disp(0.0), vnow(0.0),
    ramp(0.0), elapsed(0.0), work(0.0), zn(0.0), zt(0.0), captured(0), id_store(nullptr),
    fstore(nullptr), ngroup(0), mgroup_name(nullptr), mgroup(-1), mgroupbit(0), phase_index(-1),
    measured(0.0), rock(nullptr)
{
  vel[0] = vel[1] = vel[2] = 0.0;
  for (int k = 0; k < 3; k++) vlast[k] = vprev[k] = 0.0;
  nset = 0;
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix cdsph/load (velocity, servo or absorb)", error);
  int iarg;
  auto parse_face = [&](int at) {
    if (at + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/load (direction and +/-)", error);
    dir = parse_dir(arg[at]);
    if (dir < 0)
      error->all(FLERR, "Fix cdsph/load: expected direction x, y or z, got '{}'", arg[at]);
    if (strcmp(arg[at + 1], "+") == 0)
      sign = 1.0;
    else if (strcmp(arg[at + 1], "-") == 0)
      sign = -1.0;
    else
      error->all(FLERR, "Fix cdsph/load: expected the face's outward normal sign + or -, got '{}'",
                 arg[at + 1]);
  };
  if (strcmp(arg[3], "velocity") == 0) {
    if (narg < 7) utils::missing_cmd_args(FLERR, "fix cdsph/load velocity (vx vy vz)", error);
    for (int k = 0; k < 3; k++) vel[k] = utils::numeric(FLERR, arg[4 + k], false, lmp);
    mode = 0;
    iarg = 7;
  } else if (strcmp(arg[3], "servo") == 0) {
    parse_face(4);
    mode = 1;
    iarg = 6;
  } else if (strcmp(arg[3], "absorb") == 0) {
    parse_face(4);
    mode = 2;
    iarg = 6;
  } else
    error->all(FLERR, "Fix cdsph/load: expected 'velocity', 'servo' or 'absorb', got '{}'", arg[3]);

  while (iarg < narg) {
    const char *kw = arg[iarg];
    if (strcmp(kw, "normal") == 0) {
      if (mode != 0)
        error->all(FLERR,
                   "Fix cdsph/load {0}: 'normal' is for velocity mode; the face is the direction "
                   "and sign after '{0}', got 'normal' after them",
                   arg[3]);
      parse_face(iarg + 1);
      iarg += 3;
      continue;
    }
    if (const int next = parse_choice(iarg, narg, arg)) {
      iarg = next;
      continue;
    }
    // the keyword first: a trailing extra value is an unknown keyword, not a missing argument
    if (strcmp(kw, "target") && strcmp(kw, "gain") && strcmp(kw, "vmax") && strcmp(kw, "area") &&
        strcmp(kw, "tol") && strcmp(kw, "hold") && strcmp(kw, "ramp") && strcmp(kw, "impedance") &&
        strcmp(kw, "shear"))
      error->all(FLERR,
                 "Fix cdsph/load: unknown keyword '{}', expected normal, tangential, target, gain, "
                 "vmax, area, tol, hold, measure, ramp, impedance or shear",
                 kw);
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, std::string("fix cdsph/load ") + kw, error);
    const bool servo_kw = !strcmp(kw, "target") || !strcmp(kw, "gain") || !strcmp(kw, "vmax") ||
        !strcmp(kw, "tol") || !strcmp(kw, "hold");
    if (servo_kw && mode != 1)
      error->all(FLERR,
                 "Fix cdsph/load {}: '{}' is a servo keyword (target, gain, vmax, tol, hold): "
                 "{} mode does not use it",
                 arg[3], kw, arg[3]);
    const bool absorb_kw = !strcmp(kw, "impedance") || !strcmp(kw, "shear");
    if (absorb_kw && mode != 2)
      error->all(FLERR,
                 "Fix cdsph/load {}: '{}' is an absorb keyword (impedance, shear): {} mode does "
                 "not use it",
                 arg[3], kw, arg[3]);
    if (absorb_kw) {
      const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (val < 0.0 || (val == 0.0 && kw[0] == 'i'))
        error->all(FLERR, "Fix cdsph/load {}: expected an impedance {} 0 (Pa s/m), got {}", kw,
                   kw[0] == 'i' ? ">" : ">=", arg[iarg + 1]);
      if (kw[0] == 'i')
        zn = val;
      else
        zt = val;
      iarg += 2;
      continue;
    }
    if (strcmp(kw, "ramp") == 0) {
      if (mode != 0) error->all(FLERR, "Fix cdsph/load ramp: only with 'velocity'");
      ramp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (ramp < 0.0)
        error->all(FLERR, "Fix cdsph/load ramp: expected a duration >= 0 (s), got {}",
                   arg[iarg + 1]);
    } else if (strcmp(kw, "hold") == 0) {
      hold = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (hold < 1)
        error->all(FLERR, "Fix cdsph/load hold: expected steps >= 1, got {}", arg[iarg + 1]);
    } else {
      const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (val <= 0.0)
        error->all(FLERR, "Fix cdsph/load {}: expected a value > 0, got {}", kw, arg[iarg + 1]);
      if (strcmp(kw, "target") == 0)
        target = val;
      else if (strcmp(kw, "gain") == 0)
        gain = val;
      else if (strcmp(kw, "vmax") == 0)
        vmax = val;
      else if (strcmp(kw, "area") == 0)
        area = val;
      else
        tol = val;
    }
    iarg += 2;
  }
  if (dir < 0)
    error->all(FLERR,
               "Fix cdsph/load velocity needs 'normal x|y|z +|-' to report the face's stress");
  if (area <= 0.0)
    error->all(FLERR, "Fix cdsph/load needs 'area A' (m^2 in 3D, m per unit thickness in 2D)");
  if (mode == 1 && (target <= 0.0 || gain <= 0.0 || vmax <= 0.0))
    error->all(FLERR, "Fix cdsph/load servo needs 'target', 'gain' and 'vmax' (all > 0)");
  if (mode == 2 && zn <= 0.0)
    error->all(FLERR,
               "Fix cdsph/load absorb needs 'impedance Z' (Pa s/m, > 0: rho c_p of the rock)");
  if (mode == 2 && zt > 0.0 && slide)
    error->all(FLERR,
               "Fix cdsph/load absorb: 'shear {}' damps the tangential motion that 'tangential "
               "free' leaves free: expected one of the two",
               zt);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
}

/* ----------------------------------------------------------------------
   the keywords that take a word: 'tangential fixed|free' and servo 'measure G'; the index after
   the keyword's value, 0 when arg[iarg] is neither
------------------------------------------------------------------------- */

int FixCDSPHLoad::parse_choice(int iarg, int narg, char **arg)
{
  const char *kw = arg[iarg];
  if (strcmp(kw, "tangential") == 0) {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/load tangential", error);
    if (strcmp(arg[iarg + 1], "fixed") == 0)
      slide = 0;
    else if (strcmp(arg[iarg + 1], "free") == 0)
      slide = 1;
    else
      error->all(FLERR, "Fix cdsph/load tangential: expected 'fixed' or 'free', got '{}'",
                 arg[iarg + 1]);
    return iarg + 2;
  }
  if (strcmp(kw, "measure") == 0) {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/load measure", error);
    if (mode != 1)
      error->all(FLERR,
                 "Fix cdsph/load {}: 'measure' is a servo keyword (the stress the servo "
                 "follows): {} mode does not use it",
                 arg[3], arg[3]);
    if (group->find(arg[iarg + 1]) < 0)
      error->all(FLERR, "Fix cdsph/load measure: expected a group ID, got '{}' (no such group)",
                 arg[iarg + 1]);
    delete[] mgroup_name;
    mgroup_name = utils::strdup(arg[iarg + 1]);
    mgroup = 0;    // found again in init(): groups can be deleted and defined anew
    return iarg + 2;
  }
  return 0;
}

FixCDSPHLoad::~FixCDSPHLoad()
{
  if (id_store && modify->nfix) modify->delete_fix(id_store);
  delete[] id_store;
  delete[] mgroup_name;
}

void FixCDSPHLoad::post_constructor()
{
  // absorb: the per-atom held forces live in a fix STORE/ATOM (migrates with the atoms and goes
  // into restart files; re-defining this fix after read_restart gets them back)
  if (mode != 2) return;
  id_store = utils::strdup(std::string(id) + "_CDSPH_LOAD_F0");
  fstore = dynamic_cast<FixStoreAtom *>(
      modify->add_fix(fmt::format("{} {} STORE/ATOM 3 0 0 1", id_store, group->names[igroup])));
  if (fstore->restart_reset)
    fstore->restart_reset = 0;
  else
    for (int i = 0; i < atom->nlocal; i++)
      fstore->astore[i][0] = fstore->astore[i][1] = fstore->astore[i][2] = 0.0;
}

int FixCDSPHLoad::setmask()
{
  return PRE_FORCE | POST_FORCE;
}

void FixCDSPHLoad::init()
{
  CDSPH::require_si(FLERR, error, update->unit_style, "Fix cdsph/load");
  if (!atom->vest_flag) error->all(FLERR, "Fix cdsph/load requires atom_style sph");
  if (domain->dimension == 2 && dir == 2)
    error->all(FLERR, "Fix cdsph/load {}: normal z in a 2D run: expected x or y", id);
  if (domain->dimension == 2 && mode == 0 && vel[2] != 0.0)
    error->all(FLERR, "Fix cdsph/load {} velocity: vz = {} in a 2D run: expected 0", id, vel[2]);
  if (mode == 2) {
    fstore = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(id_store));
    if (!fstore)
      error->all(FLERR, "Fix cdsph/load {} absorb: its store fix {} is gone", id, id_store);
    ngroup = group->count(igroup);
    if (ngroup == 0)
      error->all(FLERR, "Fix cdsph/load {} absorb: group {} is empty", id, group->names[igroup]);
  }
  if (mgroup_name) {
    mgroup = group->find(mgroup_name);
    if (mgroup < 0)
      error->all(FLERR, "Fix cdsph/load {} measure: group {} does not exist any more", id,
                 mgroup_name);
    mgroupbit = group->bitmask[mgroup];
    phase_index = CDSPH::find_custom_or_die(atom, error, "phase", 1, "Fix cdsph/load measure", 0);
    rock = nullptr;
    for (auto s : CDSPH::physics_styles(force))
      if (!rock) rock = dynamic_cast<PairSPHRockDamage *>(s);
    if (!rock)
      error->all(FLERR,
                 "Fix cdsph/load {} measure: needs pair style sph/rock-damage (alone or under "
                 "hybrid) for the stress of the rock particles",
                 id);
  }
}

/* ----------------------------------------------------------------------
   servo 'measure': the volume-weighted mean normal stress along dir (V_i = m_i / rho_i, so that
   particles of different spacing count by the space they fill), compression positive, of the
   intact rock particles of the measure group (an error on every rank when there are none)
------------------------------------------------------------------------- */

double FixCDSPHLoad::measure_stress()
{
  const int *mask = atom->mask;
  const int *phase = atom->ivector[phase_index];
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const double *rho = atom->rho;
  double loc[2] = {0.0, 0.0};
  double sigma[6];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & mgroupbit) || phase[i] != CDSPH::ROCK || !rock->has_coefficients(type[i]))
      continue;
    rock->particle_stress(i, sigma);
    const double vol = (rmass ? rmass[i] : mass[type[i]]) / rho[i];
    loc[0] -= vol * sigma[dir];
    loc[1] += vol;
  }
  double glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_SUM, world);
  if (glob[1] == 0.0)
    error->all(FLERR,
               "Fix cdsph/load {} measure: group {} holds no intact rock particle of "
               "sph/rock-damage to measure",
               id, group->names[mgroup]);
  return glob[0] / glob[1];
}

/* ----------------------------------------------------------------------
   a run's set-up force call repeats the last step's force call, which saw the face moving at the
   velocity set one step before (the last step's post_force has set the newer one since): give
   the constrained components that one for the set-up call; setup() sets the newer one again
------------------------------------------------------------------------- */

void FixCDSPHLoad::setup_pre_force(int /*vflag*/)
{
  if (mode == 2 || nset < 2) return;
  double **v = atom->v;
  double **vest = atom->vest;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      if (slide && k != dir) continue;
      v[i][k] = vprev[k];
      vest[i][k] = vprev[k];
    }
  }
  comm->forward_comm();
}

void FixCDSPHLoad::setup(int vflag)
{
  post_force(vflag);
}

void FixCDSPHLoad::post_force(int /*vflag*/)
{
  double **f = atom->f;
  double **v = atom->v;
  double **vest = atom->vest;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double fsum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; k++) fsum[k] += f[i][k];
  double fall3[3];
  MPI_Allreduce(fsum, fall3, 3, MPI_DOUBLE, MPI_SUM, world);
  const double fall = fall3[dir];
  stress = sign * fall / area;    // the sample pushes the face outwards when compressed
  measured = mgroup_name ? measure_stress() : stress;
  if (mode == 2) {
    absorb();
    return;
  }

  double vset[3] = {vel[0], vel[1], vel[2]};
  if (mode == 0 && ramp > 0.0 && elapsed < ramp) {
    const double fr = 0.5 * (1.0 - cos(M_PI * elapsed / ramp));
    for (int k = 0; k < 3; k++) vset[k] *= fr;
  }
  if (mode == 1) {
    vset[0] = vset[1] = vset[2] = 0.0;
    if (!stopped) {
      double u = gain * (target - measured) / target;
      u = (u > vmax) ? vmax : ((u < -vmax) ? -vmax : u);
      vset[dir] = -sign * u;
      // the hold count moves with the steps only: a run's set-up call repeats the last step's
      // forces, and counting it would stop a split run's servo one step before the
      // uninterrupted run's (tests/test_run_boundaries.py)
      if (!update->setupflag) {
        if (fabs(measured - target) <= tol * target) {
          if (++held >= hold) stopped = 1;
        } else
          held = 0;
      }
    }
  }
  // a set-up call: the face goes on at the velocity the last step set (the ramp's clock has
  // moved on since; a servo's would be recomputed from the same forces); a stopped servo stays
  // stopped (so a servo that stopped at the last step of a run is held one step earlier than in
  // one run); the fix's first set-up records its own
  if (update->setupflag) {
    if (nset == 0) {
      for (int k = 0; k < 3; k++) vlast[k] = vset[k];
      nset = 1;
    } else if (!(mode == 1 && stopped)) {
      for (int k = 0; k < 3; k++) vset[k] = vlast[k];
    }
  }
  vnow = vset[dir];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; k++) {
      if (slide && k != dir) continue;    // frictionless face: tangential motion left to the forces
      f[i][k] = 0.0;
      v[i][k] = vset[k];
      vest[i][k] = vset[k];
    }
  }
  if (update->setupflag == 0) {
    for (int k = 0; k < 3; k++) {
      vprev[k] = vlast[k];
      vlast[k] = vset[k];
    }
    if (nset < 2) nset++;
    disp += vnow * update->dt;
    elapsed += update->dt;
    // the face holds the constrained components against the pair forces: its force is -f
    double p = 0.0;
    for (int k = 0; k < 3; k++)
      if (!slide || k == dir) p -= fall3[k] * vset[k];
    work += p * update->dt;
  }
}

void FixCDSPHLoad::absorb()
{
  double **f = atom->f;
  double **vest = atom->vest;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double **f0 = fstore->astore;
  const int dim = domain->dimension;
  // the components the held face constrained: dir, and the tangential ones unless they slid
  auto held_k = [&](int k) {
    return k < dim && (k == dir || !slide);
  };
  if (!captured) {
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) f0[i][k] = ((mask[i] & groupbit) && held_k(k)) ? f[i][k] : 0.0;
    captured = 1;
  }
  const double cn = zn * area / ngroup;
  const double ct = zt * area / ngroup;
  double loc[2] = {0.0, 0.0};    // sum of the velocity along dir, power of the added forces
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < dim; k++) {
      double add = held_k(k) ? -f0[i][k] : 0.0;
      add -= (k == dir ? cn : ct) * vest[i][k];
      f[i][k] += add;
      loc[1] += add * vest[i][k];
    }
    loc[0] += vest[i][dir];
  }
  double glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_SUM, world);
  vnow = glob[0] / ngroup;
  if (update->setupflag == 0) {
    disp += vnow * update->dt;
    elapsed += update->dt;
    work += glob[1] * update->dt;
  }
}

double FixCDSPHLoad::compute_scalar()
{
  return stress;
}

double FixCDSPHLoad::compute_vector(int n)
{
  if (n == 0) return stress;
  if (n == 1) return disp;
  if (n == 2) return vnow;
  if (n == 3) return work;
  return measured;
}

// record: a marker, then disp held stopped stress elapsed work [captured]; records written before
// the work existed (5 values, starting with disp) are read with the work 0, records of the second
// version (marker V2, no captured flag) with captured 0
static constexpr double RESTART_V2 = -1.0e300;
static constexpr double RESTART_V3 = -2.0e300;
static constexpr double RESTART_V4 = -3.0e300;    // V3 and vlast, vprev, nset

void FixCDSPHLoad::write_restart(FILE *fp)
{
  double list[15] = {RESTART_V4, disp,     (double) held,     (double) stopped, stress,
                     elapsed,    work,     (double) captured, vlast[0],         vlast[1],
                     vlast[2],   vprev[0], vprev[1],          vprev[2],         (double) nset};
  int size = 15 * sizeof(double);
  if (comm->me == 0) {
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 15, fp);
  }
}

void FixCDSPHLoad::restart(char *buf)
{
  auto list = (double *) buf;
  const int v4 = (list[0] == RESTART_V4);
  const int v3 = v4 || (list[0] == RESTART_V3);
  const int v2 = v3 || (list[0] == RESTART_V2);
  if (v2) list++;
  disp = list[0];
  held = (int) list[1];
  stopped = (int) list[2];
  stress = list[3];
  elapsed = list[4];
  work = v2 ? list[5] : 0.0;
  // a restart written before the forces were captured, or by a velocity/servo fix of this ID,
  // leaves them to be captured at the next set-up
  captured = (v3 && mode == 2) ? (int) list[6] : 0;
  // earlier records lack the last two velocities: the first set-up after them is not stepped back
  if (v4) {
    for (int k = 0; k < 3; k++) {
      vlast[k] = list[7 + k];
      vprev[k] = list[10 + k];
    }
    nset = (int) list[13];
  }
}
