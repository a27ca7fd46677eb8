// Unit tests of the CDSPH sub-models (src/cdsph_*.h) against closed forms, conservation laws and
// symmetries, with GoogleTest as LAMMPS' own unittest/ does. Built by CMake as build/cdsph_unit
// (when GoogleTest is found) and run by tests/test_submodels.py.

#include "cdsph_contact.h"
#include "cdsph_damage.h"
#include "cdsph_fluid_terms.h"
#include "cdsph_kernels.h"
#include "cdsph_materials.h"
#include "cdsph_phase.h"
#include "cdsph_rock_terms.h"
#include "cdsph_strength.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CDSPH;

namespace {

// sums over a square (cube) lattice of spacing s = 0.1 h around the origin, offset by (ox, oy, oz)
// so that the origin is no lattice point: sum V W, sum V grad W and sum V (x_b - x_a) (x) grad W
struct LatticeSums {
  double w = 0.0, g[3] = {0.0, 0.0, 0.0}, m[3][3] = {{0.0}};
};

LatticeSums lattice_sums(int kernel, int dim, double h, const double off[3])
{
  LatticeSums out;
  const double s = 0.1 * h;
  const int n = 21;    // 2h / 0.1h + 1
  const double vol = std::pow(s, dim);
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); k++) {
        const double x[3] = {i * s + off[0], j * s + off[1], dim == 3 ? k * s + off[2] : 0.0};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        out.w += vol * kernel_w(kernel, dim, r, h);
        if (r == 0.0) continue;
        // grad_a W_ab with x_a at the origin and x_b = x: d = x_a - x_b = -x
        const double dwdr = kernel_dw(kernel, dim, r, h);
        for (int a = 0; a < 3; a++) {
          const double ga = -x[a] / r * dwdr;
          out.g[a] += vol * ga;
          for (int b = 0; b < 3; b++) out.m[b][a] += vol * x[b] * ga;
        }
      }
  return out;
}

}    // namespace

// a kernel integrates to 1 and its gradient to 0, and sum V (x_b - x_a) (x) grad_a W = I (the
// first-order consistency the gradient correction restores at free surfaces): a lattice of
// spacing 0.1 h integrates a C2 kernel to about 1e-4
TEST(Kernels, NormalisationAndGradientOnALattice)
{
  const double off[3] = {0.013, 0.029, 0.041};
  for (int kernel : {CUBIC, WENDLAND})
    for (int dim : {2, 3}) {
      const LatticeSums s = lattice_sums(kernel, dim, 0.7, off);
      EXPECT_NEAR(s.w, 1.0, 1e-3) << kernel_name(kernel) << " " << dim << "D";
      for (int a = 0; a < dim; a++) {
        EXPECT_NEAR(s.g[a], 0.0, 1e-3);
        for (int b = 0; b < dim; b++) EXPECT_NEAR(s.m[a][b], a == b ? 1.0 : 0.0, 2e-3);
      }
    }
}

// dW/dr is the derivative of W (central difference), w'(q)/q times q in the hot-loop form, and
// zero at and beyond the support 2h
TEST(Kernels, DerivativeAndSupport)
{
  for (int kernel : {CUBIC, WENDLAND})
    for (int dim : {2, 3}) {
      const double h = 1.3;
      for (double q : {0.2, 0.7, 0.999, 1.0, 1.4, 1.9}) {
        const double r = q * h, e = 1e-6 * h;
        const double num =
            (kernel_w(kernel, dim, r + e, h) - kernel_w(kernel, dim, r - e, h)) / (2.0 * e);
        EXPECT_NEAR(kernel_dw(kernel, dim, r, h), num, 1e-6 * std::fabs(num) + 1e-9);
      }
      EXPECT_EQ(kernel_w(kernel, dim, 2.0 * h, h), 0.0);
      EXPECT_EQ(kernel_w(kernel, dim, 2.5 * h, h), 0.0);
      EXPECT_DOUBLE_EQ(kernel_shape(kernel, 0.0), 1.0);
    }
  EXPECT_EQ(kernel_from_name("wendland"), WENDLAND);
  EXPECT_EQ(kernel_from_name("gauss"), -1);
}

