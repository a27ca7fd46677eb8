/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: the terms of the SPH rock (paper Eqs. 1, 4-6), one function each.

   Symmetric tensors are stored as 6 numbers xx yy zz xy xz yz. A 2D run is plane strain: the
   tensors stay 3x3, d_z = v_z = 0.
     momentum      dv_a/dt = sum_b m_b (sigma_a/rho_a^2 + sigma_b/rho_b^2 + (R_a + R_b) f_ab^n
                             - Pi_ab I) . grad_a W_ab                      (pair_momentum)
                   with the kernel-gradient correction, sigma/rho^2 . B grad W   (Bonet & Lok 1999)
     Jaumann rate  dS/dt = 2G (eps_dot - tr(eps_dot)/3 I) + S Omega^T + Omega S   (jaumann_rate)
     art. stress   R_a = -eps sigma'_i / rho_a^2 on the positive principal stresses sigma'_i,
                   rotated back; f_ab = W(r_ab)/W(dp)  (Monaghan 2000, Gray et al. 2001)
                   (artificial_stress, artificial_stress_factor)
     art. visc.    Pi_ab = (-beta1 cbar mu_ab + beta2 mu_ab^2)/rhobar, approaching pairs only
                   (Monaghan 1992)                                     (monaghan_viscosity)
     principal stresses, descending, tension positive, shared with the strength criteria
                   (principal_stresses)
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_ROCK_TERMS_H
#define LMP_CDSPH_ROCK_TERMS_H

#include "math_eigen.h"

#include <cmath>

namespace LAMMPS_NS {
namespace CDSPH {

  inline void full3(const double *s, double m[3][3])
  {
    m[0][0] = s[0];
    m[1][1] = s[1];
    m[2][2] = s[2];
    m[0][1] = m[1][0] = s[3];
    m[0][2] = m[2][0] = s[4];
    m[1][2] = m[2][1] = s[5];
  }

  // the 6 components (xx yy zz xy xz yz) of a symmetric 3x3 matrix: the inverse of full3
  inline void sym6(const double m[3][3], double *s)
  {
    s[0] = m[0][0];
    s[1] = m[1][1];
    s[2] = m[2][2];
    s[3] = m[0][1];
    s[4] = m[0][2];
    s[5] = m[1][2];
  }

