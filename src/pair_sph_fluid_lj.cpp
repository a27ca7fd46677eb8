/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: pair style sph/fluid-lj, weakly compressible SPH water.

   Water-water and water-wall terms of the paper's Eqs. 2-3:
     continuity   drho_a/dt = sum_b m_b v_ab . grad_a W_ab + delta h c0 D_a
     delta-SPH    D_a = sum_b 2 (rho_b - rho_a - rho^H_ba) (x_ba . grad_a W_ab) / r^2 m_b / rho_b
                  (Molteni & Colagrossi 2009; the hydrostatic part rho^H_ba, from the Tait EOS
                   and the gravity of fix gravity, is taken out as in Fourtakas et al. 2019)
     momentum     dv_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad_a W_ab
                            + sum_b m_b (mu_a + mu_b) / (rho_a rho_b) (x_ab . grad_a W_ab)
                              / (r^2 + 0.01 h^2) v_ab                          (Morris et al. 1997)
     EOS          P = c0^2 rho0 / 7 ((rho/rho0)^7 - 1)                         (Tait, gamma 7)
     Pi_ab        (-alpha cbar mu_ab + beta mu_ab^2) / rhobar, mu_ab = h v_ab.x_ab / (r^2 + 0.01 h^2)
                  when v_ab.x_ab < 0                                          (Monaghan 1992)
     repulsion    water-wall: dv_a/dt += chi [(r0/r)^12 - (r0/r)^4] x_ab / r^2 for r < r0 (paper
                  Eq. 18, Monaghan 1994), equal and opposite on the wall
     XSPH         dx_a/dt = v_a + eps sum_b m_b / rhobar_ab (v_b - v_a) W_ab  (Monaghan 1989)
                  (1/rhobar is the mean of 1/rho_a and 1/rho_b in both)
   Walls (phase BOUNDARY) follow Adami, Hu & Adams (2012): each step a wall particle w takes
     P_w = max(0, [sum_f P_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf),
   rho_w from the inverse Tait EOS, a fixed volume V0 = m/rho0 (so its mass in the sums is
   rho_w V0), and for the laminar viscosity the no-slip velocity -sum_f v_f W_wf / sum_f W_wf.
   Water-solid coupling (paper Sec. 2.3): intact rock particles (IPs, phase ROCK) enter the same
   pressure terms as walls (Eqs. 16-17): their pressure P_s is the one they take from the water
   around them (the extrapolation above; the paper: "mainly contributed by the pressure of the
   surrounding fluid particles"), their mass rho_s V0 with V0 = m/d_rho0, their velocity their own
   (no-slip velocity 2 v_s - Shepard(v_f)). The force on the water is returned, equal and opposite,
   to the IP; the IP's density is left to its own continuity (pair sph/rock-damage). DPs (phase DP)
   are repulsive particles for the water (Eq. 18 only, the paper's choice) or, with 'dp pressure',
   coupled like IPs. Walls (BOUNDARY) take the same treatment with v_s = 0 (or their velocity).
------------------------------------------------------------------------- */

#include "pair_sph_fluid_lj.h"

#include "atom.h"
#include "cdsph_checks.h"
#include "cdsph_coupling.h"
#include "cdsph_fluid_terms.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <type_traits>

using namespace LAMMPS_NS;
using namespace CDSPH;

static constexpr double UNSET = -1.0;
enum { COMM_XSPH, COMM_WALLSUM, COMM_WALLSTATE, COMM_WALLCHECK, COMM_MEMBER };

/* ---------------------------------------------------------------------- */

PairSPHFluidLJ::PairSPHFluidLJ(LAMMPS *lmp) : Pair(lmp)
{
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR, "Pair style sph/fluid-lj requires atom_style sph (per-atom rho, drho, vest)");

  restartinfo = 1;
  // under pair hybrid, no list trimmed at one cutoff (pair_modify neigh/trim no): LAMMPS' trim
  // keeps every pair within the style's longest type-pair cutoff, which with particles of several
  // spacings gave the fine ones ten times the pairs they have (docs/speed_accuracy.md, section 7);
  // the lists LAMMPS builds per type pair hold what each type pair needs
  trim_flag = 0;
  single_enable = 0;
  kernel = CUBIC;
  delta = 0.1;
  hydro_flag = 1;
  gptr = nullptr;
  gravity_mode = 0;
  gexp[0] = gexp[1] = gexp[2] = 0.0;
  xsph_eps = 0.0;
  noslip = 1;
  ip_mode = 1;
  dp_mode = DP_REPULSION;
  dprange = 1.0;
  rho0_index = -1;
  rho0 = c0 = B = mu = nullptr;
  typeset = nullptr;
  h = alpha = beta = cut = nullptr;
  ihsq = wfac = gfac = eta2 = avc = avb = musum = dfac = r0sq = nullptr;
  chi = r0 = chi_set = r0_set = nullptr;
  phase_index = -1;
  nmax = 0;
  slot = nullptr;
  nw = nwmax = 0;
  member_build = -1;
  pres = nullptr;
  pk = nullptr;
  acc = nullptr;
  xsph = wsum = wvel = nullptr;
  commflag = COMM_XSPH;
  uniform_type = -1;
  dt_limit = {0.0, 0.0, ""};
  comm_forward = 5;
  comm_reverse = 8;    // 8: setup()'s wall check; 6: the wall sums; 3: XSPH
}

/* ---------------------------------------------------------------------- */

PairSPHFluidLJ::~PairSPHFluidLJ()
{
  memory->destroy(slot);
  memory->destroy(pres);
  memory->destroy(pk);
  memory->destroy(acc);
  memory->destroy(xsph);
  memory->destroy(wsum);
  memory->destroy(wvel);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(rho0);
    memory->destroy(c0);
    memory->destroy(B);
    memory->destroy(mu);
    memory->destroy(typeset);
    memory->destroy(h);
    memory->destroy(alpha);
    memory->destroy(beta);
    memory->destroy(cut);
    memory->destroy(ihsq);
    memory->destroy(wfac);
    memory->destroy(gfac);
    memory->destroy(eta2);
    memory->destroy(avc);
    memory->destroy(avb);
    memory->destroy(musum);
    memory->destroy(chi);
    memory->destroy(r0);
    memory->destroy(r0sq);
    memory->destroy(chi_set);
    memory->destroy(r0_set);
    memory->destroy(dfac);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::grow(int n)
{
  nmax = n;
  memory->destroy(slot);
  memory->destroy(xsph);
  memory->create(slot, nmax, "sph/fluid-lj:slot");
  if (xsph_eps > 0.0) memory->create(xsph, nmax, 3, "sph/fluid-lj:xsph");    // else never read
}

// the compact arrays for n members (an eighth more, so that a few more at the next build fit);
// nothing in them outlives a force call
void PairSPHFluidLJ::grow_members(int n)
{
  nwmax = n + n / 8 + 16;
  memory->destroy(pres);
  memory->destroy(pk);
  memory->destroy(acc);
  memory->destroy(wsum);
  memory->destroy(wvel);
  memory->create(pres, nwmax, "sph/fluid-lj:pres");
  memory->create(pk, nwmax, "sph/fluid-lj:pk");
  memory->create(acc, nwmax, "sph/fluid-lj:acc");
  memory->create(wsum, nwmax, 6, "sph/fluid-lj:wsum");
  memory->create(wvel, nwmax, 3, "sph/fluid-lj:wvel");
}

/* ----------------------------------------------------------------------
   the members: every atom of a pair of the neighbour list (the list holds the pairs of type pairs
   with pair coefficients of this style), agreed between the ranks (an owner is a member when
   one of its ghost images is, and then every image is), so that the reverse-communicated sums
   and the forward-communicated wall state land on members. Called after every neighbour build
   (ago 0, also in setup_minimal, which rerun calls per snapshot and which resets ncalls).
------------------------------------------------------------------------- */

void PairSPHFluidLJ::build_members()
{
  member_build = neighbor->ncalls;
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nmax || (xsph_eps > 0.0 && !xsph)) grow(MAX(atom->nmax, nmax));
  for (int i = 0; i < nall; i++) slot[i] = 0;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // and the solid-fluid pairs for the wall sums: all non-water/water pairs are kept and the roles
  // checked at use, because fracture turns IPs into DPs between builds (fix cdsph/eps changes
  // phases only with a rebuild)
  const int *phase = atom->ivector[phase_index];
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  wpairs.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int pi = phase[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    if (jnum > 0) slot[i] = 1;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int pj = phase[j];
      slot[j] = 1;
      if (pi != WATER && pj == WATER) {
        wpairs.push_back(i);
        wpairs.push_back(j);
      } else if (pi == WATER && pj != WATER && (newton_pair || j < nlocal)) {
        wpairs.push_back(j);
        wpairs.push_back(i);
      }
    }
  }
  commflag = COMM_MEMBER;
  comm->reverse_comm(this, 1);
  comm->forward_comm(this, 1);
  members.clear();
  for (int i = 0; i < nall; i++) {
    if (slot[i]) {
      slot[i] = (int) members.size();
      members.push_back(i);
    } else
      slot[i] = -1;
  }
  nw = (int) members.size();
  if (nw > nwmax) grow_members(nw);
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  if (neighbor->ago == 0 || member_build != neighbor->ncalls) build_members();

  // pressure once per member (local and ghost: ghost rho arrives with atom_style sph comm)
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  double **vv = atom->vest;
  // any solid here, member or not (wall_state gives every wall its density): the first will do
  int nwall = 0;
  for (int i = 0; i < nall && !nwall; i++)
    if (role_of(phase[i]) == SOLID_R) nwall = 1;
  for (int k = 0; k < nw; k++) {
    const int i = members[k];
    const int t = type[i];
    PairAtom &a = pk[k];
    a.m = rmass ? rmass[i] : mass[t];
    a.v[0] = vv[i][0];
    a.v[1] = vv[i][1];
    a.v[2] = vv[i][2];
    a.type = t;
    a.role = role_of(phase[i]);
    if (a.role != WATER_R) {
      // solids: state from the water around them (wall_state); safe values otherwise
      pres[k] = 0.0;
      a.rho = typeset[t] ? rho0[t] : 1.0;
      a.irho = 1.0 / a.rho;
      a.prho2 = 0.0;
      a.hrho = 0.0;
      continue;
    }
    a.rho = rho[i];
    a.irho = 1.0 / rho[i];
    pres[k] = tait_pressure(rho[i], rho0[t], B[t]);
    a.prho2 = pres[k] * a.irho * a.irho;
    a.hrho = tait_hydrostatic_slope(rho[i], rho0[t], B[t], pres[k]);
  }

  // wall pressure, density and no-slip velocity extrapolated from the fluid (Adami et al. 2012)
  int anywall;
  MPI_Allreduce(&nwall, &anywall, 1, MPI_INT, MPI_MAX, world);
  if (anywall) {
    const double gzero[3] = {0.0, 0.0, 0.0};
    const double *g = gptr ? gptr : gzero;
    if (kernel == WENDLAND)
      wall_state<WENDLAND>(g);
    else
      wall_state<CUBIC>(g);
  }

  const int xs = xsph_eps > 0.0;
  if (xs)
    for (int i = 0; i < nall; i++) xsph[i][0] = xsph[i][1] = xsph[i][2] = 0.0;

  const int dl = delta > 0.0;
  const int hy = hydro_flag && gptr;
  const int d3 = domain->dimension == 3;
  // template arguments: kernel, delta-SPH (0 off, 1 on, 2 with hydrostatic part removed),
  // one set of pair constants for all type pairs, dimension
  if (uniform_type < 0) find_uniform();
  const int uni = uniform_type > 0;
  const int dmode = !dl ? 0 : (!hy ? 1 : 2);
  with_kernel(kernel, [&](auto k) {
    constexpr int K = decltype(k)::value;
    auto by_dim = [&](auto dc) {
      constexpr int D = decltype(dc)::value;
      if (d3)
        uni ? eval<K, D, 1, 3>() : eval<K, D, 0, 3>();
      else
        uni ? eval<K, D, 1, 2>() : eval<K, D, 0, 2>();
    };
    if (dmode == 0)
      by_dim(std::integral_constant<int, 0>{});
    else if (dmode == 1)
      by_dim(std::integral_constant<int, 1>{});
    else
      by_dim(std::integral_constant<int, 2>{});
  });

  if (xs && force->newton_pair) {
    commflag = COMM_XSPH;
    comm->reverse_comm(this, 3);
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   uniform_type = a type whose pair constants every set type pair shares, else 0
------------------------------------------------------------------------- */

void PairSPHFluidLJ::find_uniform()
{
  const int n = atom->ntypes;
  int t0 = 0;
  for (int i = 1; i <= n && !t0; i++)
    if (setflag[i][i]) t0 = i;
  int same = t0 > 0;
  for (int i = 1; i <= n && same; i++)
    for (int j = i; j <= n && same; j++) {
      if (!setflag[i][j] && !mixable(setflag, mix_flag == ARITHMETIC, i, j)) continue;
      double **tab[] = {cutsq, ihsq, gfac, eta2, avc, avb, musum, dfac, wfac, chi, r0sq};
      for (auto t : tab)
        if (t[i][j] != t[t0][t0]) same = 0;
    }
  uniform_type = same ? t0 : 0;
}

/* ----------------------------------------------------------------------
   Shepard sums over fluid neighbours of each wall particle, then wall state
------------------------------------------------------------------------- */

template <int KERNEL> void PairSPHFluidLJ::wall_state(const double *g)
{
  double **x = atom->x;
  double **v = atom->vest;
  double *rho = atom->rho;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  const double *rhoref = (rho0_index >= 0) ? atom->dvector[rho0_index] : nullptr;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  for (int s = 0; s < nw; s++)
    for (int k = 0; k < 6; k++) wsum[s][k] = 0.0;

  const int npair = (int) wpairs.size() / 2;
  const int *wp = wpairs.data();
  for (int n = 0; n < npair; n++) {
    const int w = wp[2 * n];
    const int f = wp[2 * n + 1];
    const int sw = slot[w], sf = slot[f];    // both members: the pair is in the list
    if (pk[sw].role != SOLID_R || pk[sf].role != WATER_R) continue;
    const double dx = x[w][0] - x[f][0];
    const double dy = x[w][1] - x[f][1];
    const double dz = x[w][2] - x[f][2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const int wt = type[w], ft = type[f];
    if (rsq >= cutsq[wt][ft]) continue;
    double ww, dw;
    shape_q<KERNEL>(sqrt(rsq * ihsq[wt][ft]), ww, dw);
    shepard_add(wsum[sw], ww, pres[sf], rho[f], g[0] * dx + g[1] * dy + g[2] * dz, v[f]);
  }

  if (newton_pair) {
    commflag = COMM_WALLSUM;
    comm->reverse_comm(this, 6);
  }

  // state of local solids; the kernel normalisation cancels in the Shepard ratios
  for (int i = 0; i < nlocal; i++) {
    const int s = slot[i];
    if (s < 0) {
      // no water in reach: empty sums, so the type's rho0 (solid_state), kept for output
      if (phase[i] == BOUNDARY && role_of(phase[i]) == SOLID_R) rho[i] = rho0[type[i]];
      continue;
    }
    if (pk[s].role != SOLID_R) {
      wvel[s][0] = wvel[s][1] = wvel[s][2] = 0.0;    // sent with the solids' state
      continue;
    }
    const int t = type[i];
    pres[s] = solid_state(wsum[s], v[i], rho0[t], B[t], pk[s].rho, wvel[s]);
    if (phase[i] == BOUNDARY) rho[i] = pk[s].rho;    // for output; walls are not integrated
  }
  commflag = COMM_WALLSTATE;
  comm->forward_comm(this, 5);

  // volume V0 = m / rho_ref: walls the type's rho0, rock its own reference density d_rho0
  for (int s = 0; s < nw; s++) {
    if (pk[s].role != SOLID_R) continue;
    const int i = members[s];
    const int t = type[i];
    const double rref = (phase[i] != BOUNDARY && rhoref && rhoref[i] > 0.0) ? rhoref[i] : rho0[t];
    pk[s].irho = 1.0 / pk[s].rho;
    pk[s].prho2 = pres[s] * pk[s].irho * pk[s].irho;
    pk[s].hrho = 0.0;
    pk[s].m = solid_mass(pk[s].m, pk[s].rho, rref);
  }
}

/* ----------------------------------------------------------------------
   what a particle of this phase is for the water: WATER_R, SOLID_R, REPEL_R or SKIP_R
------------------------------------------------------------------------- */

int PairSPHFluidLJ::role_of(int p) const
{
  return water_role(p, ip_mode != 0, dp_mode);
}

/* ----------------------------------------------------------------------
   the pair loop: what it keeps of particle i, the per-type-pair constants (one set for every
   pair with UNI, in registers; else the row of type i) and the loop-wide state
------------------------------------------------------------------------- */

struct PairSPHFluidLJ::WaterI {
  int role, type;
  double x, y, z, vx, vy, vz, m, rho, irho, prho2, hrho;
  const double *vl;    // velocity in the laminar term (solids: their no-slip velocity)
  double fx, fy, fz, drho, xsx, xsy, xsz;    // sums over j
};
struct PairSPHFluidLJ::TypeRow {
  const double *cutsq, *ihsq, *gfac, *eta2, *avc, *avb, *musum, *dfac, *wfac;
};
struct PairSPHFluidLJ::UniformConst {
  double cutsq, ihsq, gfac, eta2, avc, avb, musum, dfac, wfac;
};
template <int UNI> static inline double pick(double u, const double *row, int jtype)
{
  return UNI ? u : row[jtype];
}

struct PairSPHFluidLJ::Loop {
  const dbl3 *x, *v;
  const int *slot;
  const PairAtom *pk;
  PairAcc *acc;
  double **wvel, **xsph, **r0sq, **chi;
  double xsph_eps, gx, gy, gz;
  double dpr2;    // (dprange)^2: the water-DP range r0^2 x dpr2 (1: the pair's r0, bit for bit)
  int xs, noslip, newton_pair, nlocal;
};

template <int KERNEL, int DELTA, int UNI, int DIM> void PairSPHFluidLJ::eval()
{
  Loop L;
  L.x = (dbl3 *) atom->x[0];
  L.v = (dbl3 *) atom->vest[0];
  L.slot = this->slot;
  L.pk = this->pk;
  L.acc = this->acc;
  L.wvel = this->wvel;
  L.xsph = this->xsph;
  L.r0sq = this->r0sq;
  L.chi = this->chi;
  L.xsph_eps = this->xsph_eps;
  L.dpr2 = dprange * dprange;
  L.xs = xsph_eps > 0.0;
  L.noslip = this->noslip;
  L.newton_pair = force->newton_pair;
  L.nlocal = atom->nlocal;
  L.gx = (DELTA == 2) ? gptr[0] : 0.0;
  L.gy = (DELTA == 2) ? gptr[1] : 0.0;
  L.gz = (DELTA == 2 && DIM == 3) ? gptr[2] : 0.0;
  const dbl3 *_noalias const x = L.x;
  const dbl3 *_noalias const v = L.v;
  const int *_noalias const slot = L.slot;
  const PairAtom *_noalias const pk = L.pk;
  PairAcc *_noalias const acc = L.acc;

  // one set of pair constants for every type pair (the usual case): keep them in registers
  const int tu = UNI ? uniform_type : 0;    // row 0 is zero-filled at allocation
  const UniformConst u = {cutsq[tu][tu], ihsq[tu][tu],  gfac[tu][tu], eta2[tu][tu], avc[tu][tu],
                          avb[tu][tu],   musum[tu][tu], dfac[tu][tu], wfac[tu][tu]};
  const int nlocal = L.nlocal;
  const int nall = nlocal + atom->nghost;
  for (int s = 0; s < nw; s++) acc[s].f[0] = acc[s].f[1] = acc[s].f[2] = acc[s].drho = 0.0;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int si = slot[i];
    if (si < 0) continue;    // no pair in the list
    WaterI I;
    I.role = pk[si].role;
    if (I.role == SKIP_R) continue;
    I.type = pk[si].type;
    I.x = x[i].x, I.y = x[i].y, I.z = (DIM == 3) ? x[i].z : 0.0;
    I.vx = v[i].x, I.vy = v[i].y, I.vz = (DIM == 3) ? v[i].z : 0.0;
    I.m = pk[si].m;
    I.rho = pk[si].rho;
    I.irho = pk[si].irho;
    I.prho2 = pk[si].prho2;
    I.vl = (I.role == SOLID_R) ? L.wvel[si] : &v[i].x;
    I.hrho = pk[si].hrho;
    I.fx = I.fy = I.fz = I.drho = 0.0;
    I.xsx = I.xsy = I.xsz = 0.0;
    const int it = I.type;
    const TypeRow row = {cutsq[it], ihsq[it],  gfac[it], eta2[it], avc[it],
                         avb[it],   musum[it], dfac[it], wfac[it]};

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      // distance from LAMMPS' x first: a quarter of the listed pairs are in the skin only
      const double d[3] = {I.x - x[j].x, I.y - x[j].y, (DIM == 3) ? I.z - x[j].z : 0.0};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (UNI && rsq >= u.cutsq) continue;
      const int sj = slot[j];    // a member: the pair is in the list
      const PairAtom &aj = pk[sj];
      const int rj = aj.role;
      if (rj == SKIP_R) continue;
      if (I.role != WATER_R && rj != WATER_R) continue;    // solid-solid: other pair styles
      if (!UNI && rsq >= row.cutsq[aj.type]) continue;
      if (I.role == REPEL_R || rj == REPEL_R)
        repel_pair<DIM>(L, I, i, j, sj, d, rsq);
      else
        sph_pair<KERNEL, DELTA, UNI, DIM>(L, I, i, j, sj, d, rsq, u, row);
    }
    PairAcc &ci = acc[si];
    ci.f[0] += I.m * I.fx;
    ci.f[1] += I.m * I.fy;
    if (DIM == 3) ci.f[2] += I.m * I.fz;
    ci.drho += I.drho;
    if (L.xs) {
      L.xsph[i][0] += I.xsx;
      L.xsph[i][1] += I.xsy;
      L.xsph[i][2] += I.xsz;
    }
  }

  dbl3 *_noalias const f = (dbl3 *) atom->f[0];
  double *drho = atom->drho;
  const int nsum = L.newton_pair ? nall : nlocal;
  for (int s = 0; s < nw; s++) {
    const int i = members[s];
    if (i >= nsum) break;    // members are in atom order
    f[i].x += acc[s].f[0];
    f[i].y += acc[s].f[1];
    f[i].z += acc[s].f[2];
    drho[i] += acc[s].drho;
  }
}

/* ----------------------------------------------------------------------
   water-DP (paper Eq. 18): the water particle's acceleration chi [(r0/r)^12 - (r0/r)^4] x / r^2
   for r < r0, equal and opposite force on the DP; nothing else. With 'dprange F' the range is
   F r0 (F = 1: exactly the pair's r0, since r0^2 x 1.0 is r0^2)
------------------------------------------------------------------------- */

template <int DIM>
inline void PairSPHFluidLJ::repel_pair(const Loop &L, WaterI &I, int i, int j, int sj,
                                       const double *d, double rsq)
{
  const int it = I.type, jt = L.pk[sj].type;
  const double r0sq_dp = L.r0sq[it][jt] * L.dpr2;
  if (!(rsq < r0sq_dp && rsq > 0.0)) return;
  const double fw =
      eq18_repulsion(r0sq_dp, rsq, ((I.role == WATER_R) ? I.m : L.pk[sj].m) * L.chi[it][jt]);
  I.fx += fw * d[0] / I.m;    // the loop multiplies fx by m_i
  I.fy += fw * d[1] / I.m;
  I.fz += fw * d[2] / I.m;
  if (L.newton_pair || j < L.nlocal) {
    PairAcc &cj = L.acc[sj];
    cj.f[0] -= fw * d[0];
    cj.f[1] -= fw * d[1];
    if (DIM == 3) cj.f[2] -= fw * d[2];
  }
  if (evflag)
    ev_tally_xyz(i, j, L.nlocal, L.newton_pair, 0.0, 0.0, fw * d[0], fw * d[1], fw * d[2], d[0],
                 d[1], d[2]);
}

/* ----------------------------------------------------------------------
   an SPH pair with water: pressure, viscosities, continuity, delta-SPH and XSPH
------------------------------------------------------------------------- */

template <int KERNEL, int DELTA, int UNI, int DIM>
inline void PairSPHFluidLJ::sph_pair(const Loop &L, WaterI &I, int i, int j, int sj,
                                     const double *d, double rsq, const UniformConst &u,
                                     const TypeRow &row)
{
  const PairAtom &aj = L.pk[sj];
  const int rj = aj.role, jtype = aj.type;
  double w, dwq;
  shape_in<KERNEL>(sqrt(rsq * pick<UNI>(u.ihsq, row.ihsq, jtype)), w, dwq);
  // grad_a W_ab = x_ab * F, F = (dW/dr)/r < 0
  const double F = pick<UNI>(u.gfac, row.gfac, jtype) * dwq;

  const double mj = aj.m;
  const double irhoj = aj.irho;
  const double dvx = I.vx - aj.v[0];
  const double dvy = I.vy - aj.v[1];
  const double dvz = (DIM == 3) ? I.vz - aj.v[2] : 0.0;
  const double vdotr = dvx * d[0] + dvy * d[1] + dvz * d[2];
  const double ir2 = 1.0 / (rsq + pick<UNI>(u.eta2, row.eta2, jtype));

  // pressure and Monaghan artificial viscosity (central), branch-free
  const double pterm =
      pressure_viscosity_term(I.prho2, aj.prho2, vdotr, ir2, pick<UNI>(u.avc, row.avc, jtype),
                              pick<UNI>(u.avb, row.avb, jtype), I.irho, irhoj);
  const double fc = -pterm * F;    // times m_i m_j x_ab
  // Morris laminar viscosity (along v_ab; walls use their no-slip velocity)
  const double fl = morris_factor(pick<UNI>(u.musum, row.musum, jtype), I.irho, irhoj, F, rsq, ir2);
  double lv[3] = {dvx, dvy, dvz};
  double fr = fc;
  double frw;
  if ((I.role == SOLID_R || rj == SOLID_R) && wall_terms<DIM>(L, I, sj, rsq, lv, frw)) fr += frw;
  const double fx = fr * d[0] + fl * lv[0];
  const double fy = fr * d[1] + fl * lv[1];
  const double fz = fr * d[2] + fl * lv[2];
  const double mimj = I.m * mj;
  I.fx += mj * fx;
  I.fy += mj * fy;
  I.fz += mj * fz;

  // continuity of the water (solids keep their own density: walls extrapolated, rock from
  // pair sph/rock-damage)
  const double vgw = vdotr * F;
  double drho_i = (I.role == WATER_R) ? mj * vgw : 0.0;
  double drho_j = (rj == WATER_R) ? I.m * vgw : 0.0;

  // delta-SPH density diffusion between water particles
  if (DELTA && I.role == WATER_R && rj == WATER_R) {
    double drh = aj.rho - I.rho;    // rho_b - rho_a
    // hydrostatic part rho^H_ba for the step dP = rho0 g . x_ba, to first order in
    // dP/(B + P) ~ rho0 g 2h / B ~ 1e-3 (error ~1e-7 of the difference), with d rho/d P of the
    // Tait EOS averaged over a and b so that the term is antisymmetric: the pair gives the
    // same result from either side, on any rank
    if (DELTA == 2) drh -= 0.5 * (I.hrho + aj.hrho) * (L.gx * d[0] + L.gy * d[1] + L.gz * d[2]);
    const double dcoef = delta_density(pick<UNI>(u.dfac, row.dfac, jtype), drh, F);
    drho_i += dcoef * mj * irhoj;
    drho_j -= dcoef * I.m * I.irho;
  }
  I.drho += drho_i;

  if (L.xs && I.role == WATER_R && rj == WATER_R) {
    const double wij =
        xsph_weight(pick<UNI>(u.wfac, row.wfac, jtype), w, L.xsph_eps, I.irho, irhoj);
    I.xsx -= mj * wij * dvx;
    I.xsy -= mj * wij * dvy;
    I.xsz -= mj * wij * dvz;
    if (L.newton_pair || j < L.nlocal) {
      L.xsph[j][0] += I.m * wij * dvx;
      L.xsph[j][1] += I.m * wij * dvy;
      if (DIM == 3) L.xsph[j][2] += I.m * wij * dvz;
    }
  }

  if (L.newton_pair || j < L.nlocal) {
    PairAcc &cj = L.acc[sj];
    cj.f[0] -= mimj * fx;
    cj.f[1] -= mimj * fy;
    if (DIM == 3) cj.f[2] -= mimj * fz;
    cj.drho += drho_j;
  }
  if (evflag)
    ev_tally_xyz(i, j, L.nlocal, L.newton_pair, 0.0, 0.0, mimj * fx, mimj * fy, mimj * fz, d[0],
                 d[1], d[2]);
}

/* ----------------------------------------------------------------------
   a water-solid pair: the laminar term with the solid's no-slip velocity (free slip: none) and
   the water-wall repulsion (paper Eq. 18), a safety net for splashes that reach a wall with too
   few neighbours for the extrapolated wall pressure; true when the repulsion acts, with its part
   of the radial factor in frw
------------------------------------------------------------------------- */

template <int DIM>
inline bool PairSPHFluidLJ::wall_terms(const Loop &L, const WaterI &I, int sj, double rsq,
                                       double *lv, double &frw)
{
  const PairAtom &aj = L.pk[sj];
  if (L.noslip) {
    const double *vlj = (aj.role == SOLID_R) ? L.wvel[sj] : aj.v;
    lv[0] = I.vl[0] - vlj[0];
    lv[1] = I.vl[1] - vlj[1];
    lv[2] = (DIM == 3) ? I.vl[2] - vlj[2] : 0.0;
  } else
    lv[0] = lv[1] = lv[2] = 0.0;    // free slip: no viscous stress from walls (Adami et al. 2012)
  const int it = I.type, jt = aj.type;
  if (!(rsq < L.r0sq[it][jt] && rsq > 0.0)) return false;
  const double flj = eq18_repulsion(L.r0sq[it][jt], rsq, L.chi[it][jt]);
  frw = flj / ((I.role == WATER_R) ? aj.m : I.m);    // the loop multiplies by m_i m_j
  return true;
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(rho0, n + 1, "pair:rho0");
  memory->create(c0, n + 1, "pair:c0");
  memory->create(B, n + 1, "pair:B");
  memory->create(mu, n + 1, "pair:mu");
  memory->create(typeset, n + 1, "pair:typeset");
  for (int i = 0; i <= n; i++) {
    rho0[i] = c0[i] = B[i] = mu[i] = UNSET;
    typeset[i] = 0;
  }
  memory->create(h, n + 1, n + 1, "pair:h");
  memory->create(alpha, n + 1, n + 1, "pair:alpha");
  memory->create(beta, n + 1, n + 1, "pair:beta");
  memory->create(cut, n + 1, n + 1, "pair:cut");
  memory->create(ihsq, n + 1, n + 1, "pair:ihsq");
  memory->create(wfac, n + 1, n + 1, "pair:wfac");
  memory->create(gfac, n + 1, n + 1, "pair:gfac");
  memory->create(eta2, n + 1, n + 1, "pair:eta2");
  memory->create(avc, n + 1, n + 1, "pair:avc");
  memory->create(avb, n + 1, n + 1, "pair:avb");
  memory->create(musum, n + 1, n + 1, "pair:musum");
  memory->create(dfac, n + 1, n + 1, "pair:dfac");
  memory->create(chi, n + 1, n + 1, "pair:chi");
  memory->create(r0, n + 1, n + 1, "pair:r0");
  memory->create(r0sq, n + 1, n + 1, "pair:r0sq");
  memory->create(chi_set, n + 1, n + 1, "pair:chi_set");
  memory->create(r0_set, n + 1, n + 1, "pair:r0_set");
  for (double **t : {h, alpha, beta, cut, cutsq, ihsq, wfac, gfac, eta2, avc, avb, musum, dfac, chi,
                     r0, r0sq, chi_set, r0_set})
    for (int i = 0; i <= n; i++)
      for (int j = 0; j <= n; j++) t[i][j] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style sph/fluid-lj [kernel cubic|wendland] [delta D] [hydro yes|no] [xsph eps]
                           [gravity fix|none|gx gy gz] [wall noslip|freeslip] [ip pressure|none]
                           [dp repulsion|pressure|none] [dprange F]
------------------------------------------------------------------------- */

void PairSPHFluidLJ::settings(int narg, char **arg)
{
  kernel = CUBIC;
  delta = 0.1;
  hydro_flag = 1;
  xsph_eps = 0.0;
  noslip = 1;
  ip_mode = 1;
  dp_mode = DP_REPULSION;
  dprange = 1.0;
  gravity_mode = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj kernel", error);
      kernel = kernel_from_name(arg[iarg + 1]);
      if (kernel < 0)
        error->all(
            FLERR,
            "Pair style sph/fluid-lj kernel: unknown kernel '{}', expected 'cubic' or 'wendland'",
            arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "delta") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj delta", error);
      delta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (delta < 0.0 || delta > 1.0)
        error->all(FLERR,
                   "Pair style sph/fluid-lj delta: expected a coefficient in [0,1] (0 switches "
                   "delta-SPH off), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "hydro") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj hydro", error);
      hydro_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "xsph") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj xsph", error);
      xsph_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (xsph_eps < 0.0 || xsph_eps > 1.0)
        error->all(FLERR,
                   "Pair style sph/fluid-lj xsph: expected a coefficient in [0,1] (0 switches "
                   "XSPH off), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "gravity") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj gravity", error);
      if (strcmp(arg[iarg + 1], "fix") == 0) {
        gravity_mode = 0;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "none") == 0) {
        gravity_mode = 1;
        iarg += 2;
      } else {
        if (iarg + 4 > narg)
          utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj gravity (fix, none or gx gy gz)",
                                  error);
        for (int k = 0; k < 3; k++) gexp[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
        gravity_mode = 2;
        iarg += 4;
      }
    } else if (strcmp(arg[iarg], "wall") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj wall", error);
      if (strcmp(arg[iarg + 1], "noslip") == 0)
        noslip = 1;
      else if (strcmp(arg[iarg + 1], "freeslip") == 0)
        noslip = 0;
      else
        error->all(FLERR, "Pair style sph/fluid-lj wall: expected 'noslip' or 'freeslip', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "ip") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj ip", error);
      if (strcmp(arg[iarg + 1], "pressure") == 0)
        ip_mode = 1;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        ip_mode = 0;
      else
        error->all(FLERR, "Pair style sph/fluid-lj ip: expected 'pressure' or 'none', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dp") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj dp", error);
      if (strcmp(arg[iarg + 1], "repulsion") == 0)
        dp_mode = DP_REPULSION;
      else if (strcmp(arg[iarg + 1], "pressure") == 0)
        dp_mode = DP_PRESSURE;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        dp_mode = DP_NONE;
      else
        error->all(
            FLERR,
            "Pair style sph/fluid-lj dp: expected 'repulsion', 'pressure' or 'none', got '{}'",
            arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dprange") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/fluid-lj dprange", error);
      dprange = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(dprange > 0.0 && dprange <= 1.0))
        error->all(FLERR,
                   "Pair style sph/fluid-lj dprange: expected a factor in (0,1] on the water-DP "
                   "repulsion range r0 (1: r0 itself), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR,
                 "Pair style sph/fluid-lj: unknown keyword '{}', expected kernel, delta, hydro, "
                 "xsph, gravity, wall, ip, dp or dprange",
                 arg[iarg]);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::set_type_property(int t, double rho0_one, double c0_one, double mu_one)
{
  if (typeset[t] && (rho0[t] != rho0_one || c0[t] != c0_one || mu[t] != mu_one) && comm->me == 0)
    error->warning(FLERR,
                   "Pair coeff sph/fluid-lj: rho0, c0 and mu are per type: type {} changes from "
                   "rho0 {} c0 {} mu {} to rho0 {} c0 {} mu {} for all its pairs",
                   t, rho0[t], c0[t], mu[t], rho0_one, c0_one, mu_one);
  rho0[t] = rho0_one;
  c0[t] = c0_one;
  mu[t] = mu_one;
  B[t] = tait_B(c0_one, rho0_one);
  typeset[t] = 1;
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 c0 h [alpha A] [beta B] [mu M]
------------------------------------------------------------------------- */

void PairSPHFluidLJ::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff sph/fluid-lj (I J rho0 c0 h)", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  type_bounds(FLERR, arg[0], atom->ntypes, ilo, ihi, error, "Pair coeff sph/fluid-lj");
  type_bounds(FLERR, arg[1], atom->ntypes, jlo, jhi, error, "Pair coeff sph/fluid-lj");
  if (coeff_mix(narg, arg, ilo, ihi, jlo, jhi, setflag, error, "sph/fluid-lj")) return;
  if (narg < 5) utils::missing_cmd_args(FLERR, "pair_coeff sph/fluid-lj (I J rho0 c0 h)", error);

  const double rho0_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double c0_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double h_one = utils::numeric(FLERR, arg[4], false, lmp);
  if (rho0_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/fluid-lj: rho0 must be > 0 (kg/m^3), got {}", rho0_one);
  if (c0_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/fluid-lj: c0 must be > 0 (m/s), got {}", c0_one);
  if (h_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/fluid-lj: h must be > 0 (smoothing length, m), got {}",
               h_one);

  double alpha_one = 0.02, beta_one = 0.0, mu_one = 1.0e-3, chi_one = -1.0, r0_one = -1.0;
  int iarg = 5;
  while (iarg < narg) {
    // the keyword first: a trailing extra value is an unknown keyword, not a missing argument
    if (strcmp(arg[iarg], "alpha") && strcmp(arg[iarg], "beta") && strcmp(arg[iarg], "mu") &&
        strcmp(arg[iarg], "chi") && strcmp(arg[iarg], "r0"))
      error->all(
          FLERR,
          "Pair coeff sph/fluid-lj: unknown keyword '{}', expected alpha, beta, mu, chi or r0",
          arg[iarg]);
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_coeff sph/fluid-lj ") + arg[iarg], error);
    const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (strcmp(arg[iarg], "alpha") == 0)
      alpha_one = val;
    else if (strcmp(arg[iarg], "beta") == 0)
      beta_one = val;
    else if (strcmp(arg[iarg], "mu") == 0)
      mu_one = val;
    else if (strcmp(arg[iarg], "chi") == 0)
      chi_one = val;
    else if (strcmp(arg[iarg], "r0") == 0)
      r0_one = val;
    else
      error->all(
          FLERR,
          "Pair coeff sph/fluid-lj: unknown keyword '{}', expected alpha, beta, mu, chi or r0",
          arg[iarg]);
    if (val < 0.0)
      error->all(FLERR, "Pair coeff sph/fluid-lj: {} must be >= 0, got {}", arg[iarg], val);
    iarg += 2;
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++) set_type_property(i, rho0_one, c0_one, mu_one);
  for (int j = jlo; j <= jhi; j++) set_type_property(j, rho0_one, c0_one, mu_one);
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      h[i][j] = h_one;
      chi_set[i][j] = chi_one;
      r0_set[i][j] = r0_one;
      alpha[i][j] = alpha_one;
      beta[i][j] = beta_one;
      cut[i][j] = SUPPORT * h_one;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0)
    error->all(FLERR, "Pair coeff sph/fluid-lj: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::init_style()
{
  require_si(FLERR, error, update->unit_style, "Pair style sph/fluid-lj");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Pair style sph/fluid-lj", 1);
  // rock's own reference density for its volume in the coupling terms (optional; needs ghosts)
  rho0_index = find_custom_optional(atom, "rho0", 0, 0, 1);
  uniform_type = -1;    // decided at the first compute, after init_one
  member_build = -1;    // Neighbor::init() restarts its build count at every run
  if (!force->newton_pair && comm->me == 0)
    error->warning(FLERR, "Pair style sph/fluid-lj is faster with newton_pair on");
  neighbor->add_request(this);

  // gravity for the wall extrapolation and the hydrostatic part of delta-SPH: fix gravity
  // (fix gravity sets its vector in the constructor when constant, but only in post_force when it
  // varies: give a time-varying gravity here with 'gravity gx gy gz' or accept a one-step lag)
  gptr = nullptr;
  std::string gsource = "nothing (g = 0)";
  auto gfix = modify->get_fix_by_style("^gravity");
  if (gravity_mode == 2) {
    gptr = gexp;
    gsource = fmt::format("pair_style ({} {} {})", gexp[0], gexp[1], gexp[2]);
  } else if (gravity_mode == 0 && gfix.size() > 0) {
    if (gfix.size() > 1 && comm->me == 0)
      error->warning(FLERR,
                     "Pair style sph/fluid-lj uses the gravity of fix {} and ignores the other {}",
                     gfix[0]->id, gfix.size() - 1);
    int dim = 0;
    gptr = (double *) gfix[0]->extract("gvec", dim);
    gsource = std::string("fix ") + gfix[0]->id;
  }
  // fix gravity ... vector 0 0 -1 in 2D normalises a zero in-plane vector: 0/0
  if (gptr && !(std::isfinite(gptr[0]) && std::isfinite(gptr[1]) && std::isfinite(gptr[2])))
    error->all(FLERR,
               "Pair style sph/fluid-lj: gravity from {} is not a number ({} {} {}): in 2D give "
               "fix gravity an in-plane vector (e.g. 'vector 0 -1 0')",
               gsource, gptr[0], gptr[1], gptr[2]);
  if (gptr && domain->dimension == 2 && gptr[2] != 0.0)
    error->all(FLERR,
               "Pair style sph/fluid-lj: gravity from {} has a z component ({}) in a 2D run: "
               "expected it in the x-y plane",
               gsource, gptr[2]);
  // water of a type without sph/fluid-lj coefficients would have no water interactions at all
  const int bad = type_without(atom, world, phase_index, WATER, [&](int t) {
    return typeset[t];
  });
  if (bad)
    error->all(FLERR,
               "Pair style sph/fluid-lj: water particles (i_phase 0) of type {} have no pair_coeff "
               "of sph/fluid-lj: give that type rho0, c0 and h",
               bad);
  if (xsph_eps > 0.0 && modify->get_fix_by_style("^cdsph/integrate$").empty() && comm->me == 0)
    error->warning(FLERR,
                   "Pair style sph/fluid-lj xsph {} has no effect without fix cdsph/integrate",
                   xsph_eps);

  // Courant limit dt <= 0.15 h / c0 for the water types in use (cdsph_materials.h)
  double dtmax = 0.0, tc = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] || mixable(setflag, mix_flag == ARITHMETIC, i, j)) {
        // a mixed pair (init_one, after this) takes the mean h of its two types
        const bool mix = mixed_pair(setflag, mix_flag == ARITHMETIC, i, j);
        const double hij = mix ? mix_mean(h, i, j) : h[i][j];
        const double dt = water_timestep(hij, MAX(c0[i], c0[j]));
        if (dtmax == 0.0 || dt < dtmax) dtmax = dt;
        const double t = hij / MAX(c0[i], c0[j]);
        if (tc == 0.0 || t < tc) tc = t;
      }
  dt_limit = {dtmax, tc,
              fmt::format("sph/fluid-lj: Courant limit {} h/c0 = {:.6g} s", WATER_COURANT, dtmax)};
  if (comm->me == 0 && dtmax > 0.0) {
    utils::logmesg(
        lmp,
        "  sph/fluid-lj: kernel {}, delta {}{}, xsph {}, {} walls, IPs {}, DPs {}, "
        "gravity from {}; Courant limit {} h/c0 = {:.6g} s\n",
        kernel_name(kernel), delta, (hydro_flag && gptr) ? " (hydrostatic part removed)" : "",
        xsph_eps, noslip ? "no-slip" : "free-slip", ip_mode ? "pressure" : "none",
        dp_mode == DP_PRESSURE ? "pressure" : (dp_mode == DP_REPULSION ? "repulsion" : "none"),
        gsource, WATER_COURANT, dtmax);
    if (dprange != 1.0)
      utils::logmesg(lmp, "  sph/fluid-lj: water-DP repulsion range {} r0\n", dprange);
    if (timestep_exceeds(update->dt, dtmax))
      error->warning(FLERR,
                     "Pair style sph/fluid-lj: timestep {} s exceeds the Courant limit {} h/c0 = "
                     "{:.6g} s",
                     update->dt, WATER_COURANT, dtmax);
  }
}

/* ----------------------------------------------------------------------
   at the first run: h and the repulsion range r0 against the water's spacing (m/rho)^(1/dim),
   the kernel support against the box, and the walls' thickness (wall_check)
------------------------------------------------------------------------- */

void PairSPHFluidLJ::setup()
{
  if (setup_checked || !allocated) return;
  setup_checked = 1;
  const int dim = domain->dimension;
  const auto sp = type_spacing(atom, dim, world, phase_index, 1u << WATER);
  wall_check();
  if (comm->me != 0) return;
  double hmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (setflag[i][i]) hmax = MAX(hmax, h[i][i]);
    if (setflag[i][i]) {
      const std::string bad =
          spacing_mismatch("h", h[i][i], sp[i], dim, 0.5, 3.0, "about 1.2 to 2 (the decks' h/dx)");
      if (!bad.empty()) error->warning(FLERR, "Pair coeff sph/fluid-lj {} {}: {}", i, i, bad);
    }
    // the default r0 = h/2 is the spacing only for h = 2 dx (seen: h 3 dx stopped at step 1); an
    // r0 above the spacing repels water at rest from its walls, far below it lets water in
    for (int j = 1; j <= atom->ntypes; j++) {
      const int a = MIN(i, j), b = MAX(i, j);
      if (!setflag[a][b] || r0sq[a][b] <= 0.0 || sp[i].s <= 0.0 || sp[j].s > 0.0) continue;
      const bool given = r0_set[a][b] >= 0.0;
      const std::string bad =
          spacing_mismatch(given ? "r0" : "the default r0 = h/2", r0[a][b], sp[i], dim, 0.5, 1.1,
                           "about 1 (the paper's r0 is the initial spacing)");
      if (!bad.empty())
        error->warning(FLERR, "Pair coeff sph/fluid-lj {} {}: {}: give 'r0 {:.6g}'", a, b, bad,
                       sp[i].s);
    }
  }
  const std::string box = support_vs_box(domain, SUPPORT * hmax);
  if (!box.empty()) error->warning(FLERR, "Pair style sph/fluid-lj: h = {}: {}", hmax, box);
}

/* ----------------------------------------------------------------------
   a wall thinner than the kernel support leaves the water beside it short of neighbours on the
   wall's side: it leaks or blows up (seen: one wall layer with h = 2 dx stopping with a time-step
   message). For each water particle with a boundary neighbour: the Shepard sum S = sum_j V_j W_ij
   over water and boundary particles (itself included), -G = -sum_j V_j grad_i W_ij, which points
   to where neighbours are missing, and D = sum_boundary V_j W_ij (x_j - x_i), which
   points into the wall. A wall that fills the support gives S = 1 below the free surface, its
   part S_w the mirror of the water's part S_f; a thin one leaves S < 0.97 with -G along D
   (cos > 0.7) and S_w < 0.75 S_f. Not counted: a free surface at a wall (the wall above the water
   keeps S_w about S_f) and a convex corner of a thick wall (S = 1).
------------------------------------------------------------------------- */

void PairSPHFluidLJ::wall_check()
{
  if (!list) return;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int newton_pair = force->newton_pair, dim = domain->dimension;
  double **x = atom->x;
  const double *rho = atom->rho;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  memory->create(wcheck, MAX(nall, 1), 8, "sph/fluid-lj:wcheck");
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 8; k++) wcheck[i][k] = 0.0;
  auto volume = [&](int j) {
    const int t = type[j];
    const double m = atom->rmass ? atom->rmass[j] : atom->mass[t];
    const double r = (phase[j] == WATER) ? rho[j] : (typeset[t] ? rho0[t] : 0.0);
    return r > 0.0 ? m / r : 0.0;
  };
  // a: a water particle, b: its water or boundary neighbour at x_a - x_b = d
  auto add = [&](int a, int b, const double *d, double r, double hh) {
    if (phase[a] != WATER || (phase[b] != WATER && phase[b] != BOUNDARY)) return;
    if (!newton_pair && a >= nlocal) return;
    const double vb = volume(b);
    const double w = vb * kernel_w(kernel, dim, r, hh);
    const double g = (r > 0.0) ? vb * kernel_dw(kernel, dim, r, hh) / r : 0.0;
    wcheck[a][0] += w;
    for (int k = 0; k < 3; k++) wcheck[a][1 + k] += g * d[k];
    if (phase[b] == BOUNDARY) {
      for (int k = 0; k < 3; k++) wcheck[a][4 + k] -= w * d[k];
      wcheck[a][7] += w;
    }
  };
  const double zero[3] = {0.0, 0.0, 0.0};
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (typeset[type[i]] && setflag[type[i]][type[i]]) add(i, i, zero, 0.0, h[type[i]][type[i]]);
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const int it = type[i], jt = type[j];
      if (rsq >= cutsq[it][jt]) continue;
      const double r = sqrt(rsq), md[3] = {-d[0], -d[1], -d[2]};
      add(i, j, d, r, h[it][jt]);
      add(j, i, md, r, h[it][jt]);
    }
  }
  if (newton_pair) {
    commflag = COMM_WALLCHECK;
    comm->reverse_comm(this, 8);
  }
  double mine[3] = {0.0, 0.0, 1.0}, all[3];    // near a wall, short behind it, min S of those
  for (int i = 0; i < nlocal; i++) {
    const double *c = wcheck[i];
    const double dd = sqrt(c[4] * c[4] + c[5] * c[5] + c[6] * c[6]);
    if (phase[i] != WATER || dd <= 0.0) continue;
    mine[0] += 1.0;
    const double gg = sqrt(c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    const double cosine = (gg > 0.0) ? -(c[1] * c[4] + c[2] * c[5] + c[3] * c[6]) / (gg * dd) : 0;
    const double water = c[0] - c[7];    // the water's part of S
    if (c[0] < 0.97 && cosine > 0.7 && c[7] < 0.75 * water) {
      mine[1] += 1.0;
      mine[2] = MIN(mine[2], c[0]);
    }
  }
  memory->destroy(wcheck);
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&mine[2], &all[2], 1, MPI_DOUBLE, MPI_MIN, world);
  if (all[1] > 0.0 && comm->me == 0) {
    double hmax = 0.0;
    for (int t = 1; t <= atom->ntypes; t++)
      if (setflag[t][t]) hmax = MAX(hmax, h[t][t]);
    error->warning(FLERR,
                   "Pair style sph/fluid-lj: {:.0f} of {:.0f} water particles beside boundary "
                   "particles miss neighbours on the wall's side (Shepard sum down to {:.3g}): "
                   "the wall is thinner than the kernel support 2h = {} m or stands off the "
                   "water by a gap; fill 2h behind the water with boundary particles",
                   all[1], all[0], all[2], SUPPORT * hmax);
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHFluidLJ::sound_speed(int phase, int type) const
{
  if (!allocated || phase != WATER || type < 1 || type > atom->ntypes || !typeset[type]) return 0.0;
  return c0[type];
}

bool PairSPHFluidLJ::water_type(int type, double &rho0_t, double &B_t) const
{
  if (!allocated || type < 1 || type > atom->ntypes || !typeset[type]) return false;
  rho0_t = rho0[type];
  B_t = B[type];
  return rho0_t > 0.0 && B_t > 0.0;
}

double PairSPHFluidLJ::max_smoothing_length() const
{
  double hmax = 0.0;
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++) hmax = MAX(hmax, h[i][i]);
  return hmax;
}