// Tait: the inverse EOS inverts; B = c0^2 rho0 / 7; the hydrostatic slope is -rho0 d rho / d P
TEST(Materials, Tait)
{
  const double rho0 = 1000.0, c0 = 40.0, B = tait_B(c0, rho0);
  EXPECT_DOUBLE_EQ(B, 40.0 * 40.0 * 1000.0 / 7.0);
  for (double rho : {990.0, 1000.0, 1012.5}) {
    const double p = tait_pressure(rho, rho0, B);
    EXPECT_NEAR(tait_density(p, rho0, B), rho, 1e-9 * rho);
    const double e = 1e-4;
    const double drdp =
        (tait_density(p + e * B, rho0, B) - tait_density(p - e * B, rho0, B)) / (2.0 * e * B);
    EXPECT_NEAR(tait_hydrostatic_slope(rho, rho0, B, p), -rho0 * drdp, 1e-6 * rho0 * drdp);
  }
  // small-density-change limit: dP/drho = c0^2
  EXPECT_NEAR(tait_pressure(1000.001, rho0, B) / 0.001, c0 * c0, 1e-3 * c0 * c0);
}

// elasticity: E = 9 K G / (3 K + G), nu = (3K - 2G)/(2 (3K + G)); c_p by hand for the paper's
// intact sample (E 6.12 GPa, nu 0.25, rho 2600: K = 4.08 GPa, G = 2.448 GPa, c_p = sqrt(7.344e9 / 2600) = 1680.66 m/s)
TEST(Materials, Elastic)
{
  const Elastic m = elastic_from(6.12e9, 0.25, 2600.0);
  EXPECT_NEAR(m.K, 4.08e9, 1.0);
  EXPECT_NEAR(m.G, 2.448e9, 1.0);
  EXPECT_NEAR(9.0 * m.K * m.G / (3.0 * m.K + m.G), 6.12e9, 1.0);
  EXPECT_NEAR(m.cp, std::sqrt((4.08e9 + 4.0 / 3.0 * 2.448e9) / 2600.0), 1e-9);
  EXPECT_NEAR(m.cp, 1680.66, 0.01);
  EXPECT_NEAR(rock_pressure(m.K, 2600.0 * 1.001, 2600.0), 4.08e6, 1.0);
  // time steps: the spacing rule takes over above h = 1.2 dp
  EXPECT_DOUBLE_EQ(rock_timestep(1.2, 1.0, 2.0), 0.25 * 1.2 / 2.0);
  EXPECT_DOUBLE_EQ(rock_timestep(1.5, 1.0, 2.0), 0.3 * 1.0 / 2.0);
  EXPECT_DOUBLE_EQ(water_timestep(0.02, 40.0), 0.15 * 0.02 / 40.0);
  EXPECT_DOUBLE_EQ(contact_timestep(2.0, 8.0), 0.2 * 0.5);
}

// Jaumann rate: a rigid rotation (eps_dot = 0) only rotates S: the invariants tr(S) and S:S do
// not change (tr dS = 0 and S:dS = 0); a pure shear gives 2 G eps_dot
TEST(RockTerms, JaumannRate)
{
  const double S[6] = {3.0e6, -1.0e6, -2.0e6, 1.5e6, 0.7e6, -0.4e6};
  const double w = 0.37;    // rad/s about z
  const double Lrot[9] = {0.0, -w, 0.0, w, 0.0, 0.0, 0.0, 0.0, 0.0};
  double dS[6];
  jaumann_rate(Lrot, S, 1.0e9, dS);
  EXPECT_NEAR(dS[0] + dS[1] + dS[2], 0.0, 1e-9);
  const double sds = S[0] * dS[0] + S[1] * dS[1] + S[2] * dS[2] +
      2.0 * (S[3] * dS[3] + S[4] * dS[4] + S[5] * dS[5]);
  EXPECT_NEAR(sds / (1e12 * w), 0.0, 1e-12);
  // in-plane rotation of the xy block: d(Sxx)/dt = -2 w Sxy (S Omega^T + Omega S)
  EXPECT_NEAR(dS[0], -2.0 * w * S[3], 1e-6);
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const double g = 1e-3;
  const double Lshear[9] = {0.0, g, 0.0, g, 0.0, 0.0, 0.0, 0.0, 0.0};
  jaumann_rate(Lshear, zero, 2.0e9, dS);
  EXPECT_DOUBLE_EQ(dS[3], 2.0 * 2.0e9 * g);
  EXPECT_DOUBLE_EQ(dS[0], 0.0);
}

