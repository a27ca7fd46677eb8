"""Water-rock benchmarks of issue 5: the hydraulic-fracturing sweep (UCS against bedding dip, paper
Sec. 3.1) and the sliding-induced impulse wave (Sec. 3.2); plus the explicit-particle-search
geometry, re-implemented in numpy to check what fix cdsph/eps selects."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import contact, io

# Paper Sec. 3.1: UCS of the double-flaw sample, intact 17.6 MPa; 60 deg the minimum, 7.29 MPa
# (41%); 90 deg 17.2 MPa (97%). Fig. 4(c) has the other dips only as curves.
PAPER_UCS = {"intact": 17.6e6, 60: 7.29e6, 90: 17.2e6}
DIPS = (0, 30, 45, 60, 90)


def first_peak(strain, stress, window: float = 5.0e-4, floor: float = 0.3) -> int:
    """Index of the failure peak of a stress history: the first point, once the stress exceeds
    ``floor`` of its global maximum (past the start-up ringing), that the stress does not exceed
    within the following ``window`` of strain (5e-4, a quarter of the double-flaw sample's peak
    strain). That catches a peak followed by a drop and also the plateau a cracking cascade makes;
    what comes after is the rubble between the platens compacting through the contacts, not the
    strength."""
    e, s = np.asarray(strain, float), np.asarray(stress, float)
    smax = float(s.max())
    for k in range(len(s)):
        if s[k] < floor * smax:
            continue
        ahead = (e > e[k]) & (e <= e[k] + window)
        if e[-1] < e[k] + window:
            break
        if not (s[ahead] > s[k]).any():
            return k
    return int(np.argmax(s))


@dataclass
class Strength:
    ucs: float              # first-peak stress (Pa)
    strain_at_peak: float
    cracks_at_peak: tuple   # tensile, shear


def strength(tab: io.Table, window: float = 5.0e-4) -> Strength:
    s = np.asarray(tab["stress"])
    k = first_peak(tab["strain"], s, window)
    return Strength(float(s[k]), float(tab["strain"][k]),
                    (int(tab["cracks_tensile"][k]), int(tab["cracks_shear"][k])))


# damage-onset strength: the highest stress carried before this fraction of the rock particles
# has cracked (the double-flaw sample without bedding peaks at 3.5% cracked)
DAMAGE_FRACTION = 0.05


def damage_strength(tab: io.Table, n_rock: int, frac: float = DAMAGE_FRACTION) -> Strength:
    """Highest stress before ``frac`` of the ``n_rock`` rock particles have cracked. With contact,
    broken particles on the square lattice keep carrying compression, and the layered samples
    crack progressively without a clear drop: the first peak (``strength``) then lands on a
    plateau or on the rubble's later rise; the damage onset is defined for every sample."""
    s = np.asarray(tab["stress"])
    c = np.asarray(tab["cracks_tensile"]) + np.asarray(tab["cracks_shear"])
    idx = np.flatnonzero(c < frac * n_rock)
    k = int(idx[np.argmax(s[idx])])
    return Strength(float(s[k]), float(tab["strain"][k]),
                    (int(tab["cracks_tensile"][k]), int(tab["cracks_shear"][k])))


def rock_count(frame) -> int:
    """Rock particles (phase 1 or 2) of a dump frame."""
    return int((np.asarray(frame["i_phase"]) > 0).sum())


def ucs_against_dip(tables: dict, n_rock: dict | None = None, frac: float = DAMAGE_FRACTION) -> dict:
    """Strengths and ratios to 'intact' for tables keyed by 'intact' and dips: 'strength' the
    first peak, and, when ``n_rock`` ({key: rock particles}) is given, 'damage' the damage-onset
    strength with its ratios 'damage_ratio'."""
    out = {k: strength(t) for k, t in tables.items()}
    ref = out["intact"].ucs if "intact" in out else np.nan
    res = {"strength": out, "ratio": {k: v.ucs / ref for k, v in out.items()}}
    if n_rock:
        dmg = {k: damage_strength(t, n_rock[k], frac) for k, t in tables.items()}
        dref = dmg["intact"].ucs if "intact" in dmg else np.nan
        res["damage"] = dmg
        res["damage_ratio"] = {k: v.ucs / dref for k, v in dmg.items()}
    return res


# ------------------------------------------------------------------------------ impulse wave

@dataclass
class Flume:
    t_entry: float           # time the block's front reaches the water (Coulomb), s
    slide_max_rel_err: float # max |v - a t| / (a t) on the plate, from t_min to 0.9 t_entry
    accel: float             # fitted acceleration on the plate (m/s2)
    accel_coulomb: float
    v_entry: float           # block speed at t_entry (m/s)
    decel_after: float       # mean along-slope acceleration in the 0.05 s after entry (m/s2)
    tongue_max: float        # highest tongue (m above still water)
    tongue_x_at_max: float
    t_tongue_max: float


def flume(tab: io.Table, s_front: float, angle_deg: float = 60.0, mu: float = 0.2,
          t_min: float = 0.05) -> Flume:
    """Block on the plate against Coulomb until its front touches the water (after sliding
    ``s_front``), its deceleration after entry and the tongue's peak."""
    a = contact.coulomb_acceleration(angle_deg, mu)
    t_entry = float(np.sqrt(2.0 * s_front / a))
    t, v = np.asarray(tab["time"]), np.asarray(tab["v_block"])
    on = t <= 0.9 * t_entry    # on the plate, clear of the water
    plate = contact.slide({k: np.asarray(tab[k])[on] for k in ("time", "s_block", "v_block")},
                          angle_deg, mu, t_min=t_min)
    ve = float(np.interp(t_entry, t, v))
    after = (t >= t_entry) & (t <= t_entry + 0.05)
    dec = float(np.polyfit(t[after], v[after], 1)[0]) if after.sum() > 2 else np.nan
    th, tx = np.asarray(tab["tongue_height"]), np.asarray(tab["tongue_x"])
    k = int(np.argmax(th))
    return Flume(t_entry, plate.max_rel_error, plate.acceleration, a, ve, dec, float(th[k]),
                 float(tx[k]), float(t[k]))


