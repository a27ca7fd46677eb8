#!/usr/bin/env bash
# The main job: the QYS karst tunnel with the cave under the floor and bedding at 60 deg
# (lammps-inputs/qys/qys_bottom_60.in) at its default resolution, under mpirun on all cores, then
# its report (stages I-IV, turning points TP1/PP/TP2, figures) in out/qys_bottom_60/.
#   bash scripts/run_main.sh [NPROCS] [extra lmp -var NAME VALUE pairs, e.g. dx 0.7]
# Progress: LAMMPS's screen output, flushed at each thermo line (every 0.02 s of model time in the
# excavation phase; columns ... cpu cpuremain: wall seconds so far and LAMMPS's estimate of the
# seconds left in the current run); everything also goes to out/qys_bottom_60/log.lammps.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
np=${1:-$(nproc)}
shift || true
vars=()
while [ $# -ge 2 ]; do vars+=(-var "$1" "$2"); shift 2; done
name=qys_bottom_60
out="$top/out/$name"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$top/lammps-inputs/qys"
echo "[main] mpirun -np $np lmp -in $name.in ${vars[*]:-} (log: $out/log.lammps)"
echo "[main] thermo: step time ... CPU (s elapsed) CPULeft (s left in this run)"
t0=$(date +%s)
mpirun --oversubscribe -np "$np" "$top/build/lmp" -in "$name.in" -var out "$out/$name" \
  "${vars[@]}" -log "$out/log.lammps"
t1=$(date +%s)
grep "^QYS in-situ stress phase ended" "$out/log.lammps" || true
"$top/.venv/bin/cdsph" qys "$out/$name.dat" -o "$out" \
  --command "mpirun -np $np lmp -in $name.in ${vars[*]:-}" --wall $((t1 - t0))
"$top/.venv/bin/cdsph" log "$out/log.lammps"
echo "[main] $name: $((t1 - t0)) s of LAMMPS on $np rank(s); report in $out/report.md"
