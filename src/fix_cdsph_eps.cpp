/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix cdsph/eps, explicit particle search (paper Sec. 2.4)

   fix ID group cdsph/eps action contour [contour ...] [radius R] [at setup|T] [region ID]

   action   dp                 covered intact rock particles become DPs (flaws, joints)
            type T [rho0 R]    covered rock particles take type T (bedding, weak layer); with
                               rho0, also d_rho0 and rho = R
            water T P          covered rock particles become water of type T at pressure P
                               (cave, flaws): rho from the Tait EOS of pair sph/fluid-lj for T,
                               deviatoric stress zeroed
            delete             covered rock particles are deleted (excavation)
   contour  segment x1 y1 x2 y2            particles within R of the segment
            polyline N x1 y1 ... xN yN     within R of the broken line
            circle xc yc r                 within R of the circle line
            arc xc yc r a1 a2              within R of the arc from a1 to a2 (deg, counterclockwise)
            disc xc yc r                   inside the disc (R not used)
            polygon N x1 y1 ... xN yN      inside the polygon (even-odd rule; R not used)
            layers dip s t x0 y0           bands of thickness t around the lines at dip angle dip
                                           (deg, from +x counterclockwise) through (x0, y0) and
                                           every s (perpendicular spacing) on both sides
   The paper lays search points with radius R_s = h evenly along the contours; the contours here
   are the limit of dense search points (a particle is covered when its distance to the contour
   is <= R_s). Contours live in the xy plane; in 3D they are extruded along z.
   Candidates are the group's rock particles (phase ROCK or DP) inside the region if given; water
   and boundary particles are never touched. 'at setup' (default) acts once, before the first
   run's neighbour build; 'at T' acts at the first step whose time reaches T (s). Either acts once
   in the whole run history (the flag is kept in restart files).
   Global vector: particles touched by the action, total then per contour (a particle covered by
   several contours counts for the first).
------------------------------------------------------------------------- */

#include "fix_cdsph_eps.h"

#include "atom.h"
#include "atom_vec.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "neighbor.h"
#include "pair.h"
#include "pair_sph_fluid_lj.h"
#include "pair_sph_rock_damage.h"
#include "region.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace CDSPH;
using MathConst::DEG2RAD;
using MathConst::MY_PI;

enum { DP_A, TYPE_A, WATER_A, DELETE_A };
enum { SETUP_W, TIME_W };
enum { SEGMENT, POLYLINE, CIRCLE, ARC, DISC, POLYGON, LAYERS };

static const char *action_name(int a)
{
  return a == DP_A ? "dp" : (a == TYPE_A ? "type" : (a == WATER_A ? "water" : "delete"));
}

/* ---------------------------------------------------------------------- */

static double seg_dist2(double x, double y, double x1, double y1, double x2, double y2)
{
  const double ex = x2 - x1, ey = y2 - y1;
  const double l2 = ex * ex + ey * ey;
  double t = (l2 > 0.0) ? ((x - x1) * ex + (y - y1) * ey) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double dx = x - (x1 + t * ex), dy = y - (y1 + t * ey);
  return dx * dx + dy * dy;
}

