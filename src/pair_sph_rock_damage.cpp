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
   fix cdsph/integrate integrates it, or with its 'rock leapfrog' this style does, a whole step
   in the force call between the velocity gradient and the momentum (Wilkins' staggered
   update): rho += dt drho, S += dt dS with L from the half-step velocity atom->v, so that the
   momentum sees the stress of the positions it acts on (the smoothed stress of pass 1 is then
   that of the step's start). Tensors are 3x3 in 2D and 3D: a 2D run is plane strain
   (eps_dot_zz = 0, S_zz follows from the deviatoric projection). Pairs with a DP (phase 2) or
   any other phase drop out: the fracture sign psi of Eqs. 7-8 is 0 for them.
   Fracture (Mohr-Coulomb switch), boundary loading and water coupling are later issues.
------------------------------------------------------------------------- */

#include "pair_sph_rock_damage.h"

#include "atom.h"
#include "cdsph_checks.h"
#include "cdsph_damage.h"
#include "cdsph_rock_terms.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_cdsph_integrate.h"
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

enum { COMM_S, COMM_B, COMM_SR };

/* ---------------------------------------------------------------------- */

PairSPHRockDamage::PairSPHRockDamage(LAMMPS *lmp) : Pair(lmp)
{
  if (!atom->rho_flag || !atom->vest_flag)
    error->all(FLERR,
               "Pair style sph/rock-damage requires atom_style sph (per-atom rho, drho, vest)");
  restartinfo = 1;
  // under pair hybrid, no list trimmed at one cutoff (pair_modify neigh/trim no): LAMMPS' trim
  // keeps every pair within the style's longest type-pair cutoff, which with particles of several
  // spacings gave the fine ones ten times the pairs they have (docs/speed_accuracy.md, section 7);
  // the lists LAMMPS builds per type pair hold what each type pair needs
  trim_flag = 0;
  single_enable = 0;
  kernel = CUBIC;
  art_eps = 0.3;
  art_n = 4.0;
  art_form = ART_MONAGHAN;
  correct = 1;
  rho0 = K = G = cp = E = nu = nullptr;
  h = beta1 = beta2 = dp = cut = nullptr;
  ihh = wfac = ffac = iwdp = nullptr;
  w_self = 1.0;
  phase_index = s_index = ds_index = dmg_index = -1;
  damage_model = nullptr;
  nextra = 2;
  pvector = new double[nextra];
  pvector[0] = visc_dissipated = 0.0;
  pvector[1] = artstress_work = 0.0;
  nmax = 0;
  acc = cauchy = pk = ssm = nullptr;
  vol = nullptr;
  pairs = nullptr;
  npairs = maxpairs = 0;
  commflag = COMM_S;
  nacc = nrec = 0;
  smooth_wanted = 0;
  dt_limit = {0.0, 0.0, ""};
  comm_forward = 13;                       // S and v (9), or B, S and rho (13) with 'rock leapfrog'
  comm_reverse = CDSPH::AccSlots<3>::N;    // the pass-1 sums (14 in 2D)
  leapfrog = 0;
  leapfrog_groupbit = 0;
  leapfrog_fix = nullptr;
  drho_last_index = -1;
}

PairSPHRockDamage::~PairSPHRockDamage()
{
  delete[] pvector;
  memory->destroy(acc);
  memory->destroy(cauchy);
  memory->destroy(pk);
  memory->destroy(ssm);
  memory->destroy(vol);
  memory->sfree(pairs);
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
    memory->destroy(ihh);
    memory->destroy(wfac);
    memory->destroy(ffac);
    memory->destroy(iwdp);
  }
}

