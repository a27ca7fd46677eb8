"""The QYS Markdown report (``cdsph qys``, and the end of ``cdsph sweep``): report.md with the
stages, turning points and risk ranking of the runs beside the paper's findings, one figure per
scenario, and results.json (one record per run: its cdsph.qys.Result, stages nested, and its risk
rank)."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

from . import plots, qys


def _f(v, fmt="{:.3f}"):
    return "-" if v is None else fmt.format(v)


def _mpa(p):
    return _f(p and p / 1e6, "{:.2f}")


def _stage(r: qys.Result) -> str:
    return qys.STAGE_NAMES[r.stages.stage - 1]


def _table(ranked: list[qys.Result]) -> list[str]:
    """The results table, one row per run in risk order."""
    lines = ["| scenario | stage | t_II | t_III | t_IV (overall) | TP1 s / MPa | PP s / m/s | "
             "TP2 s / MPa | peak stress MPa | max disp m | cracks t/s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in ranked:
        s = r.stages
        lines.append(
            f"| {r.name} | {_stage(r)} | {_f(s.t_II)} | {_f(s.t_III)} | {_f(s.t_IV)} | "
            f"{_f(s.t_TP1)} / {_mpa(s.p_TP1)} | {_f(s.t_PP)} / {_f(s.v_PP, '{:.2f}')} | "
            f"{_f(s.t_TP2)} / {_mpa(s.p_TP2)} | {s.s_peak / 1e6:.1f} | {r.disp_max:.3f} | "
            f"{r.cracks_tensile}/{r.cracks_shear} |")
    return lines


def _monitors(ranked: list[qys.Result]) -> list[str]:
    """The monitors of each run: the tangential component (the monitor stress of the stages),
    the component the paper names, and the rock probe (IPs and DPs; "-" for a table without it)."""
    lines = ["| scenario | tangential (stages) peak MPa | paper's component peak MPa | "
             "rock probe peak MPa | probe without IPs from s | rock probe mean since MPa |",
             "|---|---|---|---|---|---|"]
    for r in ranked:
        lines.append(
            f"| {r.name} | {qys.monitor_name(r.side)} {r.stages.s_peak / 1e6:.1f} | "
            f"{qys.paper_name(r.side)} {_f(r.s_peak_paper and r.s_peak_paper / 1e6, '{:.1f}')} | "
            f"{_f(r.s_peak_rock and r.s_peak_rock / 1e6, '{:.1f}')} | {_f(r.t_no_ip)} | "
            f"{_f(r.s_rock_no_ip and r.s_rock_no_ip / 1e6, '{:.2f}')} |")
    return lines


def _by_side(results: list[qys.Result], ranked: list[qys.Result]) -> list[str]:
    """Our risk order of each cave position beside the paper's findings."""
    lines = []
    for side in qys.SIDES:
        rs = [r for r in ranked if r.side == side]
        if not rs:
            continue
        agree = qys.order_agreement(results, side)
        lines += [f"- **{side}**: ours, most dangerous first: "
                  + ", ".join(f"{r.dip} deg (stage {_stage(r)})" for r in rs),
                  f"  - paper: {qys.PAPER[side]}",
                  "  - pairs of dips ordered as the paper: "
                  + ("-" if agree is None else f"{100 * agree:.0f}%")]
    return lines


