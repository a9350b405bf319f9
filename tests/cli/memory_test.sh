#!/usr/bin/env bash
# A long trajectory CSV costs memory in proportion to its samples' own
# columns, not to the 94 output columns: forces streams the results.
#   memory_test.sh LANDER_GAIT WORKDIR ROWS MAX_RSS_MB
set -eu
lg=$1 dir=$2 rows=$3 max_mb=$4
rm -rf "$dir" && mkdir -p "$dir"
awk -v n="$rows" 'BEGIN { print "t,px,py,pz,vx,vy,vz,ax,ay,az";
  for (i = 0; i < n; i++) { t = i * 1e-3; printf "%.6f,%.9f,-0.761928562251342,%.9f,0,0,0,0,0,0\n", t, 1.36362196595156 + 0.01 * sin(t), 0.01 * (1 - cos(t)) } }' > "$dir/long.csv"
/usr/bin/time -f "%M" -o "$dir/rss_kb" "$lg" forces --trajectory "$dir/long.csv" -o "$dir/forces.csv" > "$dir/out.txt"
kb=$(tail -1 "$dir/rss_kb")
echo "peak RSS $((kb / 1024)) MB for $rows rows (limit $max_mb MB)"
[ "$kb" -le $((max_mb * 1024)) ] || { echo "FAIL: peak RSS above $max_mb MB"; exit 1; }