void PairSPHRockDamage::grow(int n)
{
  nmax = n;
  memory->destroy(acc);
  memory->destroy(cauchy);
  memory->destroy(pk);
  memory->destroy(ssm);
  memory->destroy(vol);
  // sized to the dimension: the pass-1 sums and the pass-2 record of a 2D run hold the
  // in-plane components only; the smoothed stress only for fix cdsph/fracture smooth yes
  const int dim = domain->dimension;
  nacc = dim == 2 ? AccSlots<2>::N : AccSlots<3>::N;
  nrec = RockRecord::size(dim);
  memory->create(acc, nmax, nacc, "sph/rock-damage:acc");
  memory->create(cauchy, nmax, 6, "sph/rock-damage:cauchy");
  memory->create(pk, nmax, nrec, "sph/rock-damage:pk");
  if (smooth_wanted) memory->create(ssm, nmax, 7, "sph/rock-damage:ssm");
  memory->create(vol, nmax, "sph/rock-damage:vol");
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (atom->nmax > nmax || (smooth_wanted && !ssm)) grow(MAX(atom->nmax, nmax));

  // deviatoric stress of ghosts: it changes every step (and their half-step velocity, which
  // the leapfrog update's velocity gradient reads)
  commflag = COMM_S;
  comm->forward_comm(this, leapfrog ? 9 : 6);
  const int dim = domain->dimension;
  leapfrog_step_back();

  with_kernel(kernel, [&](auto k) {
    collect_pairs<decltype(k)::value>();
  });
  cauchy_and_volume();
  if (dim == 2)
    accumulate<2>();
  else
    accumulate<3>();
  if (force->newton_pair) comm->reverse_comm(this, nacc);
  stress_rates();

  // the correction matrices of the ghosts (and with the leapfrog update their new S and rho,
  // and the Cauchy stress and volume of the new state)
  if (correct || leapfrog) {
    commflag = COMM_B;
    // at most: B has 3 values per particle in 2D
    comm->forward_comm(this, (correct ? 6 : 0) + (leapfrog ? 7 : 0));
    commflag = COMM_S;
  }
  if (leapfrog) cauchy_and_volume();
  // the damage of this call's stress (fix cdsph/fracture mode softening) before the momentum
  if (damage_model) damage_model->update_damage();
  pack_records();
  type_pair_table();

  // pass 2: momentum and (without the gradient correction) continuity, paper Eqs. 1 and 4
  if (dim == 2)
    correct ? momentum<2, true>() : momentum<2, false>();
  else
    correct ? momentum<3, true>() : momentum<3, false>();
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   pass 0: every rock-rock pair within the cutoff once, with its kernel value (shape w, without
   the normalisation) and grad_a W_ab = d * F (F = sigma/h^(d+2) w'(q)/q < 0); pairs without the
   kernel bond (psi = 0, Eqs. 7-8: a DP or any other phase) drop out here
------------------------------------------------------------------------- */

template <int KER> void PairSPHRockDamage::collect_pairs()
{
  double **x = atom->x;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  npairs = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (phase[i] != ROCK) continue;
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    if (npairs + jnum > maxpairs) {    // grown by an eighth: the pair count changes little
      maxpairs = npairs + jnum + maxpairs / 8 + 1024;
      memory->grow(pairs, maxpairs, "sph/rock-damage:pairs");
    }
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!kernel_bonded(phase[i], phase[j])) continue;
      const int jtype = type[j];
      const double d0 = xi - x[j][0], d1 = yi - x[j][1], d2 = zi - x[j][2];
      const double rsq = d0 * d0 + d1 * d1 + d2 * d2;
      if (rsq >= cutsq[itype][jtype]) continue;
      double w, dwq;
      shape_in<KER>(sqrt(rsq) * ihh[itype][jtype], w, dwq);
      RockPair &p = pairs[npairs++];
      p.i = i;
      p.j = j;
      p.w = w;
      p.F = ffac[itype][jtype] * dwq;
    }
  }
}

/* ----------------------------------------------------------------------
   Cauchy stress -P I + S and volume m/rho of local and ghost rock
------------------------------------------------------------------------- */

void PairSPHRockDamage::cauchy_and_volume()
{
  const int nall = atom->nlocal + atom->nghost;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  double **S = atom->darray[s_index];
  for (int i = 0; i < nall; i++) {
    if (phase[i] != ROCK) continue;
    const int t = type[i];
    const double p = rock_pressure(K[t], rho[i], rho0[t]);
    const double *si = S[i];
    double *c = cauchy[i];
    c[0] = si[0] - p;
    c[1] = si[1] - p;
    c[2] = si[2] - p;
    c[3] = si[3];
    c[4] = si[4];
    c[5] = si[5];
    vol[i] = (rmass ? rmass[i] : mass[t]) / rho[i];
  }
}

/* ----------------------------------------------------------------------
   pass 1 (layout: CDSPH::AccSlots<ND>): velocity gradient L, correction matrix A = sum_b V_b
   (x_b - x_a) (x) grad_a W, smoothed Cauchy stress sum_b V_b sigma_b W_ab and its Shepard
   weight, self included in the last two. ND = 2: no z components of L and A (d_z = v_z = 0)
------------------------------------------------------------------------- */

template <int ND> static inline void add_sigma(double *o, const double *c, double wv)
{
  double *sig = o + AccSlots<ND>::SIG;
  sig[0] += wv * c[0];
  sig[1] += wv * c[1];
  sig[2] += wv * c[2];
  sig[3] += wv * c[3];
  sig[4] += wv * c[4];
  sig[5] += wv * c[5];
  o[AccSlots<ND>::W] += wv;
}

template <int ND> void PairSPHRockDamage::accumulate()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  double **v = leapfrog ? atom->v : atom->vest;    // leapfrog: the half-step velocity
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  const bool pair_j = force->newton_pair != 0;
  const bool smooth = smooth_wanted != 0;
  using AS = AccSlots<ND>;

  if (nall > 0) memset(&acc[0][0], 0, sizeof(double) * AS::N * nall);    // one contiguous block
  if (smooth)
    for (int i = 0; i < nlocal; i++) {
      if (phase[i] != ROCK) continue;
      const int t = type[i];
      add_sigma<ND>(acc[i], cauchy[i], wfac[t][t] * w_self * vol[i]);
    }
  const int np1 = npairs;
  const RockPair *const pr1 = pairs;
  double **const x = atom->x;
  for (int n = 0; n < np1; n++) {
    const RockPair &p = pr1[n];
    const int i = p.i, j = p.j;
    const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double F = p.F;
    const double vi = vol[j], vj = vol[i];
    double dvF[3];
    for (int a = 0; a < ND; a++) dvF[a] = (v[j][a] - v[i][a]) * F;
    double *oi = acc[i];
    double *oj = (pair_j || j < nlocal) ? acc[j] : nullptr;
    for (int a = 0; a < ND; a++)
      for (int b = 0; b < ND; b++) {
        const double t = dvF[a] * d[b];    // (v_b - v_a)^a (grad W)^b
        oi[AS::L(a, b)] += vi * t;
        if (oj) oj[AS::L(a, b)] += vj * t;
      }
    // A = sum_b V_b (x_b - x_a) (x) grad_a W = -sum_b V_b F d (x) d (symmetric)
    const double a0 = -d[0] * d[0] * F, a1 = -d[1] * d[1] * F, a3 = -d[0] * d[1] * F;
    oi[AS::AXX] += vi * a0;
    oi[AS::AYY] += vi * a1;
    oi[AS::AXY] += vi * a3;
    if (oj) {
      oj[AS::AXX] += vj * a0;
      oj[AS::AYY] += vj * a1;
      oj[AS::AXY] += vj * a3;
    }
    if (ND == 3) {
      const double a2 = -d[2] * d[2] * F, a4 = -d[0] * d[2] * F, a5 = -d[1] * d[2] * F;
      oi[AS::AZZ] += vi * a2;
      oi[AS::AXZ] += vi * a4;
      oi[AS::AYZ] += vi * a5;
      if (oj) {
        oj[AS::AZZ] += vj * a2;
        oj[AS::AXZ] += vj * a4;
        oj[AS::AYZ] += vj * a5;
      }
    }
    if (smooth) {
      const double wk = wfac[type[i]][type[j]] * p.w;
      add_sigma<ND>(oi, cauchy[j], wk * vi);
      if (oj) add_sigma<ND>(oj, cauchy[i], wk * vj);
    }
  }
}

