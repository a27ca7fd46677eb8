#!/usr/bin/env python3
"""Lateral-stress spread of the double-flaw sample under load (docs/validation_fsi.md, why the
90 deg bedding cracks early).

    .venv/bin/python bench/hydrofrac_noise.py [--t 0.0004] [--dx 0.002]

Runs hydrofrac_intact.in (no bedding) to time --t, then prints, for the rock far from the flaws
and the platens, the mean axial stress and the mean, spread and maximum of the lateral stress
sigma_xx = -P + S_xx (P = K (rho/rho0 - 1)) and of the largest principal stress, against the
scaled bedding tensile strength. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from cdsph import io, launch, physics  # noqa: E402

E, NU, RHO0, SIGT_BED = 5.74696e9, 0.28, 2650.0, 1.18062e6    # the deck's defaults
W, H = 0.0762, 0.1524


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t", type=float, default=4.0e-4, help="end time (s)")
    ap.add_argument("--dx", type=float, default=0.002)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="hfnoise"))
    launch.run_deck(launch.BENCH / "hydrofrac_intact.in", work,
                    {"t_end": args.t, "dx": args.dx, "stress_dump": 1})
    f = io.read_dump(work / "run.stress.dump")[-1]
    K = physics.bulk_modulus(E, NU)
    p = K * (f["c_rh"] / RHO0 - 1)
    sxx, syy, sxy = -p + f["d2_S[1]"], -p + f["d2_S[2]"], f["d2_S[4]"]
    s1 = 0.5 * (sxx + syy) + np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)
    x, y = f["x"], f["y"]
    bulk = (f["i_phase"] == 1) & (y > 0.01) & (y < H - 0.01) & (x > 0.005) & (x < W - 0.005)
    far = bulk & ((np.abs(x - W / 2) > 0.02) | (np.abs(y - H / 2) > 0.03))
    print(f"hydrofrac_intact at t = {args.t} s, dx = {args.dx} m; rock far from the flaws "
          f"({int(far.sum())} particles):")
    print(f"  axial stress sigma_yy mean {syy[far].mean() / 1e6:.2f} MPa")
    print(f"  lateral sigma_xx mean {sxx[far].mean() / 1e6:.3f}, spread (std) "
          f"{sxx[far].std() / 1e6:.3f}, max {sxx[far].max() / 1e6:.3f} MPa "
          f"(spread / |axial| = {sxx[far].std() / abs(syy[far].mean()):.1%})")
    print(f"  largest principal stress max {s1[far].max() / 1e6:.3f} MPa; bedding tensile strength "
          f"{SIGT_BED / 1e6:.3f} MPa; fraction above it {(s1[far] > SIGT_BED).mean():.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
