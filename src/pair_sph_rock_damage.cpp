/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: pair style sph/rock-damage, elastic core.

   Intact rock (phase ROCK) pairs, paper Eqs. 1 and 4-6 (Gray, Monaghan & Swift 2001):
     continuity  drho_a/dt = sum_b m_b v_ab . grad_a W_ab
     momentum    dv_a/dt = sum_b m_b (sigma_a/rho_a^2 + sigma_b/rho_b^2 + (R_a + R_b) f_ab^n
                            - Pi_ab I) . grad_a W_ab
     stress      sigma = -P I + S, P = K (rho/rho0 - 1)
     Jaumann     dS/dt = 2G (eps_dot - tr(eps_dot)/3 I) + S Omega^T + Omega S,
                 L = grad v = sum_b m_b/rho_b (v_b - v_a) (x) grad_a W_ab,
                 eps_dot = (L + L^T)/2, Omega = (L - L^T)/2
     art. stress R_a = -eps sigma'_i / rho_a^2 on the positive principal stresses sigma'_i, rotated
                 back; f_ab = W(r_ab)/W(dp) (Monaghan 2000, Gray et al. 2001)
     art. visc.  Pi_ab = (-beta1 cbar mu_ab + beta2 mu_ab^2)/rhobar (Monaghan 1992)
   The deviatoric stress S lives in the per-atom d2_S and its rate in d2_dS (fix property/atom);
   fix cdsph/integrate integrates it. Tensors are 3x3 in 2D and 3D: a 2D run is plane strain
   (eps_dot_zz = 0, S_zz follows from the deviatoric projection). Pairs with a DP (phase 2) or
   any other phase drop out: the fracture sign psi of Eqs. 7-8 is 0 for them.
   Fracture (Mohr-Coulomb switch), boundary loading and water coupling are later issues.
------------------------------------------------------------------------- */

#include "pair_sph_rock_damage.h"

#include "atom.h"
#include "cdsph_kernel.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "math_eigen.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CDSPH;

enum { COMM_S, COMM_GRADV, COMM_SSM };

static inline void full3(const double *s, double m[3][3])
{
  m[0][0] = s[0];
  m[1][1] = s[1];
  m[2][2] = s[2];
  m[0][1] = m[1][0] = s[3];
  m[0][2] = m[2][0] = s[4];
  m[1][2] = m[2][1] = s[5];
}

/* ---------------------------------------------------------------------- */

PairSPHRockDamage::PairSPHRockDamage(LAMMPS *lmp) : Pair(lmp)
{
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR, "Pair style sph/rock-damage requires atom_style sph (per-atom rho, drho, vest)");
  restartinfo = 1;
  single_enable = 0;
  kernel = CUBIC;
  art_eps = 0.3;
  art_n = 4.0;
  rho0 = K = G = cp = E = nu = nullptr;
  h = beta1 = beta2 = dp = cut = nullptr;
  phase_index = s_index = ds_index = -1;
  nmax = 0;
  gradv = rart = ssm = nullptr;
  commflag = COMM_S;
  comm_forward = 6;
  comm_reverse = 9;
}

PairSPHRockDamage::~PairSPHRockDamage()
{
  memory->destroy(gradv);
  memory->destroy(rart);
  memory->destroy(ssm);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(rho0);
    memory->destroy(K);
    memory->destroy(G);
    memory->destroy(cp);
    memory->destroy(E);
    memory->destroy(nu);
    memory->destroy(h);
    memory->destroy(beta1);
    memory->destroy(beta2);
    memory->destroy(dp);
    memory->destroy(cut);
  }
}

