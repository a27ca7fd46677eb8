"""cdsph.launch, the one way the package, the tests and the benchmarks start LAMMPS: the command
line, -var passing, the log, and the error a failed run raises."""

from __future__ import annotations

import pytest

from cdsph import launch

from conftest import LMP

pytestmark = pytest.mark.skipif(not LMP.exists(), reason="needs build/lmp (scripts/setup.sh)")


def test_command_line_under_mpirun():
    """-log, -screen, -in, then one -var per item, everything after mpirun --oversubscribe."""
    cmd = launch.command("a.in", {"dx": 0.5, "out": "o"}, log="l.log", np_=2, lmp="lmp")
    assert cmd[1:] == ["--oversubscribe", "-np", "2", "lmp", "-log", "l.log", "-screen", "none",
                       "-in", "a.in", "-var", "dx", "0.5", "-var", "out", "o"]
    assert launch.command(None, lmp="lmp", screen=None) == ["lmp", "-log", "none"]


def test_vars_reach_the_deck_and_log_lands_in_cwd(tmp_path):
    """Each -var is an index variable of the deck; a relative log path is taken in the run's
    folder; with -screen none the output is quiet and the log has it."""
    (tmp_path / "v.in").write_text('print "dx is ${dx}, name is ${name}"\n')
    r = launch.run("v.in", tmp_path, {"dx": 0.25, "name": "abc"}, log="v.log").check()
    assert r.ok and r.returncode == 0 and r.log == tmp_path / "v.log"
    assert "dx is 0.25, name is abc" in r.logtext
    assert "dx is" not in r.output


def test_commands_from_stdin(tmp_path):
    r = launch.run(None, tmp_path, {"n": 3}, stdin='print "n = ${n}"\n', screen=None).check()
    assert "n = 3" in r.output and r.log is None


def test_bad_deck_raises_with_the_lammps_error_line(tmp_path):
    """A deck LAMMPS refuses: not ok, and check() raises LammpsError whose message starts with
    LAMMPS's ERROR line (read from the log, the screen being off)."""
    (tmp_path / "bad.in").write_text("units si\nnot_a_command 1\n")
    r = launch.run("bad.in", tmp_path, log="bad.log")
    assert not r.ok and r.returncode != 0
    assert r.errors and r.errors[-1].startswith("ERROR: Unknown command: not_a_command")
    with pytest.raises(launch.LammpsError, match="Unknown command: not_a_command") as exc:
        r.check()
    assert exc.value.error == r.errors[-1]
    assert str(exc.value).startswith("LAMMPS failed: ERROR: Unknown command")
    with pytest.raises(launch.LammpsError, match="Cannot open input script"):
        launch.run_deck(tmp_path / "missing.in", tmp_path / "w", {})


def test_timeout_stops_the_run(tmp_path):
    (tmp_path / "loop.in").write_text("variable i loop 1000000000\nlabel top\nnext i\n"
                                      "jump SELF top\n")
    r = launch.run("loop.in", tmp_path, log="loop.log", timeout=2)
    assert r.timed_out and r.returncode == -1 and not r.ok
    with pytest.raises(launch.LammpsError, match="timed out after 2 s"):
        r.check()


def test_environment_allows_root_but_keeps_what_is_set(monkeypatch):
    monkeypatch.setenv("OMPI_ALLOW_RUN_AS_ROOT", "0")
    monkeypatch.delenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", raising=False)
    env = launch.mpi_env({"X_CDSPH_TEST": 1})
    assert env["OMPI_ALLOW_RUN_AS_ROOT"] == "0" and env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] == "1"
    assert env["X_CDSPH_TEST"] == "1"