bool FixCDSPHEPS::covers(const Contour &c, double x, double y, double rs)
{
  const double *p = c.p.data();
  const double rs2 = rs * rs;
  switch (c.kind) {
    case SEGMENT:
      return seg_dist2(x, y, p[0], p[1], p[2], p[3]) <= rs2;
    case POLYLINE: {
      const int n = (int) c.p.size() / 2;
      for (int k = 0; k + 1 < n; k++)
        if (seg_dist2(x, y, p[2 * k], p[2 * k + 1], p[2 * k + 2], p[2 * k + 3]) <= rs2) return true;
      return false;
    }
    case CIRCLE: {
      const double d = sqrt((x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]));
      return fabs(d - p[2]) <= rs;
    }
    case ARC: {
      const double dx = x - p[0], dy = y - p[1];
      const double d = sqrt(dx * dx + dy * dy);
      const double a1 = p[3] * DEG2RAD, a2 = p[4] * DEG2RAD;
      // angle of the point measured counterclockwise from a1, in [0, 2 pi)
      double a = atan2(dy, dx) - a1;
      a -= 2.0 * MY_PI * floor(a / (2.0 * MY_PI));
      double span = a2 - a1;
      span -= 2.0 * MY_PI * floor(span / (2.0 * MY_PI));
      if (span == 0.0) span = 2.0 * MY_PI;
      if (a <= span) return fabs(d - p[2]) <= rs;
      // beyond the ends: distance to the end points
      const double e1x = p[0] + p[2] * cos(a1), e1y = p[1] + p[2] * sin(a1);
      const double e2x = p[0] + p[2] * cos(a2), e2y = p[1] + p[2] * sin(a2);
      return (x - e1x) * (x - e1x) + (y - e1y) * (y - e1y) <= rs2 ||
          (x - e2x) * (x - e2x) + (y - e2y) * (y - e2y) <= rs2;
    }
    case DISC:
      return (x - p[0]) * (x - p[0]) + (y - p[1]) * (y - p[1]) <= p[2] * p[2];
    case POLYGON: {
      const int n = (int) c.p.size() / 2;
      bool in = false;
      for (int k = 0, l = n - 1; k < n; l = k++) {
        const double xk = p[2 * k], yk = p[2 * k + 1], xl = p[2 * l], yl = p[2 * l + 1];
        if ((yk > y) != (yl > y) && x < (xl - xk) * (y - yk) / (yl - yk) + xk) in = !in;
      }
      return in;
    }
    case LAYERS: {
      const double th = p[0] * DEG2RAD;
      const double d = -(x - p[3]) * sin(th) + (y - p[4]) * cos(th);
      const double dd = d - p[1] * floor(d / p[1] + 0.5);
      // a particle on a band's edge is inside: the 1e-9 of the spacing makes that independent
      // of the last bit of its coordinates (lattices whose rows fall on the edges gave other
      // bands on other processor grids: balance shift, tests/test_qys_balance.py)
      return fabs(dd) <= 0.5 * p[2] + 1.0e-9 * p[1];
    }
  }
  return false;
}

/* ---------------------------------------------------------------------- */