/* ----------------------------------------------------------------------
   stress rate (Jaumann) of local rock; with the gradient correction L = L_raw A^-1 and the
   density rate -rho tr(L); the smoothed stress for the fracture switch
------------------------------------------------------------------------- */

void PairSPHRockDamage::stress_rates()
{
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  double *rho = atom->rho;
  double *drho = atom->drho;
  double **S = atom->darray[s_index];
  double **dS = atom->darray[ds_index];
  const double *dmg = dmg_index >= 0 ? atom->dvector[dmg_index] : nullptr;
  double **dres = dres_index >= 0 ? atom->darray[dres_index] : nullptr;
  const bool rotate_dres = dres && dmg && update->setupflag == 0;
  const double dt = update->dt;
  const int sig = dim == 2 ? AccSlots<2>::SIG : AccSlots<3>::SIG;
  const int *sym;
  const int nsym = RockRecord::sym_components(dim, sym);
  for (int i = 0; i < nlocal; i++) {
    const double *o = acc[i];
    if (ssm) {
      for (int k = 0; k < 7; k++) ssm[i][k] = o[sig + k];
      if (o[sig + 6] > 0.0)
        for (int k = 0; k < 6; k++) ssm[i][k] /= o[sig + 6];
    }
    if (phase[i] != ROCK) {
      for (int k = 0; k < 6; k++) dS[i][k] = 0.0;
      continue;
    }
    double Lraw[9], A6[6], L[9];
    if (dim == 2)
      acc_full<2>(o, Lraw, A6);
    else
      acc_full<3>(o, Lraw, A6);
    for (int k = 0; k < 9; k++) L[k] = Lraw[k];
    // the correction B goes straight into the pass-2 record (pack_records leaves it there; the
    // ghosts' comes with COMM_B)
    if (correct) {
      double b6[6];
      correct_gradient(Lraw, A6, dim, CORR_MIN_DET, L, b6);
      for (int n = 0; n < nsym; n++) pk[i][RockRecord::B6[sym[n]]] = b6[sym[n]];
    }
    // the density rate from L (with the leapfrog also without the correction: the momentum
    // pass comes after the update and has no continuity sum then)
    if (correct || leapfrog) drho[i] -= rho[i] * (L[0] + L[4] + L[8]);
    jaumann_rate(L, S[i], G[type[i]], dS[i]);
    // residual incremental: the crack's part Delta of the stress turns with the particle (its
    // Jaumann rotation, no elastic part), as S does; not in a set-up force call
    if (rotate_dres && dmg[i] > 0.0) {
      double rot[6];
      jaumann_rate(L, dres[i], 0.0, rot);
      for (int k = 0; k < 6; k++) dres[i][k] += dt * rot[k];
    }
    // leapfrog: the whole step of rho and S (not in a set-up call: it repeats the last step's
    // state, already advanced)
    if (leapfrog && !update->setupflag && (atom->mask[i] & leapfrog_groupbit)) {
      rho[i] += dt * drho[i];
      for (int k = 0; k < 6; k++) S[i][k] += dt * dS[i][k];
    }
  }
  // a set-up call that stepped back: the state of the last step, exactly (its ghosts follow in
  // the COMM_B pass)
  step_back.restore(rho, S);
}

/* ----------------------------------------------------------------------
   a set-up force call under the leapfrog update: the uninterrupted run's force call of a step
   computes the velocity gradient and the correction matrix (pass 1) from rho and S before the
   step's update and the momentum from those after it; a new run's set-up call (run N + run N, a
   restart) would see the updated ones in pass 1 too and give forces the uninterrupted run never
   computed (3e-5 of the force in a wave, tests/test_absorbing_face.py). So for pass 1 take the
   rock of the leapfrog group back by the last step, rho -= dt d_drho_last, S -= dt d2_dS (the
   rates of that step, kept in restart files), with the ghosts; stress_rates restores them.
   Round-off only: rho + dt r - dt r is not rho to the last bit.
------------------------------------------------------------------------- */