void PairSPHRockDamage::grow(int n)
{
  nmax = n;
  memory->destroy(gradv);
  memory->destroy(rart);
  memory->destroy(ssm);
  memory->create(gradv, nmax, 9, "sph/rock-damage:gradv");
  memory->create(rart, nmax, 6, "sph/rock-damage:rart");
  memory->create(ssm, nmax, 9, "sph/rock-damage:ssm");
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const int nlocal = atom->nlocal;
  if (atom->nmax > nmax) grow(atom->nmax);

  // deviatoric stress of ghosts: it changes every step
  commflag = COMM_S;
  comm->forward_comm(this, 6);
  const int nall = nlocal + atom->nghost;

  double **x = atom->x;
  double **v = atom->vest;
  double **f = atom->f;
  double *rho = atom->rho;
  double *drho = atom->drho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  double **S = atom->darray[s_index];
  double **dS = atom->darray[ds_index];
  const int newton_pair = force->newton_pair;
  const int dim = domain->dimension;
  const double sigma = kernel_sigma(kernel, dim);

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // every rock-rock pair within the cutoff, with grad_a W_ab = d * F (F = (dW/dr)/r < 0)
  auto rock_pairs = [&](auto &&body) {
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      if (phase[i] != ROCK) continue;
      const int itype = type[i];
      const double mi = rmass ? rmass[i] : mass[itype];
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (phase[j] != ROCK) continue;
        const int jtype = type[j];
        const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
        const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (rsq >= cutsq[itype][jtype]) continue;
        const double hij = h[itype][jtype];
        double w, dwq;
        shape_q(kernel, sqrt(rsq) / hij, w, dwq);
        const double F = sigma / pow(hij, dim + 2) * dwq;
        const double mj = rmass ? rmass[j] : mass[jtype];
        body(i, j, itype, jtype, mi, mj, d, rsq, hij, w, F);
      }
    }
  };

  // pass 1: velocity gradient
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 9; k++) gradv[i][k] = 0.0;
  // smoothed stress for the fracture criterion: sum_b V_b sigma_b W_ab / sum_b V_b W_ab, self
  // included (columns 0-5 stress, 6 the weight)
  for (int i = 0; i < nall; i++)
    for (int k = 0; k < 9; k++) ssm[i][k] = 0.0;
  auto add_sigma = [&](int to, int from, double wv) {
    const int t = type[from];
    const double p = K[t] * (rho[from] / rho0[t] - 1.0);
    const double *sf = S[from];
    double *o = ssm[to];
    o[0] += wv * (sf[0] - p);
    o[1] += wv * (sf[1] - p);
    o[2] += wv * (sf[2] - p);
    o[3] += wv * sf[3];
    o[4] += wv * sf[4];
    o[5] += wv * sf[5];
    o[6] += wv;
  };
  for (int i = 0; i < nlocal; i++) {
    if (phase[i] != ROCK) continue;
    const int t = type[i];
    double w0, dw0;
    shape_q(kernel, 0.0, w0, dw0);
    add_sigma(i, i, sigma / pow(h[t][t], dim) * w0 * (rmass ? rmass[i] : mass[t]) / rho[i]);
  }
  rock_pairs([&](int i, int j, int itype, int jtype, double mi, double mj, const double *d,
                 double, double hij, double w, double F) {
    const double dv[3] = {v[j][0] - v[i][0], v[j][1] - v[i][1], v[j][2] - v[i][2]};
    const double vi = mj / rho[j], vj = mi / rho[i];
    const double wk = sigma / pow(hij, dim) * w;
    add_sigma(i, j, wk * vi);
    if (newton_pair || j < nlocal) add_sigma(j, i, wk * vj);
    (void) itype;
    (void) jtype;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        const double t = dv[a] * d[b] * F;    // (v_b - v_a)^a (grad_a W)^b
        gradv[i][3 * a + b] += vi * t;
        if (newton_pair || j < nlocal) gradv[j][3 * a + b] += vj * t;
      }
  });
  if (newton_pair) {
    commflag = COMM_GRADV;
    comm->reverse_comm(this, 9);
    commflag = COMM_SSM;
    comm->reverse_comm(this, 7);
  }
  for (int i = 0; i < nlocal; i++)
    if (ssm[i][6] > 0.0)
      for (int k = 0; k < 6; k++) ssm[i][k] /= ssm[i][6];

  // stress rate (Jaumann) of local rock
  for (int i = 0; i < nlocal; i++) {
    if (phase[i] != ROCK) {
      for (int k = 0; k < 6; k++) dS[i][k] = 0.0;
      continue;
    }
    const double *L = gradv[i];
    double eps[3][3], om[3][3], s[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        eps[a][b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
        om[a][b] = 0.5 * (L[3 * a + b] - L[3 * b + a]);
      }
    full3(S[i], s);
    const double tr = (eps[0][0] + eps[1][1] + eps[2][2]) / 3.0;
    const double g2 = 2.0 * G[type[i]];
    double r[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double rot = 0.0;
        for (int c = 0; c < 3; c++) rot += s[a][c] * om[b][c] + om[a][c] * s[c][b];
        r[a][b] = g2 * (eps[a][b] - (a == b ? tr : 0.0)) + rot;
      }
    dS[i][0] = r[0][0];
    dS[i][1] = r[1][1];
    dS[i][2] = r[2][2];
    dS[i][3] = r[0][1];
    dS[i][4] = r[0][2];
    dS[i][5] = r[1][2];
  }

  // artificial stress of local and ghost rock (ghost S and rho are current)
  for (int i = 0; i < nall; i++) {
    if (phase[i] != ROCK || art_eps == 0.0) {
      for (int k = 0; k < 6; k++) rart[i][k] = 0.0;
      continue;
    }
    const int t = type[i];
    artificial_stress(i, S[i], K[t] * (rho[i] / rho0[t] - 1.0), rho[i], rart[i]);
  }

  // pass 2: momentum and continuity
  rock_pairs([&](int i, int j, int itype, int jtype, double mi, double mj, const double *d,
                 double rsq, double hij, double w, double F) {
    double si[3][3], sj[3][3], ra[3][3], rb[3][3];
    full3(S[i], si);
    full3(S[j], sj);
    full3(rart[i], ra);
    full3(rart[j], rb);
    const double pi = K[itype] * (rho[i] / rho0[itype] - 1.0);
    const double pj = K[jtype] * (rho[j] / rho0[jtype] - 1.0);
    const double ir2i = 1.0 / (rho[i] * rho[i]);
    const double ir2j = 1.0 / (rho[j] * rho[j]);
    const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
    const double vdotr = dv[0] * d[0] + dv[1] * d[1] + dv[2] * d[2];
    double pv = 0.0;
    if (vdotr < 0.0) {
      const double muab = hij * vdotr / (rsq + 0.01 * hij * hij);
      const double cbar = 0.5 * (cp[itype] + cp[jtype]);
      pv = (-beta1[itype][jtype] * cbar * muab + beta2[itype][jtype] * muab * muab) /
          (0.5 * (rho[i] + rho[j]));
    }
    // artificial stress factor f^n with f = W(r)/W(dp)
    double fn = 0.0;
    if (art_eps > 0.0) {
      double wd, dwd;
      shape_q(kernel, dp[itype][jtype] / hij, wd, dwd);
      if (wd > 0.0) fn = pow(w / wd, art_n);
    }
    double fv[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        // sigma/rho^2 of both (sigma = -P I + S), artificial stress, artificial viscosity
        double t = (si[a][b] * ir2i + sj[a][b] * ir2j) + (ra[a][b] + rb[a][b]) * fn;
        if (a == b) t -= pi * ir2i + pj * ir2j + pv;
        fv[a] += t * d[b] * F;
      }
    const double mimj = mi * mj;
    f[i][0] += mimj * fv[0];
    f[i][1] += mimj * fv[1];
    f[i][2] += mimj * fv[2];
    drho[i] += mj * vdotr * F;
    if (newton_pair || j < nlocal) {
      f[j][0] -= mimj * fv[0];
      f[j][1] -= mimj * fv[1];
      f[j][2] -= mimj * fv[2];
      drho[j] += mi * vdotr * F;
    }
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, mimj * fv[0], mimj * fv[1], mimj * fv[2],
                   d[0], d[1], d[2]);
  });
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   R = -eps sigma'_i / rho^2 for positive principal stresses, rotated back
------------------------------------------------------------------------- */