FixCDSPHEPS::FixCDSPHEPS(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), action(DP_A), newtype(0), pressure(0.0), newrho0(-1.0), radius(-1.0),
    when(SETUP_W), t_act(0.0), done(0), iregion_flag(0), region(nullptr), phase_index(-1),
    crack_index(-1), rho0_index(-1), s_index(-1), ds_index(-1), water_rho(0.0)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix cdsph/eps (action contour ...)", error);
  restart_global = 1;
  vector_flag = 1;
  global_freq = 1;
  extvector = 0;
  force_reneighbor = 1;
  next_reneighbor = -1;

  int iarg = 3;
  const std::string a = arg[iarg];
  if (a == "dp") {
    action = DP_A;
    iarg += 1;
  } else if (a == "delete") {
    action = DELETE_A;
    iarg += 1;
  } else if (a == "type") {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/eps type (T)", error);
    action = TYPE_A;
    newtype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    iarg += 2;
    if (iarg < narg && strcmp(arg[iarg], "rho0") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "fix cdsph/eps type T rho0 (density)", error);
      newrho0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (newrho0 <= 0.0)
        error->all(FLERR, "Fix cdsph/eps type {} rho0: expected a density > 0 (kg/m^3), got {}",
                   newtype, arg[iarg + 1]);
      iarg += 2;
    }
  } else if (a == "water") {
    if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix cdsph/eps water (T P)", error);
    action = WATER_A;
    newtype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    pressure = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    if (pressure < 0.0)
      error->all(FLERR, "Fix cdsph/eps water: expected a pressure >= 0 (Pa), got {}",
                 arg[iarg + 2]);
    iarg += 3;
  } else
    error->all(FLERR, "Fix cdsph/eps: unknown action '{}', expected dp, type, water or delete", a);
  if ((action == TYPE_A || action == WATER_A) && (newtype < 1 || newtype > atom->ntypes))
    error->all(FLERR, "Fix cdsph/eps {}: atom type {} is out of range 1-{}", action_name(action),
               newtype, atom->ntypes);

  // contours
  auto need = [&](int n, const char *what) {
    if (iarg + n + 1 > narg)
      utils::missing_cmd_args(FLERR, std::string("fix cdsph/eps ") + what, error);
  };
  auto nums = [&](Contour &c, int first, int n) {
    for (int k = 0; k < n; k++) c.p.push_back(utils::numeric(FLERR, arg[first + k], false, lmp));
  };
  while (iarg < narg) {
    const std::string k = arg[iarg];
    Contour c;
    c.name = k;
    if (k == "segment") {
      need(4, "segment (x1 y1 x2 y2)");
      c.kind = SEGMENT;
      nums(c, iarg + 1, 4);
      iarg += 5;
    } else if (k == "polyline" || k == "polygon") {
      need(1, (k + " (N x1 y1 ... xN yN)").c_str());
      const int n = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      const int nmin = (k == "polyline") ? 2 : 3;
      if (n < nmin)
        error->all(FLERR, "Fix cdsph/eps {}: expected at least {} points, got N = {}", k, nmin, n);
      // in 64 bits: a huge N must not wrap around to a small count
      if ((bigint) iarg + 2 + 2 * (bigint) n > (bigint) narg)
        error->all(FLERR,
                   "Fix cdsph/eps {}: N = {} points need {} coordinates, but only {} arguments "
                   "follow",
                   k, n, 2 * (bigint) n, narg - iarg - 2);
      c.kind = (k == "polyline") ? POLYLINE : POLYGON;
      nums(c, iarg + 2, 2 * n);
      iarg += 2 + 2 * n;
    } else if (k == "circle" || k == "disc") {
      need(3, (k + " (xc yc r)").c_str());
      c.kind = (k == "circle") ? CIRCLE : DISC;
      nums(c, iarg + 1, 3);
      if (c.p[2] <= 0.0)
        error->all(FLERR, "Fix cdsph/eps {}: radius must be > 0, got {}", k, arg[iarg + 3]);
      iarg += 4;
    } else if (k == "arc") {
      need(5, "arc (xc yc r a1 a2)");
      c.kind = ARC;
      nums(c, iarg + 1, 5);
      if (c.p[2] <= 0.0)
        error->all(FLERR, "Fix cdsph/eps arc: radius must be > 0, got {}", arg[iarg + 3]);
      iarg += 6;
    } else if (k == "layers") {
      need(5, "layers (dip spacing thickness x0 y0)");
      c.kind = LAYERS;
      nums(c, iarg + 1, 5);
      if (c.p[1] <= 0.0)
        error->all(FLERR, "Fix cdsph/eps layers: spacing must be > 0 (m), got {}", arg[iarg + 2]);
      if (c.p[2] <= 0.0 || c.p[2] > c.p[1])
        error->all(FLERR,
                   "Fix cdsph/eps layers: thickness must be > 0 and <= the spacing {} (m), got {}",
                   c.p[1], arg[iarg + 3]);
      iarg += 6;
    } else if (k == "radius") {
      need(1, "radius (R)");
      radius = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (radius <= 0.0)
        error->all(FLERR, "Fix cdsph/eps radius: expected a search radius > 0 (m), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (k == "at") {
      need(1, "at (setup or a time T)");
      if (strcmp(arg[iarg + 1], "setup") == 0)
        when = SETUP_W;
      else {
        when = TIME_W;
        t_act = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (t_act < 0.0)
          error->all(FLERR, "Fix cdsph/eps at: expected 'setup' or a time >= 0 (s), got {}",
                     arg[iarg + 1]);
      }
      iarg += 2;
    } else if (k == "region") {
      need(1, "region (ID)");
      idregion = arg[iarg + 1];
      if (!domain->get_region_by_id(idregion))
        error->all(FLERR, "Fix cdsph/eps region: region ID '{}' does not exist", idregion);
      iregion_flag = 1;
      iarg += 2;
    } else
      error->all(FLERR,
                 "Fix cdsph/eps: unknown contour or keyword '{}', expected segment, polyline, "
                 "circle, arc, disc, polygon, layers, radius, at or region",
                 k);
    if (k != "radius" && k != "at" && k != "region") contours.push_back(c);
  }
  if (contours.empty())
    error->all(FLERR,
               "Fix cdsph/eps: no contour given (segment, polyline, circle, arc, disc, "
               "polygon or layers)");
  size_vector = 1 + (int) contours.size();
  counts.assign(size_vector, 0.0);
}