def _paper_numbers(results: list[qys.Result]) -> list[str]:
    """The numbers the paper prints (cave pressures and speeds, roof peak stress, cracks,
    bottom displacement), ours beside them, for the scenarios among ``results``."""
    by = {(r.side, r.dip): r for r in results}
    num = []
    if ("roof", 0) in by:
        st = by["roof", 0].stages
        num.append(f"- qys_roof_0 cave: TP1 {_mpa(st.p_TP1)} MPa (paper 2.75-2.82), PP "
                   f"{_f(st.v_PP, '{:.1f}')} m/s (paper 23.5), TP2 {_mpa(st.p_TP2)} MPa "
                   "(paper 1.25)")
    if ("bottom", 0) in by:
        num.append(f"- qys_bottom_0 cave: PP {_f(by['bottom', 0].stages.v_PP, '{:.1f}')} m/s "
                   "(paper 12.9)")
    roof_peak = {0: 46, 30: 36, 90: 41}
    if any(("roof", d) in by for d in roof_peak):
        num.append("- roof peak monitor stress (MPa), ours / paper: " + ", ".join(
            f"{d} deg {by['roof', d].stages.s_peak / 1e6:.1f}"
            f" / {v}" for d, v in roof_peak.items() if ("roof", d) in by))
    roof = [r for r in results if r.side == "roof"]
    if roof:
        most = max(roof, key=lambda r: r.cracks_tensile + r.cracks_shear)
        nt = sum(r.cracks_tensile for r in roof)
        ns = sum(r.cracks_shear for r in roof)
        num.append(f"- roof cracks: most at {most.dip} deg (paper 45); tensile {nt} against shear "
                   f"{ns} over the roof scenarios (paper: tensile outnumber shear)")
    bottom = sorted([r for r in results if r.side == "bottom"], key=lambda r: r.dip)
    if len(bottom) > 1:
        num.append("- bottom: largest displacement by dip (m) "
                   + ", ".join(f"{r.dip} deg {r.disp_max:.3f}" for r in bottom)
                   + " (paper: grows with dip)")
    return num


def _figures(dats: list[str | Path], results: list[qys.Result], outdir: Path) -> list[str]:
    """Write the summary figure (several runs) and one figure per run; their Markdown lines."""
    lines = []
    if len(results) > 1:
        plots.qys_summary(results, outdir / "qys_summary.png")
        lines += ["![summary](qys_summary.png)", ""]
    for d, r in zip(dats, results):
        dump = Path(d).with_suffix(".dump")
        png = plots.qys_scenario(d, outdir / f"{r.name}.png", dump if dump.exists() else None)
        lines += [f"![{r.name}]({png.name})", ""]
    return lines


def qys_report(dats: list[str | Path], outdir: str | Path, figures: bool = True,
               command: str | None = None, wall: float | None = None) -> Path:
    """Write report.md (with one PNG per scenario and a summary PNG unless ``figures`` is False)
    and results.json into ``outdir`` for the runs ``dats`` (qys_<side>_<dip>.dat); ``command``
    and ``wall`` (s): what made the runs. Returns the path of report.md."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    results = [qys.analyse(d) for d in dats]
    ranked = qys.rank(results)
    lines = ["# QYS karst tunnel: stages, turning points and risk", ""]
    if command:
        lines += [f"Command: `{command}`" + (f" (wall time {wall:.0f} s)" if wall else ""), ""]
    lines += ["Stages (docs/qys.md): I cave hydraulic fracturing, II fracturing of the "
              "water-resistant rock, III block sliding and local inrush, IV collapse and overall "
              "inrush (the turn from local to overall is the start of IV).", ""]
    lines += _table(ranked)
    lines += ["", "Rows are in risk order, most dangerous first (stage reached, then earlier "
              "overall inrush, larger displacement, faster cave water, more cracks).", "",
              "## Monitors", "",
              "The stages follow the tangential component of the IP-only probe (the intact "
              "particles within r_probe of the measuring point, 0 once none is left); the paper "
              "names the component across the rock (vertical for roof and bottom caves, "
              "horizontal for sidewall caves). The rock probe (tables with sigma_v_rock, "
              "sigma_h_rock) averages the tangential component over the IPs and the DPs of the "
              "disc, the DPs with the stress their contacts carry (docs/qys.md).", ""]
    lines += _monitors(ranked)
    lines += ["", "## By cave position, beside the paper", ""]
    lines += _by_side(results, ranked)
    num = _paper_numbers(results)
    if num:
        lines += ["", "## Numbers beside the paper", ""] + num
    if figures:
        lines += ["", "## Figures", ""] + _figures(dats, results, outdir)
    (outdir / "results.json").write_text(json.dumps(
        [{**asdict(r), "risk_rank": i + 1} for i, r in enumerate(ranked)], indent=1))
    path = outdir / "report.md"
    path.write_text("\n".join(lines) + "\n")
    return path
