/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: kernel math and per-atom state shared by every style of the package.

   Both kernels have compact support 2h, where h is the smoothing length of the paper
   (q = r/h, W = sigma_d / h^d * w(q), dW/dr = sigma_d / h^(d+1) * w'(q)).

   cubic    : Monaghan & Lattanzio (1985) B-spline, the paper's kernel
              w = 1 - 1.5 q^2 + 0.75 q^3 (q < 1),  0.25 (2 - q)^3 (1 <= q < 2)
              sigma_2 = 10 / (7 pi),  sigma_3 = 1 / pi
   wendland : Wendland C2 (Wendland 1995, Dehnen & Aly 2012)
              w = (1 - q/2)^4 (2 q + 1) (q < 2)
              sigma_2 = 7 / (4 pi),  sigma_3 = 21 / (16 pi)
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_KERNEL_H
#define LMP_CDSPH_KERNEL_H

#include "atom.h"
#include "error.h"
#include "math_const.h"
#include "utils.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <mpi.h>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace CDSPH {

  enum KernelType { CUBIC = 0, WENDLAND = 1 };

  // view of LAMMPS' contiguous x, v, f arrays for the hot loops
  struct dbl3 {
    double x, y, z;
  };

  // particle phases stored in the per-atom integer "phase" (fix property/atom i_phase)
  enum Phase { WATER = 0, ROCK = 1, DP = 2, BOUNDARY = 3, NPHASE = 4 };

  inline const char *phase_name(int p)
  {
    static const char *names[] = {"water", "rock (IP)", "discontinuous (DP)", "boundary"};
    return (p >= 0 && p < NPHASE) ? names[p] : "unknown";
  }

  // parse "cubic" or "wendland"; -1 otherwise
  inline int kernel_from_name(const char *name)
  {
    if (strcmp(name, "cubic") == 0) return CUBIC;
    if (strcmp(name, "wendland") == 0) return WENDLAND;
    return -1;
  }

  inline const char *kernel_name(int k)
  { return k == WENDLAND ? "wendland" : "cubic"; }

  // normalisation sigma_d (without the 1/h^d factor)
  inline double kernel_sigma(int kernel, int dim)
  {
    using MathConst::MY_PI;
    if (kernel == WENDLAND) return (dim == 3) ? 21.0 / (16.0 * MY_PI) : 7.0 / (4.0 * MY_PI);
    return (dim == 3) ? 1.0 / MY_PI : 10.0 / (7.0 * MY_PI);
  }

  // support radius in units of h
  constexpr double SUPPORT = 2.0;

  // dimensionless shape w(q) and derivative w'(q); zero for q >= 2
  template <int KERNEL> inline void shape(double q, double &w, double &dw)
  {
    if (KERNEL == WENDLAND) {
      if (q >= 2.0) {
        w = dw = 0.0;
        return;
      }
      const double s = 1.0 - 0.5 * q;
      const double s3 = s * s * s;
      w = s3 * s * (2.0 * q + 1.0);
      dw = -5.0 * q * s3;
    } else {
      if (q < 1.0) {
        w = 1.0 - q * q * (1.5 - 0.75 * q);
        dw = q * (2.25 * q - 3.0);
      } else if (q < 2.0) {
        const double s = 2.0 - q;
        w = 0.25 * s * s * s;
        dw = -0.75 * s * s;
      } else {
        w = dw = 0.0;
      }
    }
  }

  // w(q) and w'(q)/q, for gradients grad W = x * sigma / h^(d+2) * w'(q)/q without a 1/r;
  // only the outer shell of the cubic spline divides
  template <int KERNEL> inline void shape_q(double q, double &w, double &dwq)
  {
    if (KERNEL == WENDLAND) {
      if (q >= 2.0) {
        w = dwq = 0.0;
        return;
      }
      const double s = 1.0 - 0.5 * q;
      const double s3 = s * s * s;
      w = s3 * s * (2.0 * q + 1.0);
      dwq = -5.0 * s3;
    } else {
      if (q < 1.0) {
        w = 1.0 - q * q * (1.5 - 0.75 * q);
        dwq = 2.25 * q - 3.0;
      } else if (q < 2.0) {
        const double s = 2.0 - q;
        w = 0.25 * s * s * s;
        dwq = -0.75 * s * s / q;
      } else {
        w = dwq = 0.0;
      }
    }
  }

  // shape_q for 0 < q < 2, the caller having checked r < 2h
  template <int KERNEL> inline void shape_in(double q, double &w, double &dwq)
  {
    if (KERNEL == WENDLAND) {
      const double s = 1.0 - 0.5 * q;
      const double s3 = s * s * s;
      w = s3 * s * (2.0 * q + 1.0);
      dwq = -5.0 * s3;
    } else {
      if (q < 1.0) {
        w = 1.0 - q * q * (1.5 - 0.75 * q);
        dwq = 2.25 * q - 3.0;
      } else {
        const double s = 2.0 - q;
        w = 0.25 * s * s * s;
        dwq = -0.75 * s * s / q;
      }
    }
  }

  // run-time dispatch for code off the hot path
  inline void shape(int kernel, double q, double &w, double &dw)
  {
    if (kernel == WENDLAND)
      shape<WENDLAND>(q, w, dw);
    else
      shape<CUBIC>(q, w, dw);
  }

  inline void shape_q(int kernel, double q, double &w, double &dwq)
  {
    if (kernel == WENDLAND)
      shape_q<WENDLAND>(q, w, dwq);
    else
      shape_q<CUBIC>(q, w, dwq);
  }

  // W(r) for smoothing length h in dimension dim
  inline double kernel_w(int kernel, int dim, double r, double h)
  {
    double w, dw;
    shape(kernel, r / h, w, dw);
    return kernel_sigma(kernel, dim) * w / std::pow(h, dim);
  }

  // true when the time step dt exceeds a style's stability limit; a deck that sets dt by the
  // style's own formula lands on the limit up to the last digit, which is not a violation
  inline bool timestep_exceeds(double dt, double limit)
  { return dt > limit * (1.0 + 1.0e-6); }

  // Tait equation of state P = B ((rho/rho0)^7 - 1), B = c0^2 rho0 / 7
  inline double tait_pressure(double rho, double rho0, double B)
  {
    const double t = rho / rho0;
    const double t2 = t * t;
    return B * (t2 * t2 * t2 * t - 1.0);
  }

  // inverse of the Tait equation: the density at pressure P
  inline double tait_density(double p, double rho0, double B)
  {
    return rho0 * pow(1.0 + p / B, 1.0 / 7.0);
  }

  // index of an optional per-atom custom vector (ncols 0) or array (ncols > 0) of fix
  // property/atom, or -1 when it is missing, of another kind or size, or (need_ghost) not on ghosts
  inline int find_custom_optional(Atom *atom, const char *name, int want_int, int ncols,
                                  int need_ghost)
  {
    int flag, cols, ghost;
    const int idx = atom->find_custom_ghost(name, flag, cols, ghost);
    if (idx < 0 || flag != (want_int ? 0 : 1) || cols != ncols || (need_ghost && !ghost)) return -1;
    return idx;
  }

  // look up a per-atom custom vector made by fix property/atom; error naming who needs it
  inline int find_custom_or_die(Atom *atom, Error *error, const char *name, int want_int,
                                const std::string &who, int need_ghost)
  {
    int flag, cols, ghost;
    int idx = atom->find_custom_ghost(name, flag, cols, ghost);
    const char *kind = want_int ? "i" : "d";
    if (idx < 0 || flag != (want_int ? 0 : 1) || cols != 0)
      error->all(FLERR,
                 "{} requires the per-atom {} vector '{}': add e.g. "
                 "'fix state all property/atom {}_{} ghost yes'",
                 who, want_int ? "integer" : "floating-point", name, kind, name);
    if (need_ghost && !ghost)
      error->all(FLERR,
                 "{} requires per-atom '{}' on ghost atoms: use 'ghost yes' in fix property/atom",
                 who, name);
    return idx;
  }

  // restart files: for every type pair i <= j, setflag and, when set, the arrays' [i][j] values
  inline void write_pair_values(FILE *fp, int n, int **setflag,
                                std::initializer_list<double **> arrays)
  {
    std::vector<double> buf;
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        fwrite(&setflag[i][j], sizeof(int), 1, fp);
        if (!setflag[i][j]) continue;
        buf.clear();
        for (auto a : arrays) buf.push_back(a[i][j]);
        fwrite(buf.data(), sizeof(double), buf.size(), fp);
      }
  }

  inline void read_pair_values(FILE *fp, int n, int **setflag,
                               std::initializer_list<double **> arrays, int me, MPI_Comm world,
                               Error *error)
  {
    std::vector<double> buf(arrays.size());
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
        if (!setflag[i][j]) continue;
        if (me == 0)
          utils::sfread(FLERR, buf.data(), sizeof(double), buf.size(), fp, nullptr, error);
        MPI_Bcast(buf.data(), (int) buf.size(), MPI_DOUBLE, 0, world);
        int k = 0;
        for (auto a : arrays) a[i][j] = buf[k++];
      }
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
