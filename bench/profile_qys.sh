#!/usr/bin/env bash
# Where the time of a QYS step goes: perf record on qys_roof_45, then the per-function report and,
# with --lines, the share of each pass of pair sph/rock-damage (its source compiled once with -g,
# the library relinked; `ninja -C build lmp` afterwards restores the normal build).
#   bash bench/profile_qys.sh [dx (default 0.6)] [--lines]
# Prints the top functions (perf report) and, with --lines, the rock pair's time by pass (line
# ranges of src/pair_sph_rock_damage.cpp found from its comments). Measures; asserts nothing.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
dx=${1:-0.6}
lines=0; [ "${2:-}" = "--lines" ] && lines=1
work=$(mktemp -d)
if [ "$lines" = 1 ]; then
  cmd=$(ninja -C "$top/build" -t commands lmp | grep -- "-c $top/src/pair_sph_rock_damage.cpp")
  (cd "$top/build" && eval "${cmd/ -O3 / -O3 -g }")
  (cd "$top/build" && eval "$(ninja -t commands lmp | grep -- '-o liblammps.so.0')")
fi
cd "$top/lammps-inputs/qys"
perf record -q -F 999 -o "$work/perf.data" "$top/build/lmp" -in qys_roof_45.in -var dx "$dx" \
  -var t_balance 0.003 -var t_end 0.02 -var t_dump 1 -var out "$work/q" -log "$work/log" \
  -screen none > /dev/null 2>&1
perf report -i "$work/perf.data" --no-children --sort symbol > "$work/report.txt" 2>/dev/null
grep -v '^#' "$work/report.txt" | grep -v '^$' | awk 'NR <= 12 {printf "%8s  %s\n", $1, $3}'
if [ "$lines" = 1 ]; then
  src="$top/src/pair_sph_rock_damage.cpp"
  p1=$(grep -n "// pass 1:" "$src" | cut -d: -f1)
  pa=$(grep -n "// per particle, one packed record" "$src" | cut -d: -f1)
  p2=$(grep -n "// pass 2:" "$src" | cut -d: -f1)
  perf annotate -i "$work/perf.data" --stdio -l -s LAMMPS_NS::PairSPHRockDamage::compute \
    > "$work/annotate.txt" 2>/dev/null
  grep -E '^\s+[0-9.]+ +[a-z_/.]+:[0-9]+' "$work/annotate.txt" |
    awk -v p1="$p1" -v pa="$pa" -v p2="$p2" '
      { split($2, a, ":"); l = a[2] + 0
        if (a[1] != "pair_sph_rock_damage.cpp") k = "kernel header and inlined calls"
        else if (l < p1) k = "pass 0 (pair list, kernel values)"
        else if (l < pa) k = "pass 1 (L, A, smoothed stress) and the stress rate"
        else if (l < p2) k = "per-particle records"
        else k = "pass 2 (momentum)"
        s[k] += $1; t += $1 }
      END { for (k in s) printf "%6.1f%% of the rock pair  %s\n", 100 * s[k] / t, k }'
  echo "(restore the normal build: ninja -C build lmp)"
fi
rm -rf "$work"