FixCDSPHEPS::~FixCDSPHEPS() = default;

int FixCDSPHEPS::setmask()
{
  return PRE_EXCHANGE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixCDSPHEPS::init()
{
  require_si(FLERR, error, update->unit_style, "Fix cdsph/eps");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Fix cdsph/eps", 1);
  crack_index = find_custom_optional(atom, "crack", 1, 0, 0);
  rho0_index = find_custom_optional(atom, "rho0", 0, 0, 0);
  s_index = find_custom_optional(atom, "S", 0, 6, 0);
  ds_index = find_custom_optional(atom, "dS", 0, 6, 0);
  if (iregion_flag) {
    region = domain->get_region_by_id(idregion);
    if (!region) error->all(FLERR, "Fix cdsph/eps region: region ID '{}' does not exist", idregion);
  }
  if (action == WATER_A && !atom->rho_flag)
    error->all(FLERR, "Fix cdsph/eps water requires atom_style sph (per-atom rho)");

  // search radius: h of the rock (or water) pair style unless given
  auto rockp = dynamic_cast<PairSPHRockDamage *>(force->pair_match("^sph/rock-damage", 0));
  auto fluid = dynamic_cast<PairSPHFluidLJ *>(force->pair_match("^sph/fluid-lj", 0));
  if (radius < 0.0) {
    double hmax = rockp ? rockp->max_smoothing_length() : 0.0;
    if (hmax <= 0.0 && fluid) hmax = fluid->max_smoothing_length();
    if (hmax <= 0.0)
      error->all(FLERR,
                 "Fix cdsph/eps {}: give 'radius R': no pair style sph/rock-damage or "
                 "sph/fluid-lj with a smoothing length h to default to",
                 id);
    radius = hmax;
  }

  // density of the new water from the Tait EOS of pair sph/fluid-lj for its type
  if (action == WATER_A) {
    double r0 = 0.0, B = 0.0;
    if (!fluid || !fluid->water_type(newtype, r0, B))
      error->all(FLERR,
                 "Fix cdsph/eps water: type {} needs rho0 and c0 from a pair_coeff of pair "
                 "style sph/fluid-lj",
                 newtype);
    water_rho = tait_density(pressure, r0, B);
  }
}

/* ---------------------------------------------------------------------- */

double FixCDSPHEPS::now() const
{
  return update->atime + (double) (update->ntimestep - update->atimestep) * update->dt;
}

void FixCDSPHEPS::setup_pre_exchange()
{
  if (done) return;
  if (when == SETUP_W || now() >= t_act - 1.0e-6 * update->dt) act();
}

void FixCDSPHEPS::end_of_step()
{
  // the step whose time first reaches t_act: act in its successor's pre_exchange (a rebuild)
  if (done || when != TIME_W) return;
  if (now() + update->dt >= t_act - 1.0e-6 * update->dt) next_reneighbor = update->ntimestep + 1;
}

void FixCDSPHEPS::pre_exchange()
{
  if (done || next_reneighbor != update->ntimestep) return;
  act();
}

/* ---------------------------------------------------------------------- */

void FixCDSPHEPS::act()
{
  done = 1;
  next_reneighbor = -1;
  double **x = atom->x;
  int *mask = atom->mask;
  int *type = atom->type;
  int *phase = atom->ivector[phase_index];
  int nlocal = atom->nlocal;
  const int nc = (int) contours.size();
  std::vector<double> local(nc + 1, 0.0);
  if (region) region->prematch();

  std::vector<int> mark(nlocal, 0);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (phase[i] != ROCK && phase[i] != DP) continue;
    if (action == DP_A && phase[i] != ROCK) continue;
    if (region && !region->match(x[i][0], x[i][1], x[i][2])) continue;
    for (int k = 0; k < nc; k++)
      if (covers(contours[k], x[i][0], x[i][1], radius)) {
        mark[i] = 1;
        local[k + 1] += 1.0;
        local[0] += 1.0;
        break;
      }
  }

  for (int i = 0; i < nlocal; i++) {
    if (!mark[i]) continue;
    if (action == DP_A)
      phase[i] = DP;
    else if (action == TYPE_A) {
      type[i] = newtype;
      if (newrho0 > 0.0) {
        if (rho0_index >= 0) atom->dvector[rho0_index][i] = newrho0;
        if (atom->rho_flag) atom->rho[i] = newrho0;
      }
    } else if (action == WATER_A) {
      type[i] = newtype;
      phase[i] = WATER;
      atom->rho[i] = water_rho;
      if (atom->drho) atom->drho[i] = 0.0;
      if (crack_index >= 0) atom->ivector[crack_index][i] = 0;
      for (int idx : {s_index, ds_index})
        if (idx >= 0)
          for (int k = 0; k < 6; k++) atom->darray[idx][i][k] = 0.0;
    }
  }

  if (action == DELETE_A) {
    AtomVec *avec = atom->avec;
    int i = 0;
    while (i < nlocal) {
      if (mark[i]) {
        avec->copy(nlocal - 1, i, 1);
        mark[i] = mark[nlocal - 1];
        nlocal--;
      } else
        i++;
    }
    atom->nlocal = nlocal;
    bigint nblocal = atom->nlocal;
    MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (atom->map_style != Atom::MAP_NONE) {
      atom->nghost = 0;
      atom->map_init();
      atom->map_set();
    }
  }

  MPI_Allreduce(local.data(), counts.data(), nc + 1, MPI_DOUBLE, MPI_SUM, world);

  // report, and warn about contours outside the box or selecting nothing
  if (comm->me == 0) {
    std::string msg =
        fmt::format("  fix cdsph/eps {} ({}, R_s = {:.6g} m) at t = {:.6g} s: {} particles", id,
                    action_name(action), radius, now(), (bigint) counts[0]);
    for (int k = 0; k < nc; k++)
      msg += fmt::format("{} {} {}", k ? "," : " (", contours[k].name, (bigint) counts[k + 1]);
    utils::logmesg(lmp, msg + ")\n");
    const double *lo = domain->boxlo, *hi = domain->boxhi;
    for (int k = 0; k < nc; k++) {
      const Contour &c = contours[k];
      if (c.kind != LAYERS) {
        double xmin, xmax, ymin, ymax;
        if (c.kind == CIRCLE || c.kind == ARC || c.kind == DISC) {
          xmin = c.p[0] - c.p[2];
          xmax = c.p[0] + c.p[2];
          ymin = c.p[1] - c.p[2];
          ymax = c.p[1] + c.p[2];
        } else {
          xmin = xmax = c.p[0];
          ymin = ymax = c.p[1];
          for (size_t m = 0; m + 1 < c.p.size(); m += 2) {
            xmin = MIN(xmin, c.p[m]);
            xmax = MAX(xmax, c.p[m]);
            ymin = MIN(ymin, c.p[m + 1]);
            ymax = MAX(ymax, c.p[m + 1]);
          }
        }
        if (xmax + radius < lo[0] || xmin - radius > hi[0] || ymax + radius < lo[1] ||
            ymin - radius > hi[1])
          error->warning(FLERR, "Fix cdsph/eps {}: contour {} ({}) lies outside the simulation box",
                         id, k + 1, c.name);
      }
      if (counts[k + 1] == 0.0)
        error->warning(FLERR,
                       "Fix cdsph/eps {}: contour {} ({}) selected no particle (0 of the "
                       "group's rock particles)",
                       id, k + 1, c.name);
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixCDSPHEPS::compute_vector(int n)
{
  return counts[n];
}

void FixCDSPHEPS::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    int size = 2 * sizeof(double);
    double list[2] = {(double) done, counts[0]};
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixCDSPHEPS::restart(char *buf)
{
  auto list = (double *) buf;
  done = (int) list[0];
  counts[0] = list[1];
}