void PairSPHRockDamage::leapfrog_step_back()
{
  step_back.active = false;
  if (!leapfrog || !update->setupflag || !leapfrog_fix || drho_last_index < 0) return;
  const double dt_last = 2.0 * leapfrog_fix->last_dtf() / force->ftm2v;
  if (dt_last <= 0.0) return;
  const int nlocal = atom->nlocal;
  const int *phase = atom->ivector[phase_index];
  const int *mask = atom->mask;
  double *rho = atom->rho;
  double **S = atom->darray[s_index];
  double **dS = atom->darray[ds_index];
  const double *dl = atom->dvector[drho_last_index];
  step_back.begin(nlocal);
  for (int i = 0; i < nlocal; i++)
    if (phase[i] == ROCK && (mask[i] & leapfrog_groupbit))
      step_back.take(i, dt_last, rho[i], dl[i], S[i], dS[i]);
  step_back.active = true;
  commflag = COMM_SR;
  comm->forward_comm(this, 7);
  commflag = COMM_S;
}

/* ----------------------------------------------------------------------
   the pass-2 record of local and ghost rock (ghost S and rho are current)
------------------------------------------------------------------------- */

void PairSPHRockDamage::pack_records()
{
  using namespace RockRecord;
  const int nall = atom->nlocal + atom->nghost;
  double **v = atom->vest;
  const double *rho = atom->rho;
  const double *mass = atom->mass;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int *phase = atom->ivector[phase_index];
  const double *dmg = dmg_index >= 0 ? atom->dvector[dmg_index] : nullptr;
  double **dres = dres_index >= 0 ? atom->darray[dres_index] : nullptr;
  const double art_eps_l = art_eps;
  const int *sym;
  const int nsym = sym_components(domain->dimension, sym);
  for (int i = 0; i < nall; i++) {
    if (phase[i] != ROCK) continue;
    const double ir2 = 1.0 / (rho[i] * rho[i]);
    double *q = pk[i];
    // the stress of the momentum equation: the effective one, degraded where damage has begun
    double cn[6], res[6];
    const double *c = cauchy[i];
    const double D = dmg ? dmg[i] : 0.0;
    if (D > 0.0) {
      if (dres)
        damaged_stress_state(cauchy[i], dres[i], D, nres[type[i]], cn, res);
      else
        damaged_stress(cauchy[i], D, nres[type[i]], cn, res);
      c = cn;
    }
    double r6[6];
    if (art_eps_l == 0.0)
      for (int k = 0; k < 6; k++) r6[k] = 0.0;
    else
      artificial_stress(c, -art_eps_l * ir2, r6);
    if (eflag_either && i < atom->nlocal) tally_strain_energy(i, D, res);
    // the in-plane components (2D) or all six; B is stress_rates' (and COMM_B's) with the
    // correction
    for (int n = 0; n < nsym; n++) {
      const int k = sym[n];
      q[S6[k]] = c[k] * ir2;
      q[R6[k]] = r6[k];
      if (!correct) q[B6[k]] = 0.0;
    }
    q[VX] = v[i][0];
    q[VY] = v[i][1];
    if (nrec > VZ) q[VZ] = v[i][2];
    q[RHO] = rho[i];
    q[M] = rmass ? rmass[i] : mass[type[i]];
  }
}

// the elastic energy of local particle i, V psi(sigma) (cdsph_damage.h), and with damage D the
// damage model's free energy V ((1 - D) psi(sigma) + D psi(r)), r the residual pack_records
// computed: the pair style's energy (thermo pe, compute pe/atom)
void PairSPHRockDamage::tally_strain_energy(int i, double D, const double *r)
{
  const int t = atom->type[i];
  const double e = vol[i] * damaged_energy_density(cauchy[i], r, D, G[t], K[t]);
  if (eflag_global) eng_vdwl += e;
  if (eflag_atom) eatom[i] += e;
}

// per type pair constants of pass 2 in one flat table
void PairSPHRockDamage::type_pair_table()
{
  const int nt1 = atom->ntypes + 1;
  tpair.resize((size_t) nt1 * nt1);
  for (int a = 1; a < nt1; a++)
    for (int b = 1; b < nt1; b++) {
      TypePair &t = tpair[(size_t) a * nt1 + b];
      t.h = h[a][b];
      t.b1 = beta1[a][b];
      t.b2 = beta2[a][b];
      t.cbar = 0.5 * (cp[a] + cp[b]);
      t.iwdp = iwdp[a][b];
    }
}

/* ----------------------------------------------------------------------
   pass 2: momentum (paper Eq. 4) and, without the gradient correction, continuity (Eq. 1)
------------------------------------------------------------------------- */

