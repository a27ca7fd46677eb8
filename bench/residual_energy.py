#!/usr/bin/env python3
"""One material point of a broken particle (D = 1) of fix cdsph/fracture mode softening: is the
residual stress r(c) of cdsph_damage.h a potential of the strain?

The energy account of ucs_output.inc counts what a damaged particle stores as
(1 - D) psi(c) + D psi(r(c)) (psi: the elastic energy density, c = C : eps the effective stress).
That is a state function only if the work r : d eps along any strain path equals the change of
psi(r). This script integrates the work of r along strain paths to the same end state (principal
strains, fixed axes, so no rotation enters) and prints (psi(r_end) - W) / W: zero for every path
if r is hyperelastic. It mirrors residual_principal() of src/cdsph_damage.h (tension positive,
r1 = min(s1, 0), r_k = max(min(s_k, 0), N r1)); the material is ucs_progressive.in's.

    .venv/bin/python bench/residual_energy.py [--eps 3e-3] [--steps 4000]
"""
import argparse

import numpy as np

from cdsph import physics


def residual(s, N):
    """residual_principal of cdsph_damage.h, for principal stresses in any order"""
    order = np.argsort(-s)
    ev = s[order]
    r1 = min(ev[0], 0.0)
    r = np.array([r1, max(min(ev[1], 0.0), N * r1), max(min(ev[2], 0.0), N * r1)])
    out = np.empty(3)
    out[order] = r
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--E", type=float, default=5.74696e9)
    ap.add_argument("--nu", type=float, default=0.28)
    ap.add_argument("--phi", type=float, default=45.0)
    ap.add_argument("--eps", type=float, default=3.0e-3, help="axial strain of the end state")
    ap.add_argument("--steps", type=int, default=4000, help="midpoint steps per path leg")
    a = ap.parse_args()
    G, K = physics.shear_modulus(a.E, a.nu), physics.bulk_modulus(a.E, a.nu)
    lam, N = K - 2.0 * G / 3.0, physics.n_phi(a.phi)

    def stress(e):
        return lam * e.sum() + 2.0 * G * e

    def psi(s):
        p = -s.sum() / 3.0
        d = s + p
        return d @ d / (4.0 * G) + p * p / (2.0 * K)

    def work(legs):
        W = 0.0
        for e0, e1 in zip(legs[:-1], legs[1:]):
            de = (e1 - e0) / a.steps
            for k in range(a.steps):
                W += residual(stress(e0 + (k + 0.5) * de), N) @ de
        return W

    eps = a.eps
    print(f"E {a.E:.6g} Pa, nu {a.nu}, phi {a.phi} deg (N = {N:.3f}); strains (x lateral, z plane "
          f"strain, y axial), axial -{eps:g}")
    print("lateral/axial  path            work W (J/m3)  psi(r_end) (J/m3)  (psi - W)/W")
    zero = np.zeros(3)
    for lat in (0.0, 0.1, 0.2, 0.4):
        end = np.array([lat * eps, 0.0, -eps])
        paths = {"straight": [zero, end],
                 "axial first": [zero, np.array([0.0, 0.0, -eps]), end],
                 "opened first": [zero, np.array([lat * eps, 0.0, 0.0]), end]}
        P = psi(residual(stress(end), N))
        for name, legs in paths.items():
            W = work(legs)
            rel = (P - W) / W if abs(W) > 1e-12 * abs(P) + 1e-30 else float("nan")
            print(f"{lat:13.2f}  {name:14s} {W:14.5g} {P:18.5g}  {rel:+10.3f}")
    loop = [zero, np.array([0.0, 0.0, -eps]), np.array([0.4 * eps, 0.0, -eps]),
            np.array([0.4 * eps, 0.0, 0.0]), zero]
    print(f"closed loop (axial, open, unload, close): net work {work(loop):.5g} J/m3 "
          f"(a potential gives 0; the reverse loop gives the opposite sign)")


if __name__ == "__main__":
    main()
