#!/usr/bin/env bash
# Resolution study of the QYS decks (docs/qys.md): one scenario at several particle spacings,
# then the monitors side by side (summary lines and a PNG).
#   bash bench/qys_resolution.sh [SCENARIO] [NPROCS] [DX ...]    (default qys_bottom_60 2 1.0 0.7 0.5)
# Wall time on 2 cores: about 2, 5 and 12 minutes for dx 1.0, 0.7 and 0.5.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
name=${1:-qys_bottom_60}
np=${2:-2}
shift 2 || true
dxs=("$@")
[ ${#dxs[@]} -gt 0 ] || dxs=(1.0 0.7 0.5)
out="$top/out/resolution/$name"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$top/lammps-inputs/qys"
args=()
for dx in "${dxs[@]}"; do
  d="$out/dx$dx"
  mkdir -p "$d"
  t0=$(date +%s)
  mpirun --oversubscribe -np "$np" "$top/build/lmp" -in "$name.in" -var dx "$dx" \
    -var out "$d/$name" -log "$d/log.lammps" -screen none
  echo "[resolution] $name dx $dx: $(( $(date +%s) - t0 )) s on $np rank(s)"
  args+=("$dx=$d/$name.dat")
done
"$top/.venv/bin/python" - "$out" "${args[@]}" <<'PY'
import sys
from cdsph import plots, qys
out, pairs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
for dx, d in pairs:
    r = qys.analyse(d)
    s = r.stages
    print(f"dx {dx}: stage {s.stage}, t_II {s.t_II}, t_III {s.t_III}, t_IV {s.t_IV}, "
          f"peak {s.s_peak and s.s_peak / 1e6:.2f} MPa at {s.t_peak}, PP {s.v_PP:.2f} m/s at "
          f"{s.t_PP:.3f} s, max disp {r.disp_max:.3f} m, cracked area "
          f"{(r.cracks_tensile + r.cracks_shear) * float(dx) ** 2:.0f} m2 "
          f"({r.cracks_tensile} tensile, {r.cracks_shear} shear)")
print("wrote", plots.qys_resolution({float(dx): d for dx, d in pairs}, f"{out}/resolution.png"))
PY
