"""Contact benchmarks (pair sph/dp-contact): a block sliding on an inclined plate against Coulomb's
law, the stick case, and the rebound of a particle dropped on a floor against the linear
spring-dashpot that cannot pull."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import io

G = 9.81


def coulomb_acceleration(angle_deg: float, mu: float, g: float = G) -> float:
    """Acceleration down the slope of a block sliding with Coulomb friction mu (0 if it sticks:
    tan(angle) <= mu)."""
    a = math.radians(angle_deg)
    return max(0.0, g * (math.sin(a) - mu * math.cos(a)))


@dataclass
class Slide:
    """Velocity of a ``time s_block v_block`` table against v = a t (from rest at t = 0)."""

    acceleration: float         # least-squares slope of v(t) over t >= t_min
    analytic: float             # g (sin - mu cos)
    max_rel_error: float        # max |v - a t| / (a t) over t >= t_min
    rms_rel_error: float
    t_min: float
    travel: float               # s_block at the end (m)

    @property
    def acceleration_error(self) -> float:
        return self.acceleration / self.analytic - 1


def slide(tab, angle_deg: float, mu: float, g: float = G, t_min: float = 0.05) -> Slide:
    """Compare a sliding run with Coulomb's solution. ``t_min`` skips the first instants, where
    the block settles onto its contact springs and a t is too small for a relative error."""
    t, s, v = (np.asarray(tab[k]) for k in ("time", "s_block", "v_block"))
    a = coulomb_acceleration(angle_deg, mu, g)
    if a <= 0.0:
        raise io.CdsphInputError(f"tan({angle_deg}) <= mu = {mu}: the block sticks; use stick()")
    m = t >= t_min
    if m.sum() < 3:
        raise io.CdsphInputError(f"fewer than 3 points after t = {t_min} s: run longer")
    rel = (v[m] - a * t[m]) / (a * t[m])
    return Slide(acceleration=float(np.polyfit(t[m], v[m], 1)[0]), analytic=a,
                 max_rel_error=float(np.abs(rel).max()),
                 rms_rel_error=float(np.sqrt(np.mean(rel ** 2))), t_min=t_min,
                 travel=float(s[-1]))


@dataclass
class Stick:
    travel: float          # |s_block| at the end (m)
    late_travel: float     # |s(end) - s(t_settle)| (m): creep after settling
    late_speed: float      # max |v_block| after t_settle (m/s)
    t_settle: float


def stick(tab, t_settle: float = 0.1) -> Stick:
    t, s, v = (np.asarray(tab[k]) for k in ("time", "s_block", "v_block"))
    m = t >= t_settle
    if not m.any():
        raise io.CdsphInputError(f"no point after t = {t_settle} s: run longer")
    return Stick(travel=float(abs(s[-1])), late_travel=float(abs(s[-1] - s[m][0])),
                 late_speed=float(np.abs(v[m]).max()), t_settle=t_settle)


def restitution_linear_dashpot(zeta: float) -> float:
    """Restitution coefficient of a linear spring-dashpot contact, F = max(0, k u - c u'),
    c = 2 zeta sqrt(m k): the contact ends when the force vanishes, before the spring is back at
    its rest length, so e exceeds exp(-pi zeta / sqrt(1 - zeta^2)) (Schwager & Poeschel 2007).
    Integrated in the dimensionless time tau = t sqrt(k/m) by scipy.integrate.solve_ivp (DOP853,
    rtol = atol = 1e-12) up to the event F = 0: 0.571740027585 at zeta 0.2, the closed-form
    solution's value to 12 digits (the RK4 at 1e-4 steps this replaces gave 0.571740027426)."""
    from scipy.integrate import solve_ivp

    if zeta == 0.0:
        return 1.0

    def rhs(_, y):        # during the contact, F > 0: the linear oscillator
        u, w = y          # penetration and its rate, in units of the impact speed
        return [w, -(u + 2.0 * zeta * w)]

    def released(_, y):   # F = 0 on its way down: the contact ends
        return y[0] + 2.0 * zeta * y[1]

    released.terminal, released.direction = True, -1
    sol = solve_ivp(rhs, (0.0, 20.0), [0.0, 1.0], method="DOP853", events=released,
                    rtol=1e-12, atol=1e-12)
    if not len(sol.t_events[0]):
        raise RuntimeError("contact did not end")
    return float(-sol.y_events[0][0][1])


@dataclass
class Rebound:
    restitution: float      # sqrt(apex height after the first bounce / drop height)
    drop: float             # starting height above contact (m)
    apex: float             # highest point after the first bounce (m)
    energy_max_gain: float  # max (ke + pe)/(ke + pe)_0 - 1 over the table


def rebound(tab) -> Rebound:
    """First bounce of a ``time y_cm v_cm ke pe`` table (heights above the contact height): the
    flight before and after the contact is ballistic, so the restitution coefficient is the square
    root of the ratio of the apex height after the bounce to the drop height."""
    t, y, v, ke, pe = (np.asarray(tab[k]) for k in ("time", "y_cm", "v_cm", "ke", "pe"))
    up = np.nonzero(v > 0.0)[0]
    if len(up) == 0:
        raise io.CdsphInputError("the body never bounced: run longer")
    k = int(up[0])
    fall = np.nonzero(v[k:] < 0.0)[0]
    if len(fall) == 0:
        raise io.CdsphInputError("the body has not reached its apex after the bounce: run longer")
    apex = float(y[k: k + int(fall[0]) + 1].max())
    E = ke + pe
    return Rebound(restitution=math.sqrt(max(apex, 0.0) / y[0]), drop=float(y[0]), apex=apex,
                   energy_max_gain=float(E.max() / E[0] - 1.0))