  // inverse of a 3x3 matrix; false (b untouched) when det(a) < dmin (the matrix of a particle
  // with too few neighbours: no correction there)
  inline bool invert3(const double a[3][3], double b[3][3], double dmin)
  {
    const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    const double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    const double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (!(det >= dmin)) return false;
    const double id = 1.0 / det;
    b[0][0] = c00 * id;
    b[1][0] = c01 * id;
    b[2][0] = c02 * id;
    b[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
    b[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
    b[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
    b[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
    b[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
    b[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
    return true;
  }

  // principal values of the stress -p I + s (s: 6 components), descending, tension positive
  inline void principal_stresses(const double *s, double p, double *ev)
  {
    double m[3][3] = {{s[0] - p, s[3], s[4]}, {s[3], s[1] - p, s[5]}, {s[4], s[5], s[2] - p}};
    double evec[3][3];
    MathEigen::jacobi3(m, ev, evec, -1);    // -1: decreasing order
  }

  // R = -eps sigma'_i / rho^2 for the positive principal stresses sigma'_i of the Cauchy stress
  // c, rotated back (e = -eps / rho^2); closed form when xz = yz = 0 (always in 2D), Jacobi
  // otherwise
  inline void artificial_stress(const double *c, double e, double *r)
  {
    if (c[4] == 0.0 && c[5] == 0.0) {
      const double mean = 0.5 * (c[0] + c[1]);
      const double half = 0.5 * (c[0] - c[1]);
      const double rad = sqrt(half * half + c[3] * c[3]);
      const double l1 = mean + rad, l2 = mean - rad;
      const double r1 = (l1 > 0.0) ? e * l1 : 0.0;
      const double r2 = (l2 > 0.0) ? e * l2 : 0.0;
      // R = r2 I + (r1 - r2) P1 with the projector P1 = (M - l2 I) / (l1 - l2) on l1's
      // eigenvector (no trigonometry); a double eigenvalue has r1 = r2 and R = r1 I
      if (rad > 0.0 && r1 != r2) {
        const double q = (r1 - r2) / (2.0 * rad);
        r[0] = r2 + q * (c[0] - l2);
        r[1] = r2 + q * (c[1] - l2);
        r[3] = q * c[3];
      } else {
        r[0] = r[1] = r1;
        r[3] = 0.0;
      }
      r[2] = (c[2] > 0.0) ? e * c[2] : 0.0;
      r[4] = r[5] = 0.0;
      return;
    }
    double m[3][3];
    full3(c, m);
    double ev[3], evec[3][3];
    MathEigen::jacobi3(m, ev, evec);    // eigenvector k is the column evec[.][k]
    double out[3][3] = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    for (int k = 0; k < 3; k++) {
      if (ev[k] <= 0.0) continue;
      const double rk = e * ev[k];
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) out[a][b] += rk * evec[a][k] * evec[b][k];
    }
    sym6(out, r);
  }

  // f^n with f = W(r)/W(dp) = w * iwdp; the excess form keeps only the part above its value at
  // the initial spacing, so that the term vanishes on the undisturbed lattice
  struct ArtificialStressFactor {
    bool on, n4, excess;
    double n;
    inline double operator()(double w, double iwdp) const
    {
      if (!on) return 0.0;
      const double qq = w * iwdp;
      double fn;
      if (n4) {
        const double q2 = qq * qq;
        fn = q2 * q2;
      } else
        fn = pow(qq, n);
      if (excess) fn = (fn > 1.0) ? fn - 1.0 : 0.0;
      return fn;
    }
  };

  // Pi_ab of Monaghan's viscosity; branch-free (the sign of v.r is random from pair to pair, a
  // branch on it mispredicts), mu = 0 for separating pairs gives exactly Pi = 0
  inline double monaghan_viscosity(double vdotr, double rsq, double h, double beta1, double beta2,
                                   double cbar, double rhoa, double rhob)
  {
    const double muab = h * (vdotr < 0.0 ? vdotr : 0.0) / (rsq + 0.01 * h * h);
    return (-beta1 * cbar * muab + beta2 * muab * muab) / (0.5 * (rhoa + rhob));
  }

  // dS/dt of the deviatoric stress s (6) for the velocity gradient L (row-major 3x3) and shear
  // modulus G: 2G (eps_dot - tr/3 I) + S Omega^T + Omega S
  inline void jaumann_rate(const double *L, const double *s6, double G, double *ds)
  {
    double eps[3][3], om[3][3], s[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        eps[a][b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
        om[a][b] = 0.5 * (L[3 * a + b] - L[3 * b + a]);
      }
    full3(s6, s);
    const double tr = (eps[0][0] + eps[1][1] + eps[2][2]) / 3.0;
    const double g2 = 2.0 * G;
    double r[3][3];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double rot = 0.0;
        for (int c = 0; c < 3; c++) rot += s[a][c] * om[b][c] + om[a][c] * s[c][b];
        r[a][b] = g2 * (eps[a][b] - (a == b ? tr : 0.0)) + rot;
      }
    sym6(r, ds);
  }

  // the kernel-gradient correction: L = L_raw A^-1 when A (6: xx yy zz xy xz yz) is invertible
  // (det >= dmin; in 2D A_zz = 1); b6 receives B = A^-1 (symmetrised; identity when not
  // invertible). Returns whether the correction was applied.
  inline bool correct_gradient(const double *Lraw, const double *A6, int dim, double dmin,
                               double *L, double *b6)
  {
    double a[3][3];
    full3(A6, a);
    if (dim == 2) a[2][2] = 1.0;
    double b[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
    const bool ok = invert3(a, b, dmin);
    if (ok)
      for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
          L[3 * r + c] =
              Lraw[3 * r] * b[0][c] + Lraw[3 * r + 1] * b[1][c] + Lraw[3 * r + 2] * b[2][c];
    b6[0] = b[0][0];
    b6[1] = b[1][1];
    b6[2] = b[2][2];
    b6[3] = 0.5 * (b[0][1] + b[1][0]);
    b6[4] = 0.5 * (b[0][2] + b[2][0]);
    b6[5] = 0.5 * (b[1][2] + b[2][1]);
    return ok;
  }

  // What the momentum sum reads of a rock particle, packed in one record (the pair loop reads it
  // for j at random: one record instead of six arrays, 2D components first so that a 2D pair
  // touches 104 of its bytes): sigma/rho^2 (S), artificial stress R and correction B (each
  // xx yy zz xy xz yz), velocity, density, mass
  namespace RockRecord {
    enum {
      SXX,
      SYY,
      SXY,
      RXX,
      RYY,
      RXY,
      BXX,
      BYY,
      BXY,
      VX,
      VY,
      RHO,
      M,
      VZ,
      SZZ,
      SXZ,
      SYZ,
      RZZ,
      RXZ,
      RYZ,
      BZZ,
      BXZ,
      BYZ,
      SIZE
    };
    constexpr int S6[6] = {SXX, SYY, SZZ, SXY, SXZ, SYZ};
    constexpr int R6[6] = {RXX, RYY, RZZ, RXY, RXZ, RYZ};
    constexpr int B6[6] = {BXX, BYY, BZZ, BXY, BXZ, BYZ};
    // a 2D record ends before VZ: its slots are the in-plane ones (xx yy xy of S, R and B, the
    // in-plane velocity, density and mass)
    constexpr int size(int dim)
    {
      return dim == 2 ? VZ : SIZE;
    }
    // the symmetric-tensor components (index into S6, R6, B6) a record of dim dimensions holds
    constexpr int N_SYM2 = 3, N_SYM3 = 6;
    constexpr int SYM2[N_SYM2] = {0, 1, 3};
    constexpr int SYM3[N_SYM3] = {0, 1, 2, 3, 4, 5};
    // the components a record of dim dimensions holds: their number, and SYM2 or SYM3 in sym
    inline int sym_components(int dim, const int *&sym)
    {
      sym = dim == 2 ? SYM2 : SYM3;
      return dim == 2 ? N_SYM2 : N_SYM3;
    }
    static_assert(SXX < VZ && SYY < VZ && SXY < VZ && RXX < VZ && RYY < VZ && RXY < VZ &&
                      BXX < VZ && BYY < VZ && BXY < VZ && VX < VZ && VY < VZ && RHO < VZ && M < VZ,
                  "the 2D slots of the rock record come before VZ");
  }    // namespace RockRecord

  // The pass-1 sums of a rock particle (pair sph/rock-damage's acc, reverse-communicated), in ND
  // dimensions: the raw velocity gradient L (row a, column b), the correction matrix A = sum_b
  // V_b (x_b - x_a) (x) grad_a W (symmetric: xx yy zz xy xz yz in 3D, xx yy xy in 2D), the
  // smoothed Cauchy stress (6: xx yy zz xy xz yz) and its Shepard weight
  template <int ND> struct AccSlots {
    static constexpr int L(int a, int b) { return ND * a + b; }
    static constexpr int AXX = ND * ND, AYY = AXX + 1, AZZ = AXX + 2;
    static constexpr int AXY = ND == 3 ? AXX + 3 : AXX + 2, AXZ = AXX + 4, AYZ = AXX + 5;
    static constexpr int SIG = ND == 3 ? AXX + 6 : AXX + 3;
    static constexpr int W = SIG + 6;
    static constexpr int N = W + 1;
  };
  static_assert(AccSlots<3>::N == 22 && AccSlots<2>::N == 14, "pass-1 sums: 22 (3D), 14 (2D)");

  // a row of pass-1 sums as the 3D layout (L 3 x 3 row-major, A xx yy zz xy xz yz): the
  // components a 2D row does not hold are zero
  template <int ND> inline void acc_full(const double *o, double *L9, double *A6)
  {
    using S = AccSlots<ND>;
    for (int k = 0; k < 9; k++) L9[k] = 0.0;
    for (int a = 0; a < ND; a++)
      for (int b = 0; b < ND; b++) L9[3 * a + b] = o[S::L(a, b)];
    A6[0] = o[S::AXX];
    A6[1] = o[S::AYY];
    A6[3] = o[S::AXY];
    if (ND == 3) {
      A6[2] = o[S::AZZ];
      A6[4] = o[S::AXZ];
      A6[5] = o[S::AYZ];
    } else
      A6[2] = A6[4] = A6[5] = 0.0;
  }

  // (T . g)_a for a symmetric tensor T given by its 6 record slots and a vector g, in ND
  // dimensions; accumulates in a fixed order (x, y, then z)
  template <int ND> inline double sym_row(double txa, double txy, double txz, const double *g)
  {
    double s = txa * g[0] + txy * g[1];
    if (ND == 3) s += txz * g[2];
    return s;
  }

  // pair force f (on a, minus on b) of the momentum equation for the pair a, b with
  // d = x_a - x_b, F = (dW/dr)/r, fn = f_ab^n, pv = Pi_ab; CORR: sigma/rho^2 . B grad W
  template <int ND, bool CORR>
  inline void pair_momentum(const double *A, const double *B, const double *d, double mimjF,
                            double fn, double pv, double *f)
  {
    using namespace RockRecord;
    // t = (R_a + R_b) f^n - Pi I (+ sigma_a/rho_a^2 + sigma_b/rho_b^2 without the correction)
    double t[6];
    for (int k = 0; k < 6; k++) {
      if (ND == 2 && (k == 2 || k == 4 || k == 5)) {    // t_zz, t_xz, t_yz: no in-plane force
        t[k] = 0.0;
        continue;
      }
      const double r = (A[R6[k]] + B[R6[k]]) * fn;
      t[k] = CORR ? r : A[S6[k]] + B[S6[k]] + r;
    }
    t[0] -= pv;
    t[1] -= pv;
    if (ND == 3) t[2] -= pv;
    // rows x, y, z of t . d, then sigma/rho^2 . (B grad W) of a and b
    const int row[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
    double ga[3] = {0.0, 0.0, 0.0}, gb[3] = {0.0, 0.0, 0.0};
    if (CORR)
      for (int a = 0; a < ND; a++) {
        // (a 2D record has no z slots: sym_row<2> does not use its third argument)
        ga[a] =
            sym_row<ND>(A[B6[row[a][0]]], A[B6[row[a][1]]], ND == 3 ? A[B6[row[a][2]]] : 0.0, d);
        gb[a] =
            sym_row<ND>(B[B6[row[a][0]]], B[B6[row[a][1]]], ND == 3 ? B[B6[row[a][2]]] : 0.0, d);
      }
    for (int a = 0; a < 3; a++) {
      if (a >= ND) {
        f[a] = 0.0;
        continue;
      }
      double s = sym_row<ND>(t[row[a][0]], t[row[a][1]], t[row[a][2]], d);
      if (CORR) {
        s += A[S6[row[a][0]]] * ga[0];
        s += A[S6[row[a][1]]] * ga[1];
        if (ND == 3) s += A[S6[row[a][2]]] * ga[2];
        s += B[S6[row[a][0]]] * gb[0];
        s += B[S6[row[a][1]]] * gb[1];
        if (ND == 3) s += B[S6[row[a][2]]] * gb[2];
      }
      f[a] = mimjF * s;
    }
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