// principal stresses: descending, of -p I + S; the artificial stress acts on the positive ones
// only, and its 2D closed form equals the Jacobi path of the general case
TEST(RockTerms, PrincipalAndArtificialStress)
{
  const double S[6] = {2.0, -1.0, -1.0, 1.0, 0.0, 0.0};
  double ev[3];
  principal_stresses(S, 0.5, ev);
  // -p I + S = [[1.5, 1, 0], [1, -1.5, 0], [0, 0, -1.5]]: +-sqrt(1.5^2 + 1) and -1.5
  EXPECT_NEAR(ev[0], std::sqrt(3.25), 1e-12);
  EXPECT_NEAR(ev[1], -1.5, 1e-12);
  EXPECT_NEAR(ev[2], -std::sqrt(3.25), 1e-12);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 50; n++) {
    double c[6] = {u(gen), u(gen), u(gen), u(gen), 0.0, 0.0};
    double r2d[6], r3d[6];
    artificial_stress(c, -0.3, r2d);
    c[4] = 1e-300;    // forces the Jacobi path on the same tensor
    artificial_stress(c, -0.3, r3d);
    for (int k = 0; k < 6; k++) EXPECT_NEAR(r2d[k], r3d[k], 1e-12);
    // compression only: no artificial stress
    const double comp[6] = {-1.0 - std::fabs(c[0]), -1.0 - std::fabs(c[1]), -1.0, 0.1, 0.0, 0.0};
    artificial_stress(comp, -0.3, r2d);
    for (int k = 0; k < 6; k++) EXPECT_EQ(r2d[k], 0.0);
  }
}

// the momentum pair term is antisymmetric (a, b, d) -> (b, a, -d): momentum is exact; the 2D
// specialisation equals the 3D one with the z components zero
TEST(RockTerms, PairMomentumAntisymmetryAnd2D)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 20; n++) {
    double A[RockRecord::SIZE], B[RockRecord::SIZE];
    for (int k = 0; k < RockRecord::SIZE; k++) A[k] = u(gen), B[k] = u(gen);
    const double d[3] = {u(gen), u(gen), u(gen)}, md[3] = {-d[0], -d[1], -d[2]};
    double fab[3], fba[3];
    pair_momentum<3, true>(A, B, d, -2.0, 0.3, 0.1, fab);
    pair_momentum<3, true>(B, A, md, -2.0, 0.3, 0.1, fba);
    for (int a = 0; a < 3; a++) EXPECT_NEAR(fab[a], -fba[a], 1e-12);
    pair_momentum<3, false>(A, B, d, -2.0, 0.3, 0.1, fab);
    pair_momentum<3, false>(B, A, md, -2.0, 0.3, 0.1, fba);
    for (int a = 0; a < 3; a++) EXPECT_NEAR(fab[a], -fba[a], 1e-12);
    // 2D: zero every z component, compare with 3D
    using namespace RockRecord;
    for (int k : {VZ, SZZ, SXZ, SYZ, RZZ, RXZ, RYZ, BZZ, BXZ, BYZ}) A[k] = B[k] = 0.0;
    const double d2[3] = {d[0], d[1], 0.0};
    double f2[3], f3[3];
    for (bool corr : {true, false}) {
      if (corr) {
        pair_momentum<2, true>(A, B, d2, 1.5, 0.2, 0.05, f2);
        pair_momentum<3, true>(A, B, d2, 1.5, 0.2, 0.05, f3);
      } else {
        pair_momentum<2, false>(A, B, d2, 1.5, 0.2, 0.05, f2);
        pair_momentum<3, false>(A, B, d2, 1.5, 0.2, 0.05, f3);
      }
      for (int a = 0; a < 2; a++) EXPECT_NEAR(f2[a], f3[a], 1e-12);
      EXPECT_EQ(f2[2], 0.0);
    }
  }
}