template <int ND, bool CORR> void PairSPHRockDamage::momentum()
{
  using namespace RockRecord;
  double **f = atom->f;
  double *drho = atom->drho;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool pair_j = newton_pair != 0;
  const int nt1 = atom->ntypes + 1;
  const ArtificialStressFactor fac{art_eps > 0.0, art_n == 4.0, art_form == ART_EXCESS, art_n};
  const int np = npairs;
  const RockPair *const pr = pairs;
  const TypePair *const tp = tpair.data();
  double **const q = pk;
  const bool cont = !CORR && !leapfrog;    // the continuity sum here (else in stress_rates)
  double vpow = 0.0;                       // power of the artificial viscosity (> 0: dissipated)
  double apow = 0.0;                       // power of the artificial stress on the particles
  double **const x = atom->x;
  for (int n = 0; n < np; n++) {
    const RockPair &p = pr[n];
    const int i = p.i, j = p.j;
    const TypePair &t2 = tp[type[i] * nt1 + type[j]];
    const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double F = p.F;
    const double *A = q[i], *B = q[j];
    const double mi = A[M];
    const double mj = B[M];
    double vdotr = (A[VX] - B[VX]) * d[0] + (A[VY] - B[VY]) * d[1];
    if (ND == 3) vdotr += (A[VZ] - B[VZ]) * d[2];
    const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];    // as in pass 0
    const double pv = monaghan_viscosity(vdotr, rsq, t2.h, t2.b1, t2.b2, t2.cbar, A[RHO], B[RHO]);
    const double fn = fac(p.w, t2.iwdp);
    // its forces -+ mi mj F pv d on i and j do the work -mi mj F pv v_ij . d (a pair with a
    // ghost is on both ranks without newton: half each)
    const double half = (pair_j || j < nlocal) ? 1.0 : 0.5;
    vpow += half * mi * mj * F * pv * vdotr;
    // the artificial stress's forces +- mi mj F (R_a + R_b) f^n . d do the work of that force
    // on i times v_i - v_j
    if (fn != 0.0) {
      double ra[6];
      for (int k = 0; k < 6; k++)    // (a 2D record has no z slots)
        ra[k] = (ND == 3 || k == 0 || k == 1 || k == 3) ? A[R6[k]] + B[R6[k]] : 0.0;
      const double vx = A[VX] - B[VX], vy = A[VY] - B[VY];
      double w = (ra[0] * d[0] + ra[3] * d[1]) * vx + (ra[3] * d[0] + ra[1] * d[1]) * vy;
      if (ND == 3) {
        const double vz = A[VZ] - B[VZ];
        w += ra[4] * d[2] * vx + ra[5] * d[2] * vy +
            (ra[4] * d[0] + ra[5] * d[1] + ra[2] * d[2]) * vz;
      }
      apow += half * mi * mj * F * fn * w;
    }
    double fv[3];
    pair_momentum<ND, CORR>(A, B, d, mi * mj * F, fn, pv, fv);
    f[i][0] += fv[0];
    f[i][1] += fv[1];
    f[i][2] += fv[2];
    if (cont) drho[i] += mj * vdotr * F;
    if (pair_j || j < nlocal) {
      f[j][0] -= fv[0];
      f[j][1] -= fv[1];
      f[j][2] -= fv[2];
      if (cont) drho[j] += mi * vdotr * F;
    }
    if (evflag)
      ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fv[0], fv[1], fv[2], d[0], d[1], d[2]);
  }
  // the energy the artificial viscosity has dissipated and the work of the artificial stress on
  // this rank (compute pair: c_ID[1], c_ID[2])
  if (!update->setupflag) {
    visc_dissipated += vpow * update->dt;
    artstress_work += apow * update->dt;
  }
  pvector[0] = visc_dissipated;
  pvector[1] = artstress_work;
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
  nres.assign(n + 1, 1.0);
  memory->create(h, n + 1, n + 1, "pair:h");
  memory->create(beta1, n + 1, n + 1, "pair:beta1");
  memory->create(beta2, n + 1, n + 1, "pair:beta2");
  memory->create(dp, n + 1, n + 1, "pair:dp");
  memory->create(cut, n + 1, n + 1, "pair:cut");
  memory->create(ihh, n + 1, n + 1, "pair:ihh");
  memory->create(wfac, n + 1, n + 1, "pair:wfac");
  memory->create(ffac, n + 1, n + 1, "pair:ffac");
  memory->create(iwdp, n + 1, n + 1, "pair:iwdp");
  // 0 for the type pairs this style has no coefficients for (under hybrid; fix cdsph/relax)
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) h[i][j] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style sph/rock-damage [kernel cubic|wendland] [artstress eps n] [artform monaghan|excess]
                              [gradient corrected|standard]
------------------------------------------------------------------------- */

void PairSPHRockDamage::settings(int narg, char **arg)
{
  kernel = CUBIC;
  art_eps = 0.3;
  art_n = 4.0;
  art_form = ART_MONAGHAN;
  correct = 1;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kernel") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/rock-damage kernel", error);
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
        error->all(
            FLERR,
            "Pair style sph/rock-damage artstress: expected epsilon in [0,1] (0 off), got {}",
            arg[iarg + 1]);
      if (art_n <= 0.0)
        error->all(FLERR, "Pair style sph/rock-damage artstress: expected exponent n > 0, got {}",
                   arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "artform") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/rock-damage artform", error);
      if (strcmp(arg[iarg + 1], "monaghan") == 0)
        art_form = ART_MONAGHAN;
      else if (strcmp(arg[iarg + 1], "excess") == 0)
        art_form = ART_EXCESS;
      else
        error->all(FLERR,
                   "Pair style sph/rock-damage artform: expected 'monaghan' or 'excess', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "gradient") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/rock-damage gradient", error);
      if (strcmp(arg[iarg + 1], "corrected") == 0)
        correct = 1;
      else if (strcmp(arg[iarg + 1], "standard") == 0)
        correct = 0;
      else
        error->all(
            FLERR,
            "Pair style sph/rock-damage gradient: expected 'corrected' or 'standard', got '{}'",
            arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR,
                 "Pair style sph/rock-damage: unknown keyword '{}', expected kernel, artstress, "
                 "artform or gradient",
                 arg[iarg]);
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 E nu h [beta1 B1] [beta2 B2] [dp spacing]
------------------------------------------------------------------------- */

