"""The cdsph command as a new user meets it (issue 19): every option explained, --version, bad
input answered by one line and a non-zero exit status (never a traceback), runs identified by
their header, files of a run in progress read up to their last complete row. Inputs are small
files written here (no LAMMPS run, except the calibration's failing deck)."""

from __future__ import annotations

import argparse
import importlib.metadata
import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from cdsph import calibration, cli, io, launch

CDSPH = [sys.executable, "-m", "cdsph.cli"]

# what qys_scene.inc writes before its rows (the label is the -var out, not a scenario name)
QYS_HEADER = ("# /runs/run7: side bottom, dip 60 deg, dx = 2.0 m, h = 2.4 m (water 3 m), dt = 0.00025 s, "
              "cave 35 22.5 R 6.0, probe 35 29.5 r 1.0\n"
              "# in-situ: top 1e+07 right 5e+06 bottom 1e+07 left 5e+06 Pa; strength factor 0.107329\n"
              "# time sigma_v sigma_h disp cracks_tensile cracks_shear cave_p cave_v\n")


def qys_rows(n: int = 200) -> str:
    """n rows of a QYS-like run every 1 ms: the monitor stress rises to a peak at 0.05 s and
    falls, the point moves, the cave water speeds up to 8 m/s at 0.1 s."""
    t = np.arange(n) * 1e-3
    s_h = 5e6 + 4e6 * np.exp(-((t - 0.05) / 0.02) ** 2) - 3e6 * (t > 0.08)
    v = 8.0 * np.exp(-((t - 0.1) / 0.03) ** 2)
    p = 1.2e5 + 2e5 * np.exp(-((t - 0.08) / 0.02) ** 2)
    cols = [t, 2e6 + 0 * t, s_h, 0.2 * t, np.floor(100 * t), np.floor(50 * t), p, v]
    return "".join(" ".join(f"{c[i]:.10g}" for c in cols) + "\n" for i in range(n))


DAM = "# dam break: a = 0.146 m\n# time front height\n" + "".join(
    f"{0.01 * i:g} {0.146 + 0.01 * i:g} 0.292\n" for i in range(30))

LOG = """LAMMPS (4 Feb 2025)
units si
   Step          Time           CPU
         0   0              0
       100   0.1            0.5
Loop time of 0.5 on 1 procs for 100 steps with 400 atoms

Performance: 17.280 ns/day, 1.389 hours/ns, 200.000 timesteps/s, 80.000 katom-step/s
Total wall time: 0:00:00
"""

FRAME = """ITEM: TIMESTEP
{step}
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS ff ff pp
0 1
0 1
-0.5 0.5
ITEM: ATOMS id type x y
1 1 0.1 0.1
2 1 0.2 0.2
3 2 0.3 0.3
"""