// Monaghan's viscosity acts on approaching pairs only
TEST(RockTerms, Viscosity)
{
  EXPECT_EQ(monaghan_viscosity(+1.0, 1.0, 1.0, 1.0, 2.0, 100.0, 1.0, 1.0), 0.0);
  const double mu = 1.0 * -1.0 / (1.0 + 0.01);
  EXPECT_DOUBLE_EQ(monaghan_viscosity(-1.0, 1.0, 1.0, 1.0, 2.0, 100.0, 1.0, 1.0),
                   (-100.0 * mu + 2.0 * mu * mu) / 1.0);
}

// Mohr-Coulomb with tension cut-off at known stress states: uniaxial compression fails at
// UCS = 2 c sqrt(N) = 2 c cos(phi) / (1 - sin(phi)); triaxial at sigma_3 = -(UCS + N p);
// tension at w sigma_t; the strength factor scales both
TEST(Strength, MohrCoulombKnownStates)
{
  auto mc = make_strength_criterion("mohr-coulomb");
  ASSERT_TRUE(mc != nullptr);
  EXPECT_TRUE(make_strength_criterion("drucker-prager") == nullptr);
  mc->resize(2);
  const double c = 4.0e6, phi = 30.0, st = 1.5e6;
  const double p[3] = {c, phi, st};
  int which = -2;
  EXPECT_EQ(mc->set(1, p, which), "");
  EXPECT_EQ(which, -1);
  const double bad[3] = {c, 95.0, st};
  EXPECT_NE(mc->set(2, bad, which), "");
  EXPECT_EQ(which, 1);
  const double sp = std::sin(phi * M_PI / 180.0), N = (1 + sp) / (1 - sp);
  const double ucs = 2.0 * c * std::cos(phi * M_PI / 180.0) / (1.0 - sp);
  EXPECT_NEAR(mc->ucs(1), ucs, 1e-6 * ucs);
  const double below[3] = {0.0, 0.0, -0.999 * ucs}, above[3] = {0.0, 0.0, -1.001 * ucs};
  EXPECT_EQ(mc->test(1, below, 1.0), INTACT);
  EXPECT_EQ(mc->test(1, above, 1.0), SHEAR);
  EXPECT_EQ(mc->test(1, above, 1.1), INTACT);    // a stronger particle holds
  const double pc = 2.0e6;
  const double tri_in[3] = {-pc, -pc, -0.999 * (ucs + N * pc)};
  const double tri_out[3] = {-pc, -pc, -1.001 * (ucs + N * pc)};
  EXPECT_EQ(mc->test(1, tri_in, 1.0), INTACT);
  EXPECT_EQ(mc->test(1, tri_out, 1.0), SHEAR);
  const double ten[3] = {1.0001 * st, 0.0, 0.0}, ten_ok[3] = {0.9999 * st, 0.0, 0.0};
  EXPECT_EQ(mc->test(1, ten, 1.0), TENSILE);
  EXPECT_EQ(mc->test(1, ten_ok, 1.0), INTACT);
}