void PairSPHRockDamage::artificial_stress(int /*i*/, const double *s, double p, double rho,
                                          double *r) const
{
  double m[3][3];
  full3(s, m);
  for (int a = 0; a < 3; a++) m[a][a] -= p;
  double ev[3], evec[3][3];
  MathEigen::jacobi3(m, ev, evec);    // eigenvector k is the column evec[.][k]
  double out[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const double ir2 = 1.0 / (rho * rho);
  for (int k = 0; k < 3; k++) {
    if (ev[k] <= 0.0) continue;
    const double rk = -art_eps * ev[k] * ir2;
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) out[a][b] += rk * evec[a][k] * evec[b][k];
  }
  r[0] = out[0][0];
  r[1] = out[1][1];
  r[2] = out[2][2];
  r[3] = out[0][1];
  r[4] = out[0][2];
  r[5] = out[1][2];
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(rho0, n + 1, "pair:rho0");
  memory->create(K, n + 1, "pair:K");
  memory->create(G, n + 1, "pair:G");
  memory->create(cp, n + 1, "pair:cp");
  memory->create(E, n + 1, "pair:E");
  memory->create(nu, n + 1, "pair:nu");
  for (int i = 0; i <= n; i++) rho0[i] = K[i] = G[i] = cp[i] = E[i] = nu[i] = 0.0;
  memory->create(h, n + 1, n + 1, "pair:h");
  memory->create(beta1, n + 1, n + 1, "pair:beta1");
  memory->create(beta2, n + 1, n + 1, "pair:beta2");
  memory->create(dp, n + 1, n + 1, "pair:dp");
  memory->create(cut, n + 1, n + 1, "pair:cut");
}

/* ----------------------------------------------------------------------
   pair_style sph/rock-damage [kernel cubic|wendland] [artstress eps n]
------------------------------------------------------------------------- */

