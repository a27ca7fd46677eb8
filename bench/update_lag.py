#!/usr/bin/env python3
"""The rock update's lag on one oscillator (docs/fix_cdsph_integrate.md, "Rock update"): the
scalar model s' = omega v (the stress, as S from the velocity gradient), v' = -omega s (the
momentum), started at s = 1, v = 0, advanced the way fix cdsph/integrate advances velocity,
position and rock stress:

  halfstep  v(n+1/2) = v + dt/2 a;  vest = v + dt a;  s* = s + dt/2 r(n);  a' = -omega s*;
            r' = omega vest;  v(n+1) = v(n+1/2) + dt/2 a';  s(n+1) = s* + dt/2 r'
            (the force sees the stress of time n + 1/2: it lags by dt/2)
  leapfrog  v(n+1/2) = v + dt/2 a;  s(n+1) = s + dt omega v(n+1/2);  a' = -omega s(n+1);
            v(n+1) = v(n+1/2) + dt/2 a'   (Wilkins: the stress in step with the positions)

Prints the energy (s^2 + v^2)/2 over its start after 200 time units at omega dt = 0.1 ... 1.9,
without any damping. The half step's growth is about exp(omega^2 dt/2 t) at small omega dt
(2.55e4 against 2.20e4 at 0.1), that of a restoring force delayed by dt/2 (negative damping);
the leapfrog stays bounded (the printed value oscillates
with the phase at which it is read).

    .venv/bin/python bench/update_lag.py
"""

from __future__ import annotations

import math


def energy_ratio(omega_dt: float, scheme: str, t_end: float = 200.0) -> float:
    dt, w = omega_dt, 1.0
    s, v = 1.0, 0.0
    a, r = -w * s, w * v
    for _ in range(int(t_end / dt)):
        vh = v + 0.5 * dt * a
        if scheme == "halfstep":
            vest = v + dt * a
            sp = s + 0.5 * dt * r
            a_new, r_new = -w * sp, w * vest
            v = vh + 0.5 * dt * a_new
            s = sp + 0.5 * dt * r_new
            a, r = a_new, r_new
        else:
            s = s + dt * w * vh
            a = -w * s
            v = vh + 0.5 * dt * a
    return 0.5 * (s * s + v * v) / 0.5


def main():
    print("omega dt | halfstep E/E0 | exp(omega^2 dt/2 t) | leapfrog E/E0   (t = 200/omega)")
    for wdt in (0.1, 0.3, 0.6, 1.0, 1.5, 1.9):
        hs = energy_ratio(wdt, "halfstep")
        lf = energy_ratio(wdt, "leapfrog")
        print(f"{wdt:8.1f} | {hs:13.4g} | {math.exp(0.5 * wdt * 200.0):19.4g} | {lf:.4g}")


if __name__ == "__main__":
    main()
