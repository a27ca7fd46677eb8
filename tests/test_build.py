"""The build: styles compiled into lmp, the plugin, the Python module bound to our liblammps."""

from __future__ import annotations

import subprocess

import numpy as np

from cdsph import io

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