/* ---------------------------------------------------------------------- */

double PairSPHFluidLJ::init_one(int i, int j)
{
  did_mix = false;    // under pair hybrid nothing resets it between type pairs
  if (setflag[i][j] == 0 && !mixed_pair(setflag, mix_flag == ARITHMETIC, i, j))
    unset_pair(FLERR, error, "sph/fluid-lj", i, j);
  if (mixed_pair(setflag, mix_flag == ARITHMETIC, i, j)) {
    check_mix_sources(FLERR, error, "sph/fluid-lj", setflag, i, j);
    did_mix = true;
    // particles of two spacings: means of the two types' values (a default stays the default)
    h[i][j] = mix_mean(h, i, j);
    alpha[i][j] = mix_mean(alpha, i, j);
    beta[i][j] = mix_mean(beta, i, j);
    chi_set[i][j] = (chi_set[i][i] < 0.0 || chi_set[j][j] < 0.0) ? -1.0 : mix_mean(chi_set, i, j);
    r0_set[i][j] = (r0_set[i][i] < 0.0 || r0_set[j][j] < 0.0) ? -1.0 : mix_mean(r0_set, i, j);
    cut[i][j] = SUPPORT * h[i][j];
  }
  h[j][i] = h[i][j];
  alpha[j][i] = alpha[i][j];
  beta[j][i] = beta[i][j];
  cut[j][i] = cut[i][j];

  // derived constants of the hot loop
  const int dim = domain->dimension;
  const double hh = h[i][j];
  const double cbar = 0.5 * (c0[i] + c0[j]);
  const double sigma = kernel_sigma(kernel, dim) / pow(hh, dim);
  ihsq[i][j] = ihsq[j][i] = 1.0 / (hh * hh);
  wfac[i][j] = wfac[j][i] = sigma;
  gfac[i][j] = gfac[j][i] = sigma / (hh * hh);
  eta2[i][j] = eta2[j][i] = 0.01 * hh * hh;
  // Pi_ab rhobar = -alpha cbar h muab + beta h^2 muab^2 with muab = v.x / (r^2 + eta^2); the
  // 1/rhobar = 2/(rho_a + rho_b) is folded in here
  avc[i][j] = avc[j][i] = 2.0 * alpha[i][j] * cbar * hh;
  avb[i][j] = avb[j][i] = 2.0 * beta[i][j] * hh * hh;
  musum[i][j] = musum[j][i] = mu[i] + mu[j];
  // repulsion defaults: chi = (0.1 c0)^2, the squared velocity scale of a Mach-0.1 flow (paper:
  // "same order of magnitude as the square of particle velocity"); r0 = h/2, the initial spacing
  // for h = 2 dx; chi = 0 switches it off
  chi[i][j] = (chi_set[i][j] < 0.0) ? 0.01 * cbar * cbar : chi_set[i][j];
  r0[i][j] = (r0_set[i][j] < 0.0) ? 0.5 * hh : r0_set[i][j];
  chi[j][i] = chi[i][j];
  r0[j][i] = r0[i][j];
  r0sq[i][j] = r0sq[j][i] = (chi[i][j] > 0.0) ? r0[i][j] * r0[i][j] : 0.0;
  dfac[i][j] = dfac[j][i] = 2.0 * delta * hh * cbar;
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairSPHFluidLJ::write_restart_settings(FILE *fp)
{
  double s[12] = {(double) kernel,
                  delta,
                  (double) hydro_flag,
                  xsph_eps,
                  (double) noslip,
                  (double) gravity_mode,
                  gexp[0],
                  gexp[1],
                  gexp[2],
                  (double) ip_mode,
                  (double) dp_mode,
                  dprange};
  fwrite(s, sizeof(double), 12, fp);
}

void PairSPHFluidLJ::read_restart_settings(FILE *fp)
{
  double s[12];
  if (comm->me == 0) utils::sfread(FLERR, s, sizeof(double), 12, fp, nullptr, error);
  MPI_Bcast(s, 12, MPI_DOUBLE, 0, world);
  kernel = (int) s[0];
  delta = s[1];
  hydro_flag = (int) s[2];
  xsph_eps = s[3];
  noslip = (int) s[4];
  gravity_mode = (int) s[5];
  gexp[0] = s[6];
  gexp[1] = s[7];
  gexp[2] = s[8];
  ip_mode = (int) s[9];
  dp_mode = (int) s[10];
  dprange = s[11];
}

void PairSPHFluidLJ::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    double t[5] = {(double) typeset[i], rho0[i], c0[i], B[i], mu[i]};
    fwrite(t, sizeof(double), 5, fp);
  }
  write_pair_values(fp, n, setflag, {h, alpha, beta, chi_set, r0_set}, mix_flag == ARITHMETIC);
}