void PairSPHRockDamage::coeff(int narg, char **arg)
{
  if (narg < 3)
    utils::missing_cmd_args(FLERR, "pair_coeff sph/rock-damage (I J rho0 E nu h)", error);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  type_bounds(FLERR, arg[0], atom->ntypes, ilo, ihi, error, "Pair coeff sph/rock-damage");
  type_bounds(FLERR, arg[1], atom->ntypes, jlo, jhi, error, "Pair coeff sph/rock-damage");
  if (coeff_mix(narg, arg, ilo, ihi, jlo, jhi, setflag, error, "sph/rock-damage")) return;
  if (narg < 6)
    utils::missing_cmd_args(FLERR, "pair_coeff sph/rock-damage (I J rho0 E nu h)", error);
  const double rho0_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double e_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double nu_one = utils::numeric(FLERR, arg[4], false, lmp);
  const double h_one = utils::numeric(FLERR, arg[5], false, lmp);
  if (rho0_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: rho0 must be > 0 (kg/m^3), got {}", arg[2]);
  if (e_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: Young's modulus E must be > 0 (Pa), got {}",
               arg[3]);
  if (nu_one <= -1.0 || nu_one >= 0.5)
    error->all(FLERR, "Pair coeff sph/rock-damage: Poisson ratio nu must be in (-1, 0.5), got {}",
               arg[4]);
  if (h_one <= 0.0)
    error->all(FLERR, "Pair coeff sph/rock-damage: h must be > 0 (smoothing length, m), got {}",
               arg[5]);
  double b1 = 1.0, b2 = 2.0, dp_one = -1.0;    // paper Tables 1-3: beta1 = 1, beta2 = 2
  int iarg = 6;
  while (iarg < narg) {
    // the keyword first: a trailing extra value is an unknown keyword, not a missing argument
    if (strcmp(arg[iarg], "beta1") && strcmp(arg[iarg], "beta2") && strcmp(arg[iarg], "dp"))
      error->all(FLERR,
                 "Pair coeff sph/rock-damage: unknown keyword '{}', expected beta1, beta2 or dp",
                 arg[iarg]);
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_coeff sph/rock-damage ") + arg[iarg], error);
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
  const Elastic el = elastic_from(e_one, nu_one, rho0_one);
  auto set_type = [&](int t) {
    rho0[t] = rho0_one;
    E[t] = e_one;
    nu[t] = nu_one;
    K[t] = el.K;
    G[t] = el.G;
    cp[t] = el.cp;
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
  if (count == 0)
    error->all(FLERR, "Pair coeff sph/rock-damage: no type pair in {} {}", arg[0], arg[1]);
  // the artificial stress normalises by W(dp): with dp = h instead of the spacing it is far too
  // strong for h > dx (seen: a water jet on a rock block blew up with h = 1.2 dx and no dp)
  if (dp_one < 0.0 && art_eps > 0.0 && comm->me == 0)
    error->warning(
        FLERR,
        "Pair coeff sph/rock-damage {} {}: no 'dp' (initial particle spacing) given, the "
        "artificial stress uses dp = h = {}; give 'dp' the spacing",
        arg[0], arg[1], h_one);
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::init_style()
{
  require_si(FLERR, error, update->unit_style, "Pair style sph/rock-damage");
  phase_index = find_custom_or_die(atom, error, "phase", 1, "Pair style sph/rock-damage", 1);
  int flag, cols, ghost;
  s_index = atom->find_custom_ghost("S", flag, cols, ghost);
  if (s_index < 0 || flag != 1 || cols != 6)
    error->all(FLERR,
               "Pair style sph/rock-damage requires the per-atom array 'S' of 6 columns: "
               "include lammps-inputs/cdsph_state.inc (d2_S 6)");
  ds_index = atom->find_custom_ghost("dS", flag, cols, ghost);
  if (ds_index < 0 || flag != 1 || cols != 6)
    error->all(FLERR,
               "Pair style sph/rock-damage requires the per-atom array 'dS' of 6 columns: "
               "include lammps-inputs/cdsph_state.inc (d2_dS 6)");
  // the damage of fix cdsph/fracture mode softening, where the state has it (0 without)
  dmg_index = find_custom_optional(atom, "dmg", 0, 0, 1);
  // who advances rho and S: fix cdsph/integrate, or this style with its 'rock leapfrog'
  leapfrog = 0;
  leapfrog_groupbit = 0;
  leapfrog_fix = nullptr;
  for (auto *f : modify->get_fix_by_style("^cdsph/integrate$")) {
    auto *integ = dynamic_cast<FixCDSPHIntegrate *>(f);
    if (integ && integ->rock_leapfrog()) {
      leapfrog = 1;
      leapfrog_groupbit = integ->groupbit;
      leapfrog_fix = integ;
    }
  }
  drho_last_index = find_custom_optional(atom, "drho_last", 0, 0, 0);
  neighbor->add_request(this);

  // intact rock of a type without sph/rock-damage coefficients would have no kernel bonds at all
  // (DPs need none: they interact by contact)
  const int bad = type_without(atom, world, phase_index, ROCK, [&](int t) {
    return allocated && setflag[t][t];
  });
  if (bad)
    error->all(FLERR,
               "Pair style sph/rock-damage: intact rock particles (i_phase 1) of type {} have no "
               "pair_coeff {} {} of sph/rock-damage: give that type rho0, E, nu and h",
               bad, bad, bad);

  // Courant limit min(0.25 h, 0.3 dp) / c_p for the rock types in use (cdsph_materials.h)
  double dtmax = 0.0, tc = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] || mixable(setflag, mix_flag == ARITHMETIC, i, j)) {
        // a mixed pair (init_one, after this) takes the mean h and dp of its two types
        const bool set = !mixed_pair(setflag, mix_flag == ARITHMETIC, i, j);
        const double hij = set ? h[i][j] : mix_mean(h, i, j);
        const double dij = set ? dp[i][j] : mix_mean(dp, i, j);
        const double dt = rock_timestep(hij, dij, MAX(cp[i], cp[j]));
        if (dtmax == 0.0 || dt < dtmax) dtmax = dt;
        const double t = hij / MAX(cp[i], cp[j]);
        if (tc == 0.0 || t < tc) tc = t;
      }
  dt_limit = {dtmax, tc,
              fmt::format("sph/rock-damage: Courant limit min({} h, {} dp)/c_p = {:.6g} s",
                          ROCK_COURANT_H, ROCK_COURANT_DP, dtmax)};
  if (comm->me == 0 && dtmax > 0.0) {
    utils::logmesg(
        lmp,
        "  sph/rock-damage: kernel {}, artificial stress eps {} n {} ({}), {} velocity "
        "gradient; {} strain; Courant limit min(0.25 h, 0.3 dp)/c_p = {:.6g} s\n",
        kernel_name(kernel), art_eps, art_n, art_form == ART_EXCESS ? "excess" : "monaghan",
        correct ? "corrected" : "standard", domain->dimension == 2 ? "plane" : "3D", dtmax);
    if (timestep_exceeds(update->dt, dtmax))
      error->warning(FLERR,
                     "Pair style sph/rock-damage: timestep {} s exceeds the Courant limit "
                     "min(0.25 h, 0.3 dp)/c_p = {:.6g} s",
                     update->dt, dtmax);
  }
}

/* ----------------------------------------------------------------------
   at the first run: h and dp against the spacing (m/rho)^(1/dim) of the rock's own particles,
   the kernel support against the box (seen: h 5 m on a 0.2 m sample, a 3D run with 2D masses,
   both ending steps later in a time-step message that named neither)
------------------------------------------------------------------------- */

void PairSPHRockDamage::setup()
{
  if (setup_checked || !allocated) return;
  setup_checked = 1;
  const int dim = domain->dimension;
  const auto sp = type_spacing(atom, dim, world, phase_index, (1u << ROCK) | (1u << DP));
  if (comm->me != 0) return;
  double hmax = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) {
    if (!setflag[t][t]) continue;
    hmax = MAX(hmax, h[t][t]);
    std::string bad =
        spacing_mismatch("h", h[t][t], sp[t], dim, 0.5, 3.0, "about 1.2 (the decks' h/dx)");
    if (!bad.empty()) error->warning(FLERR, "Pair coeff sph/rock-damage {} {}: {}", t, t, bad);
    if (dp[t][t] == h[t][t]) continue;    // dp not given: pair_coeff warned already
    bad = spacing_mismatch("dp", dp[t][t], sp[t], dim, 2.0 / 3.0, 1.5,
                           "1 (dp is the initial particle spacing)");
    if (!bad.empty()) error->warning(FLERR, "Pair coeff sph/rock-damage {} {}: {}", t, t, bad);
  }
  const std::string box = support_vs_box(domain, SUPPORT * hmax);
  if (!box.empty()) error->warning(FLERR, "Pair style sph/rock-damage: h = {}: {}", hmax, box);
}

double PairSPHRockDamage::sound_speed(int phase, int type) const
{
  if (!allocated || (phase != ROCK && phase != DP) || type < 1 || type > atom->ntypes) return 0.0;
  return cp[type];
}

double PairSPHRockDamage::max_smoothing_length() const
{
  double hmax = 0.0;
  if (allocated)
    for (int i = 1; i <= atom->ntypes; i++) hmax = MAX(hmax, h[i][i]);
  return hmax;
}

double PairSPHRockDamage::init_one(int i, int j)
{
  did_mix = false;    // under pair hybrid nothing resets it between type pairs
  if (setflag[i][j] == 0 && !mixed_pair(setflag, mix_flag == ARITHMETIC, i, j))
    unset_pair(FLERR, error, "sph/rock-damage", i, j);
  if (mixed_pair(setflag, mix_flag == ARITHMETIC, i, j)) {
    check_mix_sources(FLERR, error, "sph/rock-damage", setflag, i, j);
    did_mix = true;
    // particles of two spacings: the mean smoothing length and spacing of the two types
    h[i][j] = mix_mean(h, i, j);
    dp[i][j] = mix_mean(dp, i, j);
    beta1[i][j] = mix_mean(beta1, i, j);
    beta2[i][j] = mix_mean(beta2, i, j);
    cut[i][j] = SUPPORT * h[i][j];
  }
  h[j][i] = h[i][j];
  beta1[j][i] = beta1[i][j];
  beta2[j][i] = beta2[i][j];
  dp[j][i] = dp[i][j];
  cut[j][i] = cut[i][j];
  const int dim = domain->dimension;
  const double sig = kernel_sigma(kernel, dim);
  const double wd = kernel_shape(kernel, dp[i][j] / h[i][j]);
  w_self = kernel_shape(kernel, 0.0);
  ihh[i][j] = ihh[j][i] = 1.0 / h[i][j];
  wfac[i][j] = wfac[j][i] = sig / pow(h[i][j], dim);
  ffac[i][j] = ffac[j][i] = sig / pow(h[i][j], dim + 2);
  iwdp[i][j] = iwdp[j][i] = (wd > 0.0) ? 1.0 / wd : 0.0;
  // W(dp) = 0 beyond the support: the artificial stress would be off without a word
  if (wd <= 0.0 && art_eps > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair sph/rock-damage {} {}: dp = {} is beyond the kernel support 2h = {}: "
                   "the artificial stress is off for this pair (give dp the particle spacing)",
                   i, j, dp[i][j], SUPPORT * h[i][j]);
  // a smoothing length of many spacings (seen: h 5 m on a 0.2 m sample) smears the stress over
  // the sample and reaches beyond small boxes
  if (dp[i][j] > 0.0 && h[i][j] > 3.0 * dp[i][j] && comm->me == 0)
    error->warning(FLERR,
                   "Pair sph/rock-damage {} {}: h = {} is {:.3g} particle spacings (dp {}): "
                   "expected about 1.2 (the decks' h/dx)",
                   i, j, h[i][j], h[i][j] / dp[i][j], dp[i][j]);
  return cut[i][j];
}

/* ---------------------------------------------------------------------- */

void PairSPHRockDamage::write_restart_settings(FILE *fp)
{
  double s[5] = {(double) kernel, art_eps, art_n, (double) correct, (double) art_form};
  fwrite(s, sizeof(double), 5, fp);
}

void PairSPHRockDamage::read_restart_settings(FILE *fp)
{
  double s[5];
  if (comm->me == 0) utils::sfread(FLERR, s, sizeof(double), 5, fp, nullptr, error);
  MPI_Bcast(s, 5, MPI_DOUBLE, 0, world);
  kernel = (int) s[0];
  art_eps = s[1];
  art_n = s[2];
  correct = (int) s[3];
  art_form = (int) s[4];
}

void PairSPHRockDamage::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++) {
    double t[3] = {rho0[i], E[i], nu[i]};
    fwrite(t, sizeof(double), 3, fp);
  }
  write_pair_values(fp, n, setflag, {h, beta1, beta2, dp}, mix_flag == ARITHMETIC);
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
      const Elastic el = elastic_from(E[i], nu[i], rho0[i]);
      K[i] = el.K;
      G[i] = el.G;
      cp[i] = el.cp;
    }
  }
  read_pair_values(fp, n, setflag, {h, beta1, beta2, dp}, me, world, error);
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++)
      if (setflag[i][j]) cut[i][j] = SUPPORT * h[i][j];
}