// the loading ratio is 1 exactly where test() starts to fail, for both mechanisms, and it names
// the mechanism test() names
TEST(Strength, RatioIsOneOnTheSurface)
{
  auto mc = make_strength_criterion("mohr-coulomb");
  mc->resize(1);
  const double c = 4.0e6, phi = 30.0, st = 1.5e6;
  const double p[3] = {c, phi, st};
  int which;
  ASSERT_EQ(mc->set(1, p, which), "");
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-30.0e6, 3.0e6);
  for (int n = 0; n < 2000; n++) {
    double ev[3] = {u(gen), u(gen), u(gen)};
    std::sort(ev, ev + 3, std::greater<double>());
    const double w = 0.8 + 0.4 * (n % 5) / 4.0;
    int mode;
    const double r = mc->ratio(1, ev, w, mode);
    const int t = mc->test(1, ev, w);
    EXPECT_EQ(r >= 1.0, t != INTACT) << ev[0] << " " << ev[2] << " r " << r;
    if (t != INTACT && std::fabs(r - 1.0) > 1e-12) EXPECT_EQ(mode, t);
  }
  EXPECT_NEAR(mc->onset_stress(1, TENSILE), st, 1e-9 * st);
  EXPECT_NEAR(mc->onset_stress(1, SHEAR), mc->ucs(1), 1e-9 * mc->ucs(1));
}