void PairSPHFluidLJ::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->ntypes;
  const int me = comm->me;
  for (int i = 1; i <= n; i++) {
    double t[5];
    if (me == 0) utils::sfread(FLERR, t, sizeof(double), 5, fp, nullptr, error);
    MPI_Bcast(t, 5, MPI_DOUBLE, 0, world);
    typeset[i] = (int) t[0];
    rho0[i] = t[1];
    c0[i] = t[2];
    B[i] = t[3];
    mu[i] = t[4];
  }
  read_pair_values(fp, n, setflag, {h, alpha, beta, chi_set, r0_set}, me, world, error);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (setflag[i][j]) cut[i][j] = SUPPORT * h[i][j];
}

/* ---------------------------------------------------------------------- */

void *PairSPHFluidLJ::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "rho0") == 0) return (void *) rho0;
  if (strcmp(str, "c0") == 0) return (void *) c0;
  dim = 2;
  if (strcmp(str, "h") == 0) return (void *) h;    // smoothing length per type pair
  dim = 0;
  if (strcmp(str, "xsph_eps") == 0) return (void *) &xsph_eps;
  if (strcmp(str, "kernel") == 0) return (void *) &kernel;    // CDSPH::CUBIC or WENDLAND
  return nullptr;
}

/* ---------------------------------------------------------------------- */

