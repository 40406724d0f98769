#!/usr/bin/env bash
# Space-time plot of a run (the paper's trajectory figure): position along the a->b direction
# over time. CAVs red in their own lane and green in the oncoming lane; HDVs of the a->b
# direction blue, of the b->a direction purple. Usage: space_time.sh RUN_DIR [ROAD_LENGTH_M] [DIRECTION]
# DIRECTION (ab or ba, default ab) picks whose CAVs are drawn, as in the paper's figure.
set -euo pipefail
run=$1
length=${2:-2000}
dir=${3:-ab}
csv="$run/trajectories.csv"
png="$run/space_time.png"
data=$(mktemp)
trap 'rm -f "$data"' EXIT
# time, x on the a->b axis, class (0 CAV own lane, 1 CAV oncoming lane, 2 HDV ab, 3 HDV ba)
awk -F, -v L="$length" -v d="$dir" 'NR > 1 {
  x = ($4 == "ab") ? $5 : L - $5
  if ($3 == "cav") { if ($4 != d) next; c = ($6 == "1") ? 1 : 0 }
  else c = ($4 == "ab") ? 2 : 3
  print $1, x, c, $2
}' "$csv" | sort -k4,4 -k1,1n > "$data"
gnuplot <<GP
set terminal pngcairo size 1200,700 noenhanced
set output "$png"
set title "Space-time trajectories ($run)"
set xlabel "time (s)"; set ylabel "position on the a->b axis (m)"
set key outside right
plot "$data" using 1:(\$3==2 ? \$2 : 1/0) with dots lc rgb "#3b6fd4" title "HDV a->b", \
     "$data" using 1:(\$3==3 ? \$2 : 1/0) with dots lc rgb "#8e44ad" title "HDV b->a", \
     "$data" using 1:(\$3==0 ? \$2 : 1/0) with points pt 7 ps 0.3 lc rgb "#d62728" title "CAV own lane", \
     "$data" using 1:(\$3==1 ? \$2 : 1/0) with points pt 7 ps 0.3 lc rgb "#2ca02c" title "CAV oncoming lane"
GP
echo "$png"
