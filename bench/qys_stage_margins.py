#!/usr/bin/env python3
"""How near its thresholds each QYS stage lies (docs/speed_accuracy.md, "How near its thresholds
each stage lies"; a diagnostic of the convergence record, not a measure of the protocol).

    .venv/bin/python bench/qys_stage_margins.py [--record bench/qys_convergence_record.json]

Pairs each dx_fine 0.35 m row of the record with the 0.25 m row of the same scenario, mode (the
row's other -var values) and seed, and each 0.2 m reference (dx 0.8) with its 0.25 m row; prints
both rows' stages, their measuring point's largest displacement over d_slide (0.1 m, stage III)
and their cave water's peak speed over v_fast (5 m/s, stage IV), and what separates the stages
(cdsph.qys.stage_change: kept, kept but marginal, a slide- or speed-threshold flip, or a change
of outcome; marginal: within a factor 1.25 of the threshold). Reads the record only: no run.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "bench"))
from cdsph import qys  # noqa: E402
from qys_convergence import from_record  # noqa: E402

BASE = {"dx", "dx_fine", "seed", "t_end", "t_dump"}    # the grid's own -var; the rest is the mode
PAIRS = (((1.0, 0.35), (1.0, 0.25)), ((1.0, 0.25), (0.8, 0.2)))


def rows_by_case(record: dict) -> dict:
    """{(scenario, mode, seed): {(dx, dx_fine): measure dict}} of the record's rows."""
    out: dict = {}
    for key, d in record.items():
        v = d["vars"]
        mode = " ".join(f"{k}={v[k]}" for k in sorted(set(v) - BASE)) or "brittle (default)"
        case = (key.split()[0], mode, int(v["seed"]))
        out.setdefault(case, {})[(float(v["dx"]), float(v["dx_fine"]))] = from_record(d)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--record", type=Path, default=ROOT / "bench" / "qys_convergence_record.json")
    a = ap.parse_args()
    cases = rows_by_case(json.loads(a.record.read_text()))
    print(f"stage margins (band {qys.MARGIN_BAND}): disp_max / 0.1 m, v_PP / 5 m/s")
    print("| scenario | mode | seed | dx_fine (m) | stages | disp_max / d_slide | "
          "v_PP / v_fast | what separates them |")
    print("|---|---|---|---|---|---|---|---|")
    kinds: dict[str, int] = {}
    for (name, mode, seed), rows in sorted(cases.items()):
        for p, q in PAIRS:
            if p not in rows or q not in rows:
                continue
            ra, rb = rows[p]["result"], rows[q]["result"]
            ma, mb = qys.margins(ra), qys.margins(rb)
            kind = qys.stage_change(ra, rb)
            kinds[kind] = kinds.get(kind, 0) + 1
            st = " / ".join(qys.STAGE_NAMES[r.stages.stage - 1] for r in (ra, rb))
            print(f"| {name} | {mode} | {seed} | {p[1]:g} / {q[1]:g} | {st} | "
                  f"{ma['slide']:.2f} / {mb['slide']:.2f} | {ma['speed']:.2f} / "
                  f"{mb['speed']:.2f} | {kind} |")
    print("\n" + ", ".join(f"{k}: {n}" for k, n in sorted(kinds.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
