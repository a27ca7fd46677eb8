"""The build: styles compiled into lmp, the plugin, the Python module bound to our liblammps."""

from __future__ import annotations

import os
import shutil
import subprocess

import numpy as np

from cdsph import io, launch

from conftest import BENCH, LMP, ROOT, run_lmp

STYLES = {"pair": ["sph/fluid-lj", "sph/rock-damage"],
          "fix": ["cdsph/integrate", "cdsph/fracture", "cdsph/load"],
          "compute": ["sph/probe"]}


def test_lmp_lists_package_styles():
    out = subprocess.run([str(LMP), "-h"], capture_output=True, text=True).stdout
    for names in STYLES.values():
        for n in names:
            assert n in out, n
    # and the stock packages the comparisons need
    for n in ("sph/taitwater", "smd/tlsph", "granular"):
        assert n in out, n


def test_python_module_uses_our_library():
    import lammps

    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none"])
    try:
        assert lmp.version() == 20250204
        assert lmp.has_style("pair", "sph/fluid-lj")
        assert lmp.has_style("fix", "cdsph/integrate")
    finally:
        lmp.close()


def test_plugin_gives_the_same_run(tmp_path):
    """build/cdsphplugin.so registers the styles; loaded over the built-in ones it must give the
    same hydrostatic probe pressures as the built-in styles, to the last digit."""
    plugin = ROOT / "build" / "cdsphplugin.so"
    assert plugin.exists()
    res = {}
    for name, pre in [("builtin", ""), ("plugin", f"plugin load {plugin}\n")]:
        d = tmp_path / name
        d.mkdir()
        (d / "w.in").write_text(pre + f"variable out index {d}/h\nvariable t_end index 0.1\n"
                                "include hydrostatic.in\n")
        p = run_lmp(d / "w.in", d)
        if pre:
            assert "Overriding built-in pair style sph/fluid-lj from plugin" in p.stdout
        res[name] = io.read_dat(d / "h.dat")
    for col in ("p_bottom", "p_mid"):
        assert np.array_equal(res["builtin"][col], res["plugin"][col])


def _hydrostatic(d, pre=""):
    """The hydrostatic column for 0.1 s, after the lines ``pre``: its probe pressures."""
    d.mkdir(parents=True, exist_ok=True)
    (d / "w.in").write_text(pre + f"variable out index {d}/h\nvariable t_end index 0.1\n"
                            "variable t_dump index 0\ninclude hydrostatic.in\n")
    p = run_lmp(d / "w.in", d)
    return p, io.read_dat(d / "h.dat")


def test_lmp_lists_cdsph_among_installed_packages():
    """lmp -h's 'Installed packages' and the library's installed_packages name CDSPH (the top
    CMakeLists.txt writes it into LAMMPS's lmpinstalledpkgs.h)."""
    out = subprocess.run([str(LMP), "-h"], capture_output=True, text=True).stdout
    block = out.split("Installed packages:", 1)[1].split("List of individual style", 1)[0]
    assert "CDSPH" in block.split() and "SPH" in block.split()
    import lammps

    lmp = lammps.lammps(cmdargs=["-log", "none", "-screen", "none"])
    try:
        assert "CDSPH" in lmp.installed_packages
    finally:
        lmp.close()


def test_install_rule_puts_the_plugin_where_lammps_finds_it(tmp_path):
    """cmake --install --component cdsph: the plugin in <prefix>/lib/lammps/plugins, which
    LAMMPS_PLUGIN_PATH makes LAMMPS load at start-up, and the decks in
    <prefix>/share/cdsph/lammps-inputs."""
    subprocess.run(["cmake", "--install", str(ROOT / "build"), "--prefix", str(tmp_path),
                    "--component", "cdsph"], check=True, capture_output=True)
    plugins = tmp_path / "lib" / "lammps" / "plugins"
    assert (plugins / "cdsphplugin.so").is_file()
    decks = tmp_path / "share" / "cdsph" / "lammps-inputs"
    assert (decks / "benchmarks" / "hydrostatic.in").is_file()
    assert (decks / "qys" / "qys_scene.inc").is_file() and not list(decks.rglob("*.dat"))
    assert (decks / "benchmarks" / "README.md").is_file()
    assert list(decks.glob("benchmarks/log.*.sliding_block.g++.1"))      # the reference logs
    assert not list(decks.rglob("log.lammps"))
    (tmp_path / "i.in").write_text("info\n")
    p = subprocess.run([str(LMP), "-in", str(tmp_path / "i.in"), "-log", "none"],
                       capture_output=True, text=True,
                       env={**launch.mpi_env(), "LAMMPS_PLUGIN_PATH": str(plugins)})
    assert f"Loaded 1 plugins from {plugins}" in p.stdout, p.stdout[-2000:]


def test_standalone_plugin_build(tmp_path):
    """plugin/CMakeLists.txt (after LAMMPS's examples/plugins): cdsphplugin.so from src/ and the
    LAMMPS headers only, no LAMMPS build; loaded over the built-in styles it gives the built-in
    run to the last digit (about 30 s to compile on 2 cores, seconds with ccache)."""
    b = tmp_path / "build-plugin"
    cfg = ["cmake", "-S", str(ROOT / "plugin"), "-B", str(b), "-G", "Ninja"]
    env = dict(os.environ)
    if shutil.which("ccache"):
        cfg.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        env.setdefault("CCACHE_DIR", str(ROOT / ".cache" / "ccache"))
    subprocess.run(cfg, check=True, capture_output=True, env=env)
    subprocess.run(["ninja", "-C", str(b)], check=True, capture_output=True, env=env)
    plugin = b / "cdsphplugin.so"
    assert plugin.is_file()
    _, ref = _hydrostatic(tmp_path / "builtin")
    p, res = _hydrostatic(tmp_path / "standalone", f"plugin load {plugin}\n")
    assert "Overriding built-in pair style sph/fluid-lj from plugin" in p.stdout
    for col in ("p_bottom", "p_mid"):
        assert np.array_equal(ref[col], res[col])