void *PairSPHRockDamage::extract(const char *str, int &dim)
{
  // per-type material constants for scripts and fixes such as fix adapt; the CDSPH styles ask
  // each other through CDSPH::PhysicsStyle and the typed accessors instead
  dim = 1;
  if (strcmp(str, "rho0") == 0) return (void *) rho0;
  if (strcmp(str, "K") == 0) return (void *) K;
  if (strcmp(str, "G") == 0) return (void *) G;
  dim = 2;
  if (strcmp(str, "h") == 0) return (void *) h;    // smoothing length per type pair
  dim = 0;
  if (strcmp(str, "kernel") == 0) return (void *) &kernel;    // CDSPH::CUBIC or WENDLAND
  return nullptr;
}

/* ---------------------------------------------------------------------- */

// COMM_S: S (and v with the leapfrog update); COMM_B: B (with the correction) and, with the
// leapfrog update, the advanced S and rho
int PairSPHRockDamage::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  double **S = atom->darray[s_index];
  const int *sym;
  const int nsym = RockRecord::sym_components(domain->dimension, sym);
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const int i = list[ii];
    if (commflag == COMM_S) {
      for (int k = 0; k < 6; k++) buf[m++] = S[i][k];
      if (leapfrog)
        for (int k = 0; k < 3; k++) buf[m++] = atom->v[i][k];
    } else if (commflag == COMM_SR) {
      for (int k = 0; k < 6; k++) buf[m++] = S[i][k];
      buf[m++] = atom->rho[i];
    } else {
      if (correct)
        for (int n = 0; n < nsym; n++) buf[m++] = pk[i][RockRecord::B6[sym[n]]];
      if (leapfrog) {
        for (int k = 0; k < 6; k++) buf[m++] = S[i][k];
        buf[m++] = atom->rho[i];
      }
    }
  }
  return m;
}

void PairSPHRockDamage::unpack_forward_comm(int n, int first, double *buf)
{
  double **S = atom->darray[s_index];
  const int *sym;
  const int nsym = RockRecord::sym_components(domain->dimension, sym);
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (commflag == COMM_S) {
      for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
      if (leapfrog)
        for (int k = 0; k < 3; k++) atom->v[i][k] = buf[m++];
    } else if (commflag == COMM_SR) {
      for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
      atom->rho[i] = buf[m++];
    } else {
      if (correct)
        for (int n = 0; n < nsym; n++) pk[i][RockRecord::B6[sym[n]]] = buf[m++];
      if (leapfrog) {
        for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
        atom->rho[i] = buf[m++];
      }
    }
  }
}

int PairSPHRockDamage::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < nacc; k++) buf[m++] = acc[i][k];
  return m;
}

void PairSPHRockDamage::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nacc; k++) acc[list[i]][k] += buf[m++];
}

double PairSPHRockDamage::memory_usage()
{
  return (double) nmax * (nacc + nrec + 7.0 + (ssm ? 7.0 : 0.0)) * sizeof(double) +
      (double) maxpairs * sizeof(RockPair);
}
