"""Physics formulas of the package, written once for the analysis, the tests and the benchmarks:
elastic moduli and the P-wave speed, the Tait equation of state, the Mohr-Coulomb strength, and the
two SPH kernels exactly as src/cdsph_kernels.h and src/cdsph_materials.h define them. Angles are in degrees; every function
takes numbers or numpy arrays."""

from __future__ import annotations

import numpy as np

# ------------------------------------------------------------------------------ elasticity


def bulk_modulus(E, nu):
    """K = E / (3 (1 - 2 nu))."""
    return E / (3.0 * (1.0 - 2.0 * nu))


def shear_modulus(E, nu):
    """G = E / (2 (1 + nu))."""
    return E / (2.0 * (1.0 + nu))


def plane_strain_modulus(E, nu):
    """E / (1 - nu^2): the uniaxial stiffness of a plane-strain sample with free sides."""
    return E / (1.0 - nu * nu)


def p_wave_speed(E, nu, rho):
    """c_p = sqrt((K + 4 G / 3) / rho), the speed of pair sph/rock-damage's Courant limit."""
    return np.sqrt((bulk_modulus(E, nu) + 4.0 / 3.0 * shear_modulus(E, nu)) / rho)


# ------------------------------------------------------------------------------ water


def tait_B(rho0, c0):
    """Stiffness of the Tait equation of state, B = c0^2 rho0 / 7."""
    return c0 * c0 * rho0 / 7.0


def tait_pressure(rho, rho0, c0):
    """P = B ((rho / rho0)^7 - 1)."""
    return tait_B(rho0, c0) * ((np.asarray(rho) / rho0) ** 7 - 1.0)


def tait_density(p, rho0, c0):
    """The density of pressure P, the inverse of tait_pressure: rho0 (1 + P / B)^(1/7)."""
    return rho0 * (1.0 + np.asarray(p) / tait_B(rho0, c0)) ** (1.0 / 7.0)


# ------------------------------------------------------------------------------ strength


def n_phi(phi):
    """N_phi = (1 + sin phi) / (1 - sin phi), the Mohr-Coulomb passive coefficient."""
    s = np.sin(np.radians(phi))
    return (1.0 + s) / (1.0 - s)


def mohr_coulomb_ucs(c, phi):
    """Uniaxial compressive strength of cohesion c and friction angle phi:
    2 c cos phi / (1 - sin phi) = 2 c sqrt(N_phi)."""
    p = np.radians(phi)
    return 2.0 * c * np.cos(p) / (1.0 - np.sin(p))


# ------------------------------------------------------------------------------ kernels
# W(r) = sigma_d / h^d w(q), dW/dr = sigma_d / h^(d+1) w'(q), q = r / h, support 2 h

KERNELS = ("cubic", "wendland")
SUPPORT = 2.0                      # in units of h
_SIGMA = {("cubic", 2): 10.0 / (7.0 * np.pi), ("cubic", 3): 1.0 / np.pi,
          ("wendland", 2): 7.0 / (4.0 * np.pi), ("wendland", 3): 21.0 / (16.0 * np.pi)}


def _check(kernel: str) -> None:
    if kernel not in KERNELS:
        raise ValueError(f"unknown kernel {kernel!r}, expected 'cubic' or 'wendland'")


def kernel_sigma(kernel: str, dim: int) -> float:
    """Normalisation sigma_d (without 1/h^d): cubic 10/(7 pi) in 2D, 1/pi in 3D; Wendland C2
    7/(4 pi) in 2D, 21/(16 pi) in 3D."""
    _check(kernel)
    if dim not in (2, 3):
        raise ValueError(f"dimension must be 2 or 3, got {dim}")
    return _SIGMA[kernel, dim]


def kernel_shape(kernel: str, q):
    """Dimensionless shape w(q) and its derivative w'(q), zero for q >= 2.
    cubic (Monaghan & Lattanzio 1985): w = 1 - 1.5 q^2 + 0.75 q^3 (q < 1), 0.25 (2 - q)^3 (q < 2);
    wendland (C2): w = (1 - q/2)^4 (2 q + 1)."""
    _check(kernel)
    q = np.asarray(q, dtype=float)
    if kernel == "wendland":
        s = np.clip(1.0 - 0.5 * q, 0.0, None)
        w, dw = s ** 4 * (2.0 * q + 1.0), -5.0 * q * s ** 3
    else:
        s = np.clip(2.0 - q, 0.0, None)
        inner = q < 1.0
        w = np.where(inner, 1.0 - 1.5 * q * q + 0.75 * q ** 3, 0.25 * s ** 3)
        dw = np.where(inner, -3.0 * q + 2.25 * q * q, -0.75 * s * s)
    return w[()], dw[()]


def kernel_value(kernel: str, r, h: float, dim: int):
    """W(r) = sigma_d / h^d w(r / h)."""
    return kernel_sigma(kernel, dim) / h ** dim * kernel_shape(kernel, np.asarray(r) / h)[0]


def kernel_derivative(kernel: str, r, h: float, dim: int):
    """dW/dr = sigma_d / h^(d+1) w'(r / h)."""
    return kernel_sigma(kernel, dim) / h ** (dim + 1) * kernel_shape(kernel, np.asarray(r) / h)[1]