void PairSPHRockDamage::settings(int narg, char **arg)
{
  kernel = CUBIC;
  art_eps = 0.3;
  art_n = 4.0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style sph/rock-damage kernel", error);
      kernel = kernel_from_name(arg[iarg + 1]);
      if (kernel < 0)
        error->all(FLERR,
                   "Pair style sph/rock-damage kernel: unknown kernel '{}', expected 'cubic' or "
                   "'wendland'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "artstress") == 0) {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/rock-damage artstress (eps n)", error);
      art_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      art_n = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (art_eps < 0.0 || art_eps > 1.0)
        error->all(FLERR,
                   "Pair style sph/rock-damage artstress: expected epsilon in [0,1] (0 off), got {}",
                   arg[iarg + 1]);
      if (art_n <= 0.0)
        error->all(FLERR, "Pair style sph/rock-damage artstress: expected exponent n > 0, got {}",
                   arg[iarg + 2]);
      iarg += 3;
    } else
      error->all(FLERR, "Pair style sph/rock-damage: unknown keyword '{}', expected kernel or artstress",
                 arg[iarg]);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 E nu h [beta1 B1] [beta2 B2] [dp spacing]
------------------------------------------------------------------------- */

void PairSPHRockDamage::coeff(int narg, char **arg)
{
  if (narg < 6) utils::missing_cmd_args(FLERR, "pair_coeff sph/rock-damage (I J rho0 E nu h)", error);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double rho0_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double e_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double nu_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double h_one = utils::numeric(FLERR, arg[5], false, lmp);
  if (rho0_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: rho0 must be > 0 (kg/m^3), got {}", arg[2]);
  if (e_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: Young's modulus E must be > 0 (Pa), got {}", arg[3]);
  if (nu_one <= -1.0 || nu_one >= 0.5)
    error->all(FLERR, "Pair coeff sph/rock-damage: Poisson ratio nu must be in (-1, 0.5), got {}",
               arg[4]);
  if (h_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: h must be > 0 (smoothing length, m), got {}", arg[5]);
  double b1 = 1.0, b2 = 2.0, dp_one = -1.0;    // paper Tables 1-3: beta1 = 1, beta2 = 2
  int iarg = 6;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_coeff sph/rock-damage ") + arg[iarg], error);
    if (strcmp(arg[iarg], "beta1") && strcmp(arg[iarg], "beta2") && strcmp(arg[iarg], "dp"))
      error->all(FLERR, "Pair coeff sph/rock-damage: unknown keyword '{}', expected beta1, beta2 or dp",
                 arg[iarg]);
    const double val = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (val < 0.0 || (strcmp(arg[iarg], "dp") == 0 && val == 0.0))
      error->all(FLERR, "Pair coeff sph/rock-damage: {} must be {} 0, got {}", arg[iarg],
                 strcmp(arg[iarg], "dp") == 0 ? ">" : ">=", arg[iarg + 1]);
    if (strcmp(arg[iarg], "beta1") == 0)
      b1 = val;
    else if (strcmp(arg[iarg], "beta2") == 0)
      b2 = val;
    else
      dp_one = val;
    iarg += 2;
  }
  const double k_one = e_one / (3.0 * (1.0 - 2.0 * nu_one));
  const double g_one = e_one / (2.0 * (1.0 + nu_one));
  auto set_type = [&](int t) {
    rho0[t] = rho0_one;
    E[t] = e_one;
    nu[t] = nu_one;
    K[t] = k_one;
    G[t] = g_one;
    cp[t] = sqrt((k_one + 4.0 * g_one / 3.0) / rho0_one);
  };
  for (int i = ilo; i <= ihi; i++) set_type(i);
  for (int j = jlo; j <= jhi; j++) set_type(j);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      h[i][j] = h_one;
      beta1[i][j] = b1;
      beta2[i][j] = b2;
      dp[i][j] = dp_one < 0.0 ? h_one : dp_one;
      cut[i][j] = SUPPORT * h_one;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Pair coeff sph/rock-damage: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::init_style()
{
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Pair style sph/rock-damage", 1);
  int flag, cols, ghost;
  s_index = atom->find_custom_ghost("S", flag, cols, ghost);
  if (s_index < 0 || flag != 1 || cols != 6)
    error->all(FLERR, "Pair style sph/rock-damage requires the per-atom array 'S' of 6 columns: "
                      "include lammps-inputs/cdsph_state.inc (d2_S 6)");
  ds_index = atom->find_custom_ghost("dS", flag, cols, ghost);
  if (ds_index < 0 || flag != 1 || cols != 6)
    error->all(FLERR, "Pair style sph/rock-damage requires the per-atom array 'dS' of 6 columns: "
                      "include lammps-inputs/cdsph_state.inc (d2_dS 6)");
  neighbor->add_request(this);

  // Courant limit 0.25 h / c_p for the rock types in use
  double dtmax = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) {
        const double dt = 0.25 * h[i][j] / MAX(cp[i], cp[j]);
        if (dtmax == 0.0 || dt < dtmax) dtmax = dt;
      }
  if (comm->me == 0 && dtmax > 0.0) {
    utils::logmesg(lmp,
                   "  sph/rock-damage: kernel {}, artificial stress eps {} n {}; {} strain; "
                   "Courant limit 0.25 h/c_p = {:.6g} s\n",
                   kernel_name(kernel), art_eps, art_n,
                   domain->dimension == 2 ? "plane" : "3D", dtmax);
    if (update->dt > dtmax)
      error->warning(FLERR,
                     "Pair style sph/rock-damage: timestep {} s exceeds the Courant limit "
                     "0.25 h/c_p = {:.6g} s",
                     update->dt, dtmax);
  }
}

double PairSPHRockDamage::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR, "Pair style sph/rock-damage: pair_coeff for types {} {} is not set", i, j);
  h[j][i] = h[i][j];
  beta1[j][i] = beta1[i][j];
  beta2[j][i] = beta2[i][j];
  dp[j][i] = dp[i][j];
  cut[j][i] = cut[i][j];
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::write_restart_settings(FILE *fp)
{
  double s[3] = {(double) kernel, art_eps, art_n};
  fwrite(s, sizeof(double), 3, fp);
}

void PairSPHRockDamage::read_restart_settings(FILE *fp)
{
  double s[3];
  if (comm->me == 0) utils::sfread(FLERR, s, sizeof(double), 3, fp, nullptr, error);
  MPI_Bcast(s, 3, MPI_DOUBLE, 0, world);
  kernel = (int) s[0];
  art_eps = s[1];
  art_n = s[2];
}

void PairSPHRockDamage::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    double t[3] = {rho0[i], E[i], nu[i]};
    fwrite(t, sizeof(double), 3, fp);
  }
  write_pair_values(fp, n, setflag, {h, beta1, beta2, dp});
}