# ------------------------------------------------------------------------------ EPS geometry

def _seg_d2(x, y, x1, y1, x2, y2):
    ex, ey = x2 - x1, y2 - y1
    l2 = ex * ex + ey * ey
    t = np.clip(((x - x1) * ex + (y - y1) * ey) / l2, 0.0, 1.0) if l2 > 0 else 0.0 * x
    return (x - (x1 + t * ex)) ** 2 + (y - (y1 + t * ey)) ** 2


def eps_covers(kind: str, p, x, y, rs: float):
    """Boolean mask of the points (x, y) that fix cdsph/eps contour ``kind`` with numbers ``p``
    covers at search radius ``rs`` (the same definitions as src/fix_cdsph_eps.cpp)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if kind == "segment":
        return _seg_d2(x, y, *p) <= rs * rs
    if kind == "polyline":
        pts = np.asarray(p, float).reshape(-1, 2)
        m = np.zeros(x.shape, bool)
        for a, b in zip(pts[:-1], pts[1:]):
            m |= _seg_d2(x, y, a[0], a[1], b[0], b[1]) <= rs * rs
        return m
    if kind == "circle":
        return np.abs(np.hypot(x - p[0], y - p[1]) - p[2]) <= rs
    if kind == "arc":
        xc, yc, r, a1, a2 = p
        a1, a2 = np.radians(a1), np.radians(a2)
        ang = np.mod(np.arctan2(y - yc, x - xc) - a1, 2 * np.pi)
        span = np.mod(a2 - a1, 2 * np.pi) or 2 * np.pi
        band = (ang <= span) & (np.abs(np.hypot(x - xc, y - yc) - r) <= rs)
        ends = np.zeros(x.shape, bool)
        for a in (a1, a2):
            ends |= np.hypot(x - xc - r * np.cos(a), y - yc - r * np.sin(a)) <= rs
        return band | ((ang > span) & ends)
    if kind == "disc":
        return np.hypot(x - p[0], y - p[1]) <= p[2]
    if kind == "polygon":
        pts = np.asarray(p, float).reshape(-1, 2)
        inside = np.zeros(x.shape, bool)
        for (xk, yk), (xl, yl) in zip(pts, np.roll(pts, 1, axis=0)):
            cross = ((yk > y) != (yl > y))
            with np.errstate(divide="ignore", invalid="ignore"):
                xi = (xl - xk) * (y - yk) / (yl - yk) + xk
            inside ^= cross & (x < xi)
        return inside
    if kind == "layers":
        dip, s, thick, x0, y0 = p
        th = np.radians(dip)
        d = -(x - x0) * np.sin(th) + (y - y0) * np.cos(th)
        return np.abs(d - s * np.floor(d / s + 0.5)) <= 0.5 * thick
    raise ValueError(f"unknown contour {kind!r}")


def eps_area(kind: str, p, rs: float) -> float:
    """Area a contour covers in the continuum (a band of half-width rs around a curve: 2 rs L plus
    the two end caps pi rs^2; filled shapes their own area); layers: the covered fraction t/s."""
    if kind == "segment":
        return 2 * rs * np.hypot(p[2] - p[0], p[3] - p[1]) + np.pi * rs ** 2
    if kind == "polyline":
        pts = np.asarray(p, float).reshape(-1, 2)
        return 2 * rs * float(np.sum(np.hypot(*np.diff(pts, axis=0).T))) + np.pi * rs ** 2
    if kind == "circle":
        return 2 * np.pi * p[2] * 2 * rs
    if kind == "arc":
        span = np.radians((p[4] - p[3]) % 360 or 360)
        return 2 * rs * p[2] * span + np.pi * rs ** 2
    if kind == "disc":
        return np.pi * p[2] ** 2
    if kind == "polygon":
        x, y = np.asarray(p, float).reshape(-1, 2).T
        return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))
    if kind == "layers":
        return p[2] / p[1]
    raise ValueError(kind)


@dataclass
class SlotFlow:
    """Flow through the slot of crack_slot.in over a window [t0, t1]: q the mean rate from the
    passed volume (its least-squares slope, m^2/s), q_slot the mean of the in-slot flux column,
    q_orifice the mean inviscid estimate w sqrt(2 g head) and passed the volume at t1 (m^2)."""
    q: float
    q_slot: float
    q_orifice: float
    passed: float

    @property
    def ratio(self) -> float:
        """measured / orifice estimate (nan for a closed slot)"""
        return self.q / self.q_orifice if self.q_orifice > 0 else float("nan")


def slot_flow(tab: io.Table, t0: float = 0.1, t1: float | None = None) -> SlotFlow:
    """The mean flow of a crack_slot.in table (columns time V_passed q_slot head q_orifice)
    between t0 (after the start-up: the slot fills in about 0.05 s) and t1 (default the end)."""
    t = tab["time"]
    t1 = t[-1] if t1 is None else t1
    sel = (t >= t0) & (t <= t1)
    q = float(np.polyfit(t[sel], tab["V_passed"][sel], 1)[0]) if sel.sum() > 1 else 0.0
    return SlotFlow(q, float(tab["q_slot"][sel].mean()), float(tab["q_orifice"][sel].mean()),
                    float(tab["V_passed"][sel][-1]))
