#!/usr/bin/env bash
# Set up CDSPH for LAMMPS on a Debian machine: system packages, LAMMPS 4Feb2025 source
# (Debian's source archive, sha256-checked), build/lmp with this package's styles compiled in,
# and .venv with numpy, scipy, matplotlib, MDAnalysis, tqdm, meshio, mpi4py (built against Open
# MPI), pytest, the LAMMPS Python module bound to build/liblammps.so and this project's package
# cdsph.
#
#   bash scripts/setup.sh                 # everything; a second run with nothing changed takes seconds
#   LAMMPS_SOURCE_DIR=/path bash scripts/setup.sh   # use your own LAMMPS 4Feb2025 checkout
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
log() { printf '[setup] %s\n' "$*"; }

# 1. Debian packages (only when one is missing)
pkgs=(build-essential cmake ninja-build ccache pkg-config openmpi-bin libopenmpi-dev libeigen3-dev
      dpkg-dev xz-utils python3 python3-venv python3-dev libgtest-dev valgrind)
missing=()
for p in "${pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# 2. LAMMPS source: CMake fetches and checks it; fetch here first so that a failure is clear
if [ -z "${LAMMPS_SOURCE_DIR:-}" ]; then
  bash scripts/fetch_lammps.sh "$top/.cache/lammps"
fi

# 3. configure and build (ccache keeps rebuilds short)
export CCACHE_DIR="${CCACHE_DIR:-$top/.cache/ccache}"
if [ ! -f build/build.ninja ]; then
  log "configuring build/"
  cmake -S . -B build -G Ninja ${LAMMPS_SOURCE_DIR:+-DLAMMPS_SOURCE_DIR="$LAMMPS_SOURCE_DIR"} >/dev/null
fi
log "building (ninja)"
ninja -C build -j"$(nproc)" | grep -v '^\[' || true
[ -x build/lmp ] || { echo "[setup] build/lmp was not built" >&2; exit 1; }
build/lmp -h > build/lmp-styles.txt 2>&1 || true    # (no pipe: grep -q would SIGPIPE lmp)
grep -q "sph/fluid-lj" build/lmp-styles.txt || { echo "[setup] build/lmp lacks the CDSPH styles" >&2; exit 1; }

# 4. Python environment
py=python3
[ -x .venv/bin/python ] || { log "creating .venv"; $py -m venv .venv; }
vpy="$top/.venv/bin/python"
if ! "$vpy" -c "import numpy, scipy, matplotlib, MDAnalysis, tqdm, meshio, pytest" 2>/dev/null; then
  log "installing numpy, scipy, matplotlib, MDAnalysis, tqdm, meshio, pytest"
  "$vpy" -m pip install -q --upgrade pip
  "$vpy" -m pip install -q numpy scipy matplotlib MDAnalysis tqdm meshio pytest
fi
if ! "$vpy" -c "import mpi4py" 2>/dev/null; then
  log "building mpi4py against Open MPI"
  MPICC=mpicc "$vpy" -m pip install -q --no-binary mpi4py mpi4py
fi

# 5. LAMMPS Python module: the wheel carries its own copy of liblammps.so, so reinstall it
#    whenever the library changes
lsrc=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' build/CMakeCache.txt)
stamp=.venv/.lammps-wheel.sha256
sum=$(sha256sum build/liblammps.so.0 2>/dev/null || sha256sum build/liblammps.so)
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$sum" ] || ! "$vpy" -c "import lammps" 2>/dev/null; then
  log "installing the LAMMPS Python module into .venv"
  rm -f build/lammps-*.whl
  (cd "$lsrc/python" && "$vpy" install.py -n -p lammps -l "$top/build/liblammps.so" -w "$top/build" \
     -v "$lsrc/src/version.h" >"$top/build/install-python.log" 2>&1 &&
   "$vpy" -m pip install -q --force-reinstall --no-deps "$top"/build/lammps-*.whl \
     >>"$top/build/install-python.log" 2>&1) ||
    { echo "[setup] LAMMPS Python module install failed: see build/install-python.log" >&2; exit 1; }
  echo "$sum" > "$stamp"
fi

# 6. this project's package
if ! "$vpy" -c "import cdsph" 2>/dev/null; then
  log "installing python/ (package cdsph) into .venv"
  "$vpy" -m pip install -q -e python/
fi
log "ready: build/lmp and .venv"