void PairSPHRockDamage::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->ntypes;
  const int me = comm->me;
  for (int i = 1; i <= n; i++) {
    double t[3];
    if (me == 0) utils::sfread(FLERR, t, sizeof(double), 3, fp, nullptr, error);
    MPI_Bcast(t, 3, MPI_DOUBLE, 0, world);
    rho0[i] = t[0];
    E[i] = t[1];
    nu[i] = t[2];
    if (E[i] > 0.0) {
      K[i] = E[i] / (3.0 * (1.0 - 2.0 * nu[i]));
      G[i] = E[i] / (2.0 * (1.0 + nu[i]));
      cp[i] = sqrt((K[i] + 4.0 * G[i] / 3.0) / rho0[i]);
    }
  }
  read_pair_values(fp, n, setflag, {h, beta1, beta2, dp}, me, world, error);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (setflag[i][j]) cut[i][j] = SUPPORT * h[i][j];
}

void *PairSPHRockDamage::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "rho0") == 0) return (void *) rho0;
  if (strcmp(str, "c0") == 0) return (void *) cp;    // speed check of fix cdsph/integrate
  if (strcmp(str, "K") == 0) return (void *) K;
  if (strcmp(str, "G") == 0) return (void *) G;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

int PairSPHRockDamage::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  double **S = atom->darray[s_index];
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 6; k++) buf[m++] = S[list[i]][k];
  return m;
}

void PairSPHRockDamage::unpack_forward_comm(int n, int first, double *buf)
{
  double **S = atom->darray[s_index];
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
}

int PairSPHRockDamage::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  double **a = (commflag == COMM_SSM) ? ssm : gradv;
  const int nc = (commflag == COMM_SSM) ? 7 : 9;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < nc; k++) buf[m++] = a[i][k];
  return m;
}

void PairSPHRockDamage::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  double **a = (commflag == COMM_SSM) ? ssm : gradv;
  const int nc = (commflag == COMM_SSM) ? 7 : 9;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nc; k++) a[list[i]][k] += buf[m++];
}

void *PairSPHRockDamage::extract_peratom(const char *str, int &ncol)
{
  if (strcmp(str, "sigma_smooth") == 0) {
    ncol = 9;
    return (void *) ssm;
  }
  return nullptr;
}

double PairSPHRockDamage::memory_usage()
{
  return (double) nmax * 15.0 * sizeof(double);
}
