/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: smoothing kernels, each defined once.

   Both kernels have compact support 2h, where h is the smoothing length of the paper
   (q = r/h, W = sigma_d / h^d * w(q), dW/dr = sigma_d / h^(d+1) * w'(q)).

   cubic    : Monaghan & Lattanzio (1985) B-spline, the paper's kernel
              w = 1 - 1.5 q^2 + 0.75 q^3 (q < 1),  0.25 (2 - q)^3 (1 <= q < 2)
              sigma_2 = 10 / (7 pi),  sigma_3 = 1 / pi
   wendland : Wendland C2 (Wendland 1995, Dehnen & Aly 2012)
              w = (1 - q/2)^4 (2 q + 1) (q < 2)
              sigma_2 = 7 / (4 pi),  sigma_3 = 21 / (16 pi)

   A kernel is a struct with sigma(dim) and inside(q, w, dwq), the polynomial for 0 <= q < 2 with
   dwq = w'(q)/q (gradients grad W = x sigma / h^(d+2) dwq need no 1/r). Everything else
   (support test, run-time choice, W(r)) is built on these two, here. Adding a kernel: a struct
   with these members, an entry in KernelType, kernel_from_name, kernel_name and with_kernel.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_KERNELS_H
#define LMP_CDSPH_KERNELS_H

#include "math_const.h"

#include <cmath>
#include <cstring>
#include <type_traits>

namespace LAMMPS_NS {
namespace CDSPH {

  enum KernelType { CUBIC = 0, WENDLAND = 1 };

  // support radius in units of h
  constexpr double SUPPORT = 2.0;

  struct CubicSpline {
    static double sigma(int dim)
    {
      using MathConst::MY_PI;
      return (dim == 3) ? 1.0 / MY_PI : 10.0 / (7.0 * MY_PI);
    }
    // 0 <= q < 2: w(q) and w'(q)/q (only the outer shell divides)
    static inline void inside(double q, double &w, double &dwq)
    {
      if (q < 1.0) {
        w = 1.0 - q * q * (1.5 - 0.75 * q);
        dwq = 2.25 * q - 3.0;
      } else {
        const double s = 2.0 - q;
        w = 0.25 * s * s * s;
        dwq = -0.75 * s * s / q;
      }
    }
  };

  struct WendlandC2 {
    static double sigma(int dim)
    {
      using MathConst::MY_PI;
      return (dim == 3) ? 21.0 / (16.0 * MY_PI) : 7.0 / (4.0 * MY_PI);
    }
    static inline void inside(double q, double &w, double &dwq)
    {
      const double s = 1.0 - 0.5 * q;
      const double s3 = s * s * s;
      w = s3 * s * (2.0 * q + 1.0);
      dwq = -5.0 * s3;
    }
  };

  template <int KERNEL>
  using Kernel = typename std::conditional<KERNEL == WENDLAND, WendlandC2, CubicSpline>::type;

  // f(std::integral_constant<int, K>) for the run-time kernel K: hot loops are compiled per kernel
  template <class F> inline void with_kernel(int kernel, F &&f)
  {
    if (kernel == WENDLAND)
      f(std::integral_constant<int, WENDLAND>{});
    else
      f(std::integral_constant<int, CUBIC>{});
  }

  // shape for 0 < q < 2, the caller having checked r < 2h
  template <int KERNEL> inline void shape_in(double q, double &w, double &dwq)
  {
    Kernel<KERNEL>::inside(q, w, dwq);
  }

  // w(q) and w'(q)/q, zero for q >= 2
  template <int KERNEL> inline void shape_q(double q, double &w, double &dwq)
  {
    if (q >= SUPPORT) {
      w = dwq = 0.0;
      return;
    }
    Kernel<KERNEL>::inside(q, w, dwq);
  }

  // run-time dispatch for code off the hot path
  inline void shape_q(int kernel, double q, double &w, double &dwq)
  {
    with_kernel(kernel, [&](auto k) {
      shape_q<decltype(k)::value>(q, w, dwq);
    });
  }

  // normalisation sigma_d (without the 1/h^d factor)
  inline double kernel_sigma(int kernel, int dim)
  {
    return kernel == WENDLAND ? WendlandC2::sigma(dim) : CubicSpline::sigma(dim);
  }

  // shape value w(q) alone
  inline double kernel_shape(int kernel, double q)
  {
    double w, dwq;
    shape_q(kernel, q, w, dwq);
    return w;
  }

  // W(r) for smoothing length h in dimension dim
  inline double kernel_w(int kernel, int dim, double r, double h)
  {
    return kernel_sigma(kernel, dim) * kernel_shape(kernel, r / h) / std::pow(h, dim);
  }

  // dW/dr for smoothing length h in dimension dim
  inline double kernel_dw(int kernel, int dim, double r, double h)
  {
    double w, dwq;
    const double q = r / h;
    shape_q(kernel, q, w, dwq);
    return kernel_sigma(kernel, dim) * dwq * q / std::pow(h, dim + 1);
  }

  // parse "cubic" or "wendland"; -1 otherwise
  inline int kernel_from_name(const char *name)
  {
    if (strcmp(name, "cubic") == 0) return CUBIC;
    if (strcmp(name, "wendland") == 0) return WENDLAND;
    return -1;
  }

  inline const char *kernel_name(int k)
  {
    return k == WENDLAND ? "wendland" : "cubic";
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
