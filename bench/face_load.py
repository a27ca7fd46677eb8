"""Where the servo-driven faces' load goes (issue 17): the QYS domain without an opening
(qys_kirsch.in -var a 0.01: the same faces, material and servos) loaded to sv = 10 MPa (top) and
sh = 5 MPa (right) and run until static.

    .venv/bin/python bench/face_load.py [--dx 1.0 0.5] [--t-end 0.5] [--faces split full]
                                                                        # about 3 minutes

Prints per dx: the face stresses the servos hold (their last thermo row), the interior stresses
(intact particles more than 5 m from every face; compression positive), the stresses in the
boundary rows of the faces perpendicular to each load (left and right rows for the vertical
load, top and bottom rows for the horizontal one) and the force balance across the domain:
L sigma_interior + (width of those rows) sigma_rows against the face's force (its stress times
its area: L, or L + 2 x 3 dx with --faces full). Rows that carry
part of the load leave the interior short of the target. Measures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "bench"))
from cdsph import io, launch  # noqa: E402
from multires import last_frame  # noqa: E402

L = 70.0


def run(work: Path, dx: float, t_end: float, faces: str = "split") -> dict:
    out, log = work / f"f{dx}{faces}", work / f"log.{dx}{faces}"
    launch.run("qys_kirsch.in", launch.QYS, {"dx": dx, "a": 0.01, "t_end": t_end, "out": out,
                                            "t_dump": t_end, "faces": faces}, log=log).check()
    thermo = io.read_log(log).runs[-1]
    d = last_frame(Path(f"{out}.dump"))
    x, y, rock = d["x"], d["y"], d["i_phase"] == 1
    inner = rock & (x > 5) & (x < L - 5) & (y > 5) & (y < L - 5)
    sides = rock & ((x < 0) | (x > L)) & (y > 5) & (y < L - 5)
    ends = rock & ((y < 0) | (y > L)) & (x > 5) & (x < L - 5)
    return {"top": float(thermo["f_ltop[1]"][-1]), "right": float(thermo["f_lrgt[1]"][-1]),
            "syy": -float(d["sigma2"][inner].mean()), "sxx": -float(d["sigma1"][inner].mean()),
            "syy_rows": -float(d["sigma2"][sides].mean()),
            "sxx_rows": -float(d["sigma1"][ends].mean()), "rows": 6 * dx,
            "area": L + (6 * dx if faces == "full" else 0.0)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, nargs="+", default=[1.0, 0.5], help="spacings (m)")
    ap.add_argument("--t-end", type=float, default=0.5, help="simulated time (s)")
    ap.add_argument("--faces", nargs="+", default=["split", "full"],
                    help="qys_kirsch.in's faces: split (the scene's: corners removed, each face "
                    "spans L) and/or full (each face spans L + 2 pt, area L + 2 pt)")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for dx, faces in ((d, f) for d in a.dx for f in a.faces):
            r = run(Path(tmp), dx, a.t_end, faces)
            print(f"dx {dx} m, faces {faces}: top {r['top'] / 1e6:.3f} MPa, right {r['right'] / 1e6:.3f} MPa; "
                  f"interior sigma_yy {r['syy'] / 1e6:.3f} ({r['syy'] / r['top'] - 1:+.1%}), "
                  f"sigma_xx {r['sxx'] / 1e6:.3f} ({r['sxx'] / r['right'] - 1:+.1%})")
            print(f"   rows of the perpendicular faces ({r['rows']:.1f} m in all): sigma_yy "
                  f"{r['syy_rows'] / 1e6:.3f}, sigma_xx {r['sxx_rows'] / 1e6:.3f} MPa; balance "
                  f"(L s_in + w s_rows) / (area s_face): vertical "
                  f"{(L * r['syy'] + r['rows'] * r['syy_rows']) / (r['area'] * r['top']):.4f}, "
                  f"horizontal "
                  f"{(L * r['sxx'] + r['rows'] * r['sxx_rows']) / (r['area'] * r['right']):.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