def cdsph(*args, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([*CDSPH, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=120)


def assert_one_line_error(p: subprocess.CompletedProcess, *expected: str, status: int = 2):
    """Exit status ``status``, no traceback, and the last stderr line says ``expected``."""
    assert p.returncode == status, (p.returncode, p.stdout, p.stderr)
    assert "Traceback" not in p.stderr, p.stderr
    last = p.stderr.strip().splitlines()[-1]
    for e in expected:
        assert e in last, (e, p.stderr)


@pytest.fixture
def files(tmp_path):
    """Small inputs: a dam-break table, a QYS run named only by its header, a log, a dump."""
    f = {"dam": tmp_path / "dam.dat", "qys": tmp_path / "myrun.dat", "log": tmp_path / "log.lammps",
         "dump": tmp_path / "final.dump", "empty": tmp_path / "empty.dat",
         "text": tmp_path / "notes.txt"}
    f["dam"].write_text(DAM)
    f["qys"].write_text(QYS_HEADER + qys_rows())
    f["log"].write_text(LOG)
    f["dump"].write_text(FRAME.format(step=0) + FRAME.format(step=100))
    f["empty"].write_text("")
    f["text"].write_text("shopping list\n")
    return f


# ------------------------------------------------------------------- help and version

def _actions(parser: argparse.ArgumentParser, path: str = "cdsph"):
    """(command path, action) for every argument of the parser and its subcommands."""
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for name, sub in a.choices.items():
                yield from _actions(sub, f"{path} {name}")
        elif not isinstance(a, (argparse._HelpAction, argparse._VersionAction)):
            yield path, a


def test_every_option_has_help_and_shows_its_default():
    """Walk every parser: each argument has help text; --help prints it, with the default of
    each option that has one."""
    acts = list(_actions(cli.build_parser()))
    assert len(acts) > 45        # the 13 commands' arguments (49 when the issue was filed)
    missing = [f"{p}: {'/'.join(a.option_strings) or a.dest}" for p, a in acts if not a.help]
    assert not missing, missing
    text = cli.build_parser().format_help()
    assert "dam-break" in text and "calibrate" in text
    cal = next(a.choices["calibrate"] for a in cli.build_parser()._actions
               if isinstance(a, argparse._SubParsersAction))
    h = cal.format_help()
    assert "(default: 8)" in h and "(default: 6120000000.0)" in h and "NAME=VALUE" in h
    p = cdsph("qys", "--help")
    assert p.returncode == 0 and "side and dip from the header" in p.stdout
    assert "(default: qys_report)" in p.stdout


def test_version_is_the_package_metadata():
    p = cdsph("--version")
    assert p.returncode == 0
    assert p.stdout.strip() == f"cdsph {importlib.metadata.version('cdsph')}"


# ------------------------------------------------------------------- bad input: one line

@pytest.mark.parametrize("cmd", [["dam-break"], ["qys", "--no-plots"], ["log"], ["ucs"],
                                 ["eps-plot", "-o", "x.png"]])
def test_missing_file(tmp_path, cmd):
    p = cdsph(*cmd[:1], tmp_path / "nothere.dat", *cmd[1:], cwd=tmp_path)
    assert_one_line_error(p, "nothere.dat: no such file (expected a")


def test_empty_file(files):
    assert_one_line_error(cdsph("dam-break", files["empty"]), "empty file (expected a .dat table)")
    assert_one_line_error(cdsph("log", files["empty"]), "empty file (expected a LAMMPS log)")


@pytest.mark.parametrize("cmd,expected", [
    ("ucs", "expected a UCS table with columns strain stress cracks_tensile cracks_shear; "
            "missing strain stress cracks_tensile cracks_shear (found time front height)"),
    ("drop", "expected a drop table with columns time y_cm v_cm ke pe; missing y_cm v_cm ke pe"),
    ("hydrostatic", "missing p_bottom p_mid (found time front height)"),
    ("qys", "dam.dat: expected a QYS run (a header line 'side <roof|bottom|left|right>, dip <deg> "
            "deg'"),
])
def test_table_with_other_columns(files, tmp_path, cmd, expected):
    """A dam-break table given to other commands (KeyError 'strain' / 'sigma_h' before)."""
    extra = ["--no-plots", "-o", tmp_path / "rep"] if cmd == "qys" else []
    assert_one_line_error(cdsph(cmd, files["dam"], *extra), expected)


def test_qys_table_without_its_columns(tmp_path):
    """A QYS header over other columns: the columns a QYS run has, and which are missing."""
    f = tmp_path / "qys_bottom_60.dat"
    f.write_text(QYS_HEADER.replace(" sigma_h", "") + "0 1 2 3 4 5 6\n" * 6)
    assert_one_line_error(cdsph("qys", "--no-plots", "-o", tmp_path / "rep", f),
                          "expected a QYS run's table with columns", "missing sigma_h")


def test_first_row_of_another_width(tmp_path):
    f = tmp_path / "odd.dat"
    f.write_text("# time front height\n0 0.146\n")
    assert_one_line_error(cdsph("dam-break", f), "the header names 3 columns (time front height), "
                                                 "the first row has 2 values")


def test_log_that_is_not_a_log(files):
    """Printed 'nan particle-steps/s' and exit status 0 before."""
    assert_one_line_error(cdsph("log", files["text"]), "expected a LAMMPS log",
                          "found 'shopping list'")
    assert_one_line_error(cdsph("log", files["dam"]), "expected a LAMMPS log")


def test_log_of_a_run_that_did_not_finish(files, tmp_path):
    cut = tmp_path / "cut.lammps"
    cut.write_text(LOG[:LOG.index("Loop time")])
    assert_one_line_error(cdsph("log", cut), "expected a finished run (a 'Loop time of ...' line)")
    p = cdsph("log", files["log"])
    assert p.returncode == 0 and "100 steps, 400 atoms" in p.stdout
    assert "8e+04 particle-steps/s" in p.stdout         # 400 atoms x 100 steps / 0.5 s
    lg = io.read_log(files["log"])
    assert lg.runs[0]["Time"].tolist() == [0.0, 0.1] and lg.performance[0]["katom-step/s"] == 80.0


def test_log_rows_with_nan_are_kept(tmp_path):
    """lammps.formats.LogFile skips thermo rows with letters (nan, inf: a run that blew up); the
    reader keeps them, as the stability maps need them."""
    f = tmp_path / "blown.lammps"
    f.write_text(LOG.replace("       100   0.1            0.5",
                             "        50   0.05           nan\n       100   0.1            inf"))
    lg = io.read_log(f)
    np.testing.assert_array_equal(lg.thermo("CPU"), [0.0, np.nan, np.inf])
    assert lg.thermo("Step").tolist() == [0.0, 50.0, 100.0]


# ------------------------------------------------------------------- runs in progress

def test_truncated_table_is_read_to_its_last_complete_row(files, tmp_path):
    """A QYS run cut in the middle of row 201 (numpy's 'inhomogeneous shape' before): 200 rows
    are read, the warning says so, the report is written."""
    f = tmp_path / "cut.dat"
    text = QYS_HEADER + qys_rows(201)
    f.write_text(text[:text.rindex("\n", 0, -1) + 12])       # 11 characters of the last row
    with pytest.warns(io.IncompleteWarning, match="read 200 complete rows, skipped 1 incomplete"):
        tab = io.read_dat(f)
    assert tab.nrows == 200 and tab.skipped == 1
    assert tab["time"][-1] == pytest.approx(0.199)
    p = cdsph("qys", "--no-plots", "-o", tmp_path / "rep", f)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    assert "warning: " in p.stderr and "read 200 complete rows, skipped 1 incomplete" in p.stderr


def test_complete_table_reads_without_warning(files):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tab = io.read_dat(files["dam"])
    assert tab.nrows == 30 and tab.skipped == 0 and tab.names == ["time", "front", "height"]


def test_truncated_dump(files, tmp_path):
    """A dump cut in its second frame gives its first (IndexError before); cut in its only frame,
    one line."""
    text = files["dump"].read_text()
    cut = tmp_path / "cut.dump"
    cut.write_text(text[:-12])
    with pytest.warns(io.IncompleteWarning, match="read 1 complete frames"):
        frames = io.read_dump(cut)
    assert len(frames) == 1 and frames[0]["x"].tolist() == [0.1, 0.2, 0.3]
    p = cdsph("dam-break", files["dam"], "--final-dump", cut)
    assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
    assert "cut.dump: 2 water particles" in p.stdout and "read 1 complete frames" in p.stderr
    cut.write_text(text[:60])
    assert_one_line_error(cdsph("dam-break", files["dam"], "--final-dump", cut),
                          "cut.dump: expected a LAMMPS dump with a complete frame, found its "
                          "first frame cut off")


# ------------------------------------------------------------------- identity from the header

def test_qys_run_is_identified_by_its_header(files, tmp_path):
    """'myrun.dat' whose header says bottom, 60 deg ('not a QYS scenario name' before); a file
    named qys_roof_0.dat with that header is the bottom 60 deg run too (the header wins)."""
    renamed = tmp_path / "qys_roof_0.dat"
    renamed.write_text(files["qys"].read_text())
    for f in (files["qys"], renamed):
        out = tmp_path / f"rep_{f.stem}"
        p = cdsph("qys", "--no-plots", "-o", out, f)
        assert p.returncode == 0 and "Traceback" not in p.stderr, p.stderr
        assert p.stdout.startswith(f"{f.stem}: stage ")
        res = json.loads((out / "results.json").read_text())
        assert (res[0]["side"], res[0]["dip"]) == ("bottom", 60)


# ------------------------------------------------------------------- calibrate

def test_calibrate_var_is_name_value(monkeypatch, tmp_path):
    """--var dx=0.001 reaches the deck's -var list ('dictionary update sequence' before with
    --var dx); a --var without '=' is a one-line usage error."""
    seen = {}

    def fake(deck, tm, tu, workdir, **kw):
        seen.update(kw["extra"])
        return calibration.Calibration(1, 1, 1, 45, tm, tu, tm, tu, 1, True)

    monkeypatch.setattr(calibration, "calibrate", fake)
    deck = tmp_path / "u.in"
    deck.write_text("print hello\n")
    assert cli.main(["calibrate", "--deck", str(deck), "--var", "dx=0.001", "--var",
                     "t_end=2e-4"]) == 0
    assert seen == {"dx": "0.001", "t_end": "2e-4"}
    assert launch.name_value("a=b=c") == ("a", "b=c")
    p = cdsph("calibrate", "--deck", deck, "--var", "dx")
    assert_one_line_error(p, "argument --var: expected NAME=VALUE (e.g. dx=0.001), got 'dx'")


def test_calibrate_missing_deck_and_lammps_error(tmp_path):
    """A missing deck is named; a deck LAMMPS rejects gives LAMMPS's ERROR line and its log
    (an empty RuntimeError before)."""
    assert_one_line_error(cdsph("calibrate", "--deck", tmp_path / "nope.in"),
                          "--deck", "nope.in: no such file (expected a UCS deck")
    if not Path(launch.lmp_binary()).exists():
        pytest.fail("no LAMMPS binary: run scripts/setup.sh")
    deck = tmp_path / "bad.in"
    deck.write_text("units si\nnot_a_command 1\n")
    p = cdsph("calibrate", "--deck", deck, "--workdir", tmp_path / "w", "--no-progress",
              cwd=tmp_path)
    assert_one_line_error(p, "ERROR: Unknown command: not_a_command", "log: ", "log.lammps",
                          status=1)