int PairSPHFluidLJ::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  int m = 0;
  if (commflag == COMM_MEMBER) {
    for (int i = 0; i < n; i++) buf[m++] = slot[list[i]];
    return m;
  }
  for (int i = 0; i < n; i++) {
    const int s = slot[list[i]];
    if (s < 0) {    // not a member here, nor then any image of it
      for (int k = 0; k < 5; k++) buf[m++] = 0.0;
      continue;
    }
    buf[m++] = pres[s];
    buf[m++] = pk[s].rho;
    buf[m++] = wvel[s][0];
    buf[m++] = wvel[s][1];
    buf[m++] = wvel[s][2];
  }
  return m;
}

void PairSPHFluidLJ::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  if (commflag == COMM_MEMBER) {
    for (int i = first; i < last; i++) slot[i] = (buf[m++] != 0.0);
    return;
  }
  for (int i = first; i < last; i++) {
    const int s = slot[i];
    if (s < 0) {
      m += 5;
      continue;
    }
    pres[s] = buf[m++];
    pk[s].rho = buf[m++];
    wvel[s][0] = buf[m++];
    wvel[s][1] = buf[m++];
    wvel[s][2] = buf[m++];
  }
}

int PairSPHFluidLJ::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  const int last = first + n;
  if (commflag == COMM_MEMBER) {
    for (int i = first; i < last; i++) buf[m++] = slot[i];
    return m;
  }
  if (commflag == COMM_WALLSUM) {    // by slot: a ghost that is no member here has no sums
    for (int i = first; i < last; i++)
      for (int k = 0; k < 6; k++) buf[m++] = (slot[i] < 0) ? 0.0 : wsum[slot[i]][k];
    return m;
  }
  const int ncol = (commflag == COMM_WALLCHECK) ? 8 : 3;
  double **a = (commflag == COMM_WALLCHECK) ? wcheck : xsph;
  for (int i = first; i < last; i++)
    for (int k = 0; k < ncol; k++) buf[m++] = a[i][k];
  return m;
}

void PairSPHFluidLJ::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (commflag == COMM_MEMBER) {
    for (int i = 0; i < n; i++)
      if (buf[m++] != 0.0) slot[list[i]] = 1;
    return;
  }
  if (commflag == COMM_WALLSUM) {    // an owner is a member when any image of it is
    for (int i = 0; i < n; i++) {
      const int s = slot[list[i]];
      if (s < 0) {
        m += 6;
        continue;
      }
      for (int k = 0; k < 6; k++) wsum[s][k] += buf[m++];
    }
    return;
  }
  const int ncol = (commflag == COMM_WALLCHECK) ? 8 : 3;
  double **a = (commflag == COMM_WALLCHECK) ? wcheck : xsph;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    for (int k = 0; k < ncol; k++) a[j][k] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHFluidLJ::memory_usage()
{
  return (double) nmax * (sizeof(int) + (xsph ? 3.0 : 0.0) * sizeof(double)) +
      (double) nwmax * (sizeof(PairAtom) + sizeof(PairAcc) + 10.0 * sizeof(double)) +
      (double) (wpairs.capacity() + members.capacity()) * sizeof(int);
}
