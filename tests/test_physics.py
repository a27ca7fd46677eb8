"""cdsph.physics against numbers worked out by hand and against the kernels' definition."""

from __future__ import annotations

import numpy as np
import pytest

from cdsph import physics, rock


def test_p_wave_speed_by_hand():
    """E = 6.12 GPa, nu = 0.25, rho = 2600 kg/m3: K = E / (3 (1 - 2 nu)) = 6.12e9 / 1.5 = 4.08 GPa,
    G = E / (2 (1 + nu)) = 6.12e9 / 2.5 = 2.448 GPa, K + 4 G / 3 = 4.08 + 3.264 = 7.344 GPa,
    c_p = sqrt(7.344e9 / 2600) = sqrt(2.8246154e6) = 1680.66 m/s."""
    assert physics.bulk_modulus(6.12e9, 0.25) == pytest.approx(4.08e9, rel=1e-12)
    assert physics.shear_modulus(6.12e9, 0.25) == pytest.approx(2.448e9, rel=1e-12)
    assert physics.p_wave_speed(6.12e9, 0.25, 2600.0) == pytest.approx(1680.659, rel=1e-6)
    # the QYS matrix (qys_scene.inc): E 12 GPa, nu 0.25, rho 2500: K 8, G 4.8 GPa, c_p 2400 m/s
    assert physics.p_wave_speed(12.0e9, 0.25, 2500.0) == pytest.approx(2400.0, rel=1e-12)
    assert physics.plane_strain_modulus(6.0e9, 0.28) == pytest.approx(6.0e9 / 0.9216, rel=1e-12)


def test_tait():
    """B = c0^2 rho0 / 7: 40^2 1000 / 7 = 228571.4 Pa; the density of a pressure gives it back."""
    assert physics.tait_B(1000.0, 40.0) == pytest.approx(1.6e6 / 7, rel=1e-12)
    p = np.array([-1.0e4, 0.0, 2.0e3, 1.0e5])
    rho = physics.tait_density(p, 1000.0, 40.0)
    assert rho[1] == 1000.0
    np.testing.assert_allclose(physics.tait_pressure(rho, 1000.0, 40.0), p, rtol=1e-10, atol=1e-9)


def test_mohr_coulomb():
    """UCS = 2 c cos(phi) / (1 - sin(phi)) = 2 c sqrt(N_phi): 2c at phi = 0 (N_phi = 1); at 30 deg
    N_phi = 1.5 / 0.5 = 3 and UCS = 2 sqrt(3) c; Table 1's c 50 MPa at 45 deg: 241.42 MPa."""
    assert physics.mohr_coulomb_ucs(5.0e6, 0.0) == pytest.approx(1.0e7, rel=1e-12)
    assert physics.n_phi(0.0) == pytest.approx(1.0)
    assert physics.n_phi(30.0) == pytest.approx(3.0, rel=1e-12)
    assert physics.mohr_coulomb_ucs(1.0, 30.0) == pytest.approx(2 * np.sqrt(3.0), rel=1e-12)
    assert physics.mohr_coulomb_ucs(50e6, 45.0) == pytest.approx(241.421e6, rel=1e-5)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel", physics.KERNELS)
def test_kernel_integrates_to_one(kernel, dim):
    """Sum of W dV over a lattice of spacing 0.1 h covering the support 2 h: 1 within 1e-3."""
    h = 0.7
    n = int(physics.SUPPORT / 0.1)
    axis = np.arange(-n, n + 1) * 0.1 * h
    grid = np.meshgrid(*[axis] * dim, indexing="ij")
    r = np.sqrt(sum(g * g for g in grid))
    total = physics.kernel_value(kernel, r, h, dim).sum() * (0.1 * h) ** dim
    assert abs(total - 1.0) < 1e-3, total


@pytest.mark.parametrize("kernel", physics.KERNELS)
def test_kernel_shape_and_derivative(kernel):
    """w(0) = 1, w and w' vanish from q = 2 on, w' is the derivative of w (central differences),
    and dW/dr = sigma_d / h^(d+1) w'."""
    q = np.linspace(0.01, 2.5, 250)
    w, dw = physics.kernel_shape(kernel, q)
    assert physics.kernel_shape(kernel, 0.0)[0] == 1.0
    assert np.all(w[q >= 2] == 0.0) and np.all(dw[q >= 2] == 0.0)
    e = 1e-6
    up, down = physics.kernel_shape(kernel, q + e)[0], physics.kernel_shape(kernel, q - e)[0]
    np.testing.assert_allclose(dw, (up - down) / (2 * e), atol=1e-6)
    assert physics.kernel_derivative(kernel, 0.5, 0.5, 2) == pytest.approx(
        physics.kernel_sigma(kernel, 2) / 0.5 ** 3 * physics.kernel_shape(kernel, 1.0)[1])
    with pytest.raises(ValueError, match="unknown kernel"):
        physics.kernel_shape("gauss", q)


def test_artificial_stress_lattice_fraction():
    """phi of the cubic kernel on the square lattice at h = 1.2 dx (docs/validation_rock.md)."""
    assert rock.artificial_stress_lattice_fraction(1.2, 4.0) == pytest.approx(0.504, abs=1e-3)
