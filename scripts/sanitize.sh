#!/usr/bin/env bash
# Build LAMMPS with this package under AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/lmp) and run a fast subset of the test suite with it (about 5 minutes after the
# build; the build itself about 15 minutes on 2 cores). Needs scripts/setup.sh first (.venv and
# the LAMMPS source under .cache/).
#
#   bash scripts/sanitize.sh              # build + the subset
#   bash scripts/sanitize.sh -k restart   # extra pytest arguments
#
# Leak checking is off (Open MPI's own allocations would drown the report); any ASan or UBSan
# finding stops the run with its report (halt_on_error), which the tests then see as a failure.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
src=$(sed -n 's/^LAMMPS_SOURCE_DIR:PATH=//p' build/CMakeCache.txt)
export CCACHE_DIR="${CCACHE_DIR:-$top/.cache/ccache}"
if [ ! -f build-asan/build.ninja ]; then
  cmake -S . -B build-asan -G Ninja -DLAMMPS_SOURCE_DIR="$src" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCDSPH_BUILD_PLUGIN=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
ninja -C build-asan lmp cdsph_unit | grep -v '^\[' || true
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
build-asan/cdsph_unit
# the fast subset: every style's argument errors, restarts and run boundaries, 1-3 ranks,
# contact, coupling and the time-step rule (no paper-resolution or sweep runs)
CDSPH_LMP="$top/build-asan/lmp" .venv/bin/python -m pytest -q -p no:cacheprovider \
  tests/test_submodels.py tests/test_run_boundaries.py \
  tests/test_water.py tests/test_contact.py \
  "tests/test_rock.py::test_bad_rock_input_gives_named_error" \
  "tests/test_rock.py::test_bad_loading_and_fracture_input" \
  "tests/test_rock.py::test_rock_restart_mid_loading" \
  "tests/test_fsi.py::test_eps_errors" "$@"
