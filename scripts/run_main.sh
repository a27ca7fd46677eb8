#!/usr/bin/env bash
# The main job: until the tunnel decks exist, the dam break at its default resolution under
# mpirun on all cores, ours and the stock twin, with plots and a summary in out/dam_break/.
#   bash scripts/run_main.sh [NPROCS]
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
np=${1:-$(nproc)}
out="$top/out/dam_break"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd "$top/lammps-inputs/benchmarks"
for deck in dam_break dam_break_stock; do
  echo "[main] mpirun -np $np lmp -in $deck.in"
  mpirun --oversubscribe -np "$np" "$top/build/lmp" -in "$deck.in" -var out "$out/$deck" \
    -var dumpevery 1000 -log "$out/log.$deck" -screen none
done
"$top/.venv/bin/cdsph" dam-break "$out/dam_break.dat" --stock "$out/dam_break_stock.dat" \
  -o "$out/dam_break_front.png" \
  --final-dump "$out/dam_break.final.dump" "$out/dam_break_stock.final.dump" | tee "$out/summary.txt"
for deck in dam_break dam_break_stock; do
  "$top/.venv/bin/cdsph" log "$out/log.$deck" | tee -a "$out/summary.txt"
done
echo "[main] results in $out"