// linear softening: the equivalent stress (1 - D) kappa falls linearly from 1 at kappa = 1 to 0
// at kf, and the energy it releases up to kf in uniaxial tension is G_f / b (the crack band's
// energy per unit volume)
TEST(Damage, LinearSofteningAndItsEnergy)
{
  const double E = 6.0e9, G = 50.0, f = 2.5e6, b = 0.002;
  const double kf = softening_kappa_f(E, G, f, b);
  EXPECT_NEAR(kf, 2.0 * E * G / (f * f * b), 1e-12 * kf);
  EXPECT_EQ(softening_damage(0.7, kf), 0.0);
  EXPECT_EQ(softening_damage(1.0, kf), 0.0);
  EXPECT_EQ(softening_damage(kf, kf), 1.0);
  for (double x : {0.1, 0.25, 0.5, 0.9}) {
    const double k = 1.0 + x * (kf - 1.0);
    EXPECT_NEAR((1.0 - softening_damage(k, kf)) * k, 1.0 - x, 1e-12);
  }
  // uniaxial tension sigma_xx = kappa f (the effective stress grows with the strain): the energy
  // released, (psi(sigma) - psi(r)) dD with r = 0 in tension, sums to G_f / b from kappa = 1 to
  // kf (midpoint rule in kappa, 1e5 steps: 1e-8); psi of a uniaxial stress is sigma^2 / 2E
  const double nu = 0.25, Gs = E / (2 * (1 + nu)), K = E / (3 * (1 - 2 * nu));
  const int n = 100000;
  double sum = 0.0;
  for (int k = 0; k < n; k++) {
    const double k0 = 1.0 + (kf - 1.0) * k / n, k1 = 1.0 + (kf - 1.0) * (k + 1) / n;
    const double km = 0.5 * (k0 + k1);
    const double c[6] = {km * f, 0.0, 0.0, 0.0, 0.0, 0.0};
    sum += damage_dissipation(c, softening_damage(k1, kf) - softening_damage(k0, kf), 3.0, Gs, K);
  }
  EXPECT_NEAR(sum, G / b, 1e-6 * G / b);
  const double uni[6] = {f, 0.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(elastic_energy_density(uni, Gs, K), f * f / (2 * E), 1e-9 * f * f / E);
  // the free energy of a damaged particle in tension is (1 - D) psi; in hydrostatic compression
  // all of it stays (the residual keeps it)
  const double t1[6] = {f, 0.0, 0.0, 0.0, 0.0, 0.0};
  double nom[6], res[6];
  damaged_stress(t1, 0.3, 3.0, nom, res);
  EXPECT_NEAR(damaged_energy_density(t1, res, 0.3, Gs, K), 0.7 * elastic_energy_density(t1, Gs, K),
              1e-9 * f * f / E);
  const double hyd[6] = {-f, -f, -f, 0.0, 0.0, 0.0};
  damaged_stress(hyd, 1.0, 3.0, nom, res);
  EXPECT_NEAR(damaged_energy_density(hyd, res, 1.0, Gs, K), elastic_energy_density(hyd, Gs, K),
              1e-9 * f * f / E);
  EXPECT_NEAR(damage_dissipation(hyd, 1.0, 3.0, Gs, K), 0.0, 1e-9 * f * f / E);
  // a band too wide for the energy cannot soften
  EXPECT_EQ(softening_damage(1.0001, 0.9), 1.0);
}

// what a broken particle keeps: compression and friction, no tension
TEST(Damage, BrokenParticleKeepsCompressionAndFriction)
{
  const double N = 3.0;    // phi = 30 deg
  const double c[6] = {-3.0e6, 1.0e6, -0.5e6, 0.7e6, 0.0, 0.2e6};
  double out[6];
  damaged_stress(c, 0.0, N, out);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(out[k], c[k], 1e-9);
  // hydrostatic compression: unchanged at D = 1
  const double hyd[6] = {-5.0e6, -5.0e6, -5.0e6, 0.0, 0.0, 0.0};
  damaged_stress(hyd, 1.0, N, out);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(out[k], hyd[k], 1e-9);
  // any tensile mean stress: nothing left at D = 1, half at D = 0.5 of the mean
  const double ten[6] = {2.0e6, 1.0e6, 0.6e6, 0.3e6, 0.1e6, 0.0};
  damaged_stress(ten, 1.0, N, out);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(out[k], 0.0, 1e-9);
  // confined compression beyond friction: the major stress capped at N times the confinement,
  // the confinement kept; uniaxial compression at a free surface: nothing left
  const double conf[6] = {-1.0e6, -10.0e6, -2.8e6, 0.0, 0.0, 0.0};
  damaged_stress(conf, 1.0, N, out);
  EXPECT_NEAR(out[0], -1.0e6, 1e-6);
  EXPECT_NEAR(out[1], -3.0e6, 1e-6);
  EXPECT_NEAR(out[2], -2.8e6, 1e-6);
  const double uni[6] = {0.0, -10.0e6, -2.8e6, 0.0, 0.0, 0.0};
  damaged_stress(uni, 1.0, N, out);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(out[k], 0.0, 1e-6);
  // rotated: the same in the principal frame (a 30 degree rotation in the xy plane)
  const double cs = std::cos(M_PI / 6), sn = std::sin(M_PI / 6);
  const double a = -1.0e6, b = -10.0e6;
  const double rot[6] = {
      a * cs * cs + b * sn * sn, a * sn * sn + b * cs * cs, -2.8e6, (a - b) * cs * sn, 0.0, 0.0};
  damaged_stress(rot, 0.5, N, out);
  const double ra = -1.0e6, rb = 0.5 * b + 0.5 * -3.0e6;
  EXPECT_NEAR(out[0], ra * cs * cs + rb * sn * sn, 1e-3);
  EXPECT_NEAR(out[1], ra * sn * sn + rb * cs * cs, 1e-3);
  EXPECT_NEAR(out[3], (ra - rb) * cs * sn, 1e-3);
  // a deviator that friction holds is kept whole
  const double held[6] = {-9.0e6, -10.0e6, -9.5e6, 0.0, 0.0, 0.0};
  damaged_stress(held, 1.0, N, out);
  for (int k = 0; k < 6; k++) EXPECT_NEAR(out[k], held[k], 1e-6);
}

// the broken part of a particle (D = 1) driven along a strain loop that opens the crack in
// tension and closes it under compression (principal strains on fixed axes, 4 x 20000 steps):
// with 'residual incremental' (damaged_stress_state, residual_return) the work of the residual
// stress equals its stored energy plus the returns' plastic work to 1e-3 of the work (the time
// discretisation); the projection r(c) of the same loop creates energy (bench/residual_energy.py)
TEST(Damage, IncrementalResidualClosesItsEnergyOnALoop)
{
  const double E = 5.74696e9, nu = 0.28, G = E / (2.0 * (1.0 + nu)),
               K = E / (3.0 * (1.0 - 2.0 * nu)), lam = K - 2.0 * G / 3.0, N = 5.828427;
  const double eps = 3.0e-3;
  const double legs[5][3] = {{0.0, 0.0, 0.0},
                             {0.0, -eps, 0.0},
                             {0.4 * eps, -eps, 0.0},
                             {0.4 * eps, 0.0, 0.0},
                             {0.1 * eps, -eps, 0.0}};
  auto stress = [&](const double *e, double *c) {
    const double tr = e[0] + e[1] + e[2];
    for (int k = 0; k < 3; k++) c[k] = lam * tr + 2.0 * G * e[k];
    c[3] = c[4] = c[5] = 0.0;
  };
  double delta[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, R[6], Rold[6] = {0, 0, 0, 0, 0, 0};
  double W = 0.0, Wp = 0.0, plastic = 0.0, e0[3] = {0.0, 0.0, 0.0};
  double Pold[6] = {0, 0, 0, 0, 0, 0};
  const int n = 20000;
  for (int l = 0; l < 4; l++)
    for (int s = 1; s <= n; s++) {
      double e1[3], c[6], nom[6], P[6];
      for (int k = 0; k < 3; k++) e1[k] = legs[l][k] + (legs[l + 1][k] - legs[l][k]) * s / n;
      stress(e1, c);
      plastic += residual_return(c, delta, N, G, K, R);
      damaged_stress_state(c, delta, 1.0, N, nom, R);
      damaged_stress(c, 1.0, N, P);
      for (int k = 0; k < 3; k++) {
        W += 0.5 * (R[k] + Rold[k]) * (e1[k] - e0[k]);
        Wp += 0.5 * (P[k] + Pold[k]) * (e1[k] - e0[k]);
      }
      for (int k = 0; k < 6; k++) {
        Rold[k] = R[k];
        Pold[k] = P[k];
      }
      for (int k = 0; k < 3; k++) e0[k] = e1[k];
    }
  double c[6], P[6];
  stress(e0, c);
  damaged_stress(c, 1.0, N, P);
  EXPECT_GT(plastic, 0.0);
  EXPECT_NEAR(W, elastic_energy_density(R, G, K) + plastic, 1e-3 * W);
  // the projection: its stored energy is not its work (on this loop 1.6e4 J/m^3 below it)
  EXPECT_GT(std::fabs(elastic_energy_density(P, G, K) - Wp), 0.2 * Wp);
}

// a 1D spring-dashpot collision integrated with the contact sub-models (velocity Verlet, 2000
// steps per contact) against the closed form of the damped oscillator: the largest overlap
// v0/wd exp(-zeta w t*) sin(wd t*), t* = atan(sqrt(1 - zeta^2)/zeta)/wd; undamped, the contact
// lasts pi sqrt(m_eff/k) and the particle leaves at its arrival speed
TEST(Contact, SpringDashpotClosedForm)
{
  const double m = 2.0, k = 8.0e4, v0 = 0.5;
  const double meff = contact_mass(m, m, false, true);    // against a fixed wall: m
  EXPECT_DOUBLE_EQ(meff, m);
  EXPECT_DOUBLE_EQ(contact_mass(m, m, false, false), 0.5 * m);
  for (double zeta : {0.0, 0.2}) {
    const double w = std::sqrt(k / meff), wd = w * std::sqrt(1.0 - zeta * zeta);
    const double dt = M_PI / w / 2000.0;
    double u = 0.0, v = v0, umax = 0.0, t = 0.0, tout = -1.0;    // overlap and its rate
    auto force = [&](double uu, double vv) {
      return normal_force(k, uu, zeta, meff, -vv);
    };
    double f = force(u, v);
    for (int n = 0; n < 10000 && tout < 0.0; n++) {
      v -= 0.5 * dt * f / meff;
      u += dt * v;
      f = (u > 0.0) ? force(u, v) : 0.0;
      v -= 0.5 * dt * f / meff;
      t += dt;
      umax = std::max(umax, u);
      if (u <= 0.0 && n > 10) tout = t;
    }
    const double ts = (zeta > 0.0) ? std::atan(std::sqrt(1.0 - zeta * zeta) / zeta) / wd
                                   : 0.5 * M_PI / w;
    const double uref = v0 / wd * std::exp(-zeta * w * ts) * std::sin(wd * ts);
    EXPECT_NEAR(umax, uref, 2e-3 * uref) << "zeta " << zeta;
    if (zeta == 0.0) {
      EXPECT_NEAR(tout, M_PI / w, 2e-3 * M_PI / w);
      EXPECT_NEAR(-v, v0, 1e-3 * v0);
    } else
      EXPECT_LT(-v, v0 * std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta)) * 1.2);
  }
  EXPECT_EQ(normal_force(k, 0.01, 0.5, meff, 100.0), 0.0);    // never attractive
}

