#!/usr/bin/env bash
# Space-time plot of a run (the paper's trajectory figure): position along the a->b axis over
# time, as space_time.png and space_time.svg in the run folder. Colours from the Okabe-Ito
# palette (distinguishable with every common colour-vision deficiency), told apart by marker too:
# HDVs of the a->b direction in sky blue, of the b->a direction in grey (small dots); CAVs of the
# drawn direction in blue while in their own lane and in vermillion (triangles) while in the
# oncoming lane. The title names the run by its config (mode, flow, penetration, seed,
# profile), not by its folder.
# Usage: space_time.sh RUN_DIR [ROAD_LENGTH_M] [DIRECTION]
# DIRECTION (ab or ba, default ab) picks whose CAVs are drawn, as in the paper's figure.
set -euo pipefail
run=$1
length=${2:-2000}
dir=${3:-ab}
csv="$run/trajectories.csv"
data=$(mktemp)
trap 'rm -f "$data"' EXIT
# The value of `key = value` in the resolved config.toml (first match; quotes dropped).
setting() { awk -F' = ' -v k="$1" '$1 == k { gsub(/["\047]/, "", $2); print $2; exit }' "$run/config.toml" 2>/dev/null; }
title="Space-time trajectories (CAVs of direction $dir)\\n$(setting mode) mode, $(setting profile) profile, flow $(setting flow) veh/min per direction, penetration $(setting penetration), seed $(setting seed)"
# time, x on the a->b axis, class (0 CAV own lane, 1 CAV oncoming lane, 2 HDV ab, 3 HDV ba)
awk -F, -v L="$length" -v d="$dir" 'NR > 1 {
  x = ($4 == "ab") ? $5 : L - $5
  if ($3 == "cav") { if ($4 != d) next; c = ($6 == "1") ? 1 : 0 }
  else c = ($4 == "ab") ? 2 : 3
  print $1, x, c, $2
}' "$csv" | sort -k4,4 -k1,1n > "$data"
plot() {  # $1: terminal line, $2: output file
  gnuplot <<GP
$1
set output "$2"
set title "$title" noenhanced
set xlabel "time (s)"; set ylabel "position on the a->b axis (m)"
set key outside right top box opaque
plot "$data" using 1:(\$3==2 ? \$2 : 1/0) with points pt 7 ps 0.15 lc rgb "#56B4E9" title "HDV a->b", \
     "$data" using 1:(\$3==3 ? \$2 : 1/0) with points pt 7 ps 0.15 lc rgb "#999999" title "HDV b->a", \
     "$data" using 1:(\$3==0 ? \$2 : 1/0) with points pt 7 ps 0.3 lc rgb "#0072B2" title "CAV, own lane", \
     "$data" using 1:(\$3==1 ? \$2 : 1/0) with points pt 9 ps 0.5 lc rgb "#D55E00" title "CAV, oncoming lane"
GP
}
plot "set terminal pngcairo size 1200,700 noenhanced" "$run/space_time.png"
plot "set terminal svg size 1200,700 noenhanced" "$run/space_time.svg"
echo "$run/space_time.png"