// shear history: rotation into the tangent plane keeps the magnitude; the cap is mu F_n
TEST(Contact, ShearRotationAndCap)
{
  double fs[3] = {3.0, 4.0, 0.0};
  const double n[3] = {1.0, 0.0, 0.0};
  rotate_shear(fs, n);
  EXPECT_NEAR(fs[0], 0.0, 1e-14);
  EXPECT_NEAR(std::sqrt(fs[1] * fs[1] + fs[2] * fs[2]), 5.0, 1e-12);
  const double vt[3] = {0.0, 1.0, 0.0};
  increment_shear(fs, 2.0, vt);
  EXPECT_NEAR(fs[1], 5.0 - 2.0, 1e-12);
  double f2[3] = {0.0, 6.0, 8.0};
  coulomb_cap(f2, 5.0);
  EXPECT_NEAR(std::sqrt(f2[1] * f2[1] + f2[2] * f2[2]), 5.0, 1e-12);
  EXPECT_NEAR(f2[2] / f2[1], 8.0 / 6.0, 1e-12);
}

// the phase table: psi of Eqs. 7-8, contact partners, the water's roles
TEST(Phase, InteractionTable)
{
  EXPECT_TRUE(kernel_bonded(ROCK, ROCK));
  EXPECT_FALSE(kernel_bonded(ROCK, DP));
  EXPECT_TRUE(contact_partners(DP, ROCK, false));
  EXPECT_TRUE(contact_partners(DP, DP, false));
  EXPECT_FALSE(contact_partners(DP, WATER, true));
  EXPECT_FALSE(contact_partners(ROCK, ROCK, true));
  EXPECT_TRUE(contact_partners(ROCK, BOUNDARY, true));
  EXPECT_FALSE(contact_partners(ROCK, BOUNDARY, false));
  EXPECT_EQ(water_role(WATER, true, DP_REPULSION), WATER_R);
  EXPECT_EQ(water_role(ROCK, true, DP_REPULSION), SOLID_R);
  EXPECT_EQ(water_role(ROCK, false, DP_REPULSION), SKIP_R);
  EXPECT_EQ(water_role(DP, true, DP_REPULSION), REPEL_R);
  EXPECT_EQ(water_role(DP, true, DP_PRESSURE), SOLID_R);
  EXPECT_EQ(water_role(7, true, DP_PRESSURE), SKIP_R);
  EXPECT_FALSE(valid_phase(7));
}

// Eq. 18 repulsion: zero at r = r0, repulsive inside, (q^12 - q^4)/r^2 scaling
TEST(FluidTerms, Repulsion)
{
  EXPECT_NEAR(eq18_repulsion(1.0, 1.0, 3.0), 0.0, 1e-15);
  const double r = 0.5, q = 1.0 / r;
  EXPECT_NEAR(eq18_repulsion(1.0, r * r, 2.0), 2.0 * (std::pow(q, 12) - std::pow(q, 4)) / (r * r),
              1e-9);
  EXPECT_EQ(pressure_viscosity_term(1.0, 2.0, +1.0, 1.0, 5.0, 5.0, 1.0, 1.0), 3.0);
}
