#!/usr/bin/env bash
# lander-gait gait writes every leg's Hooke reactions into series.csv: a
# column per leg, joint, kind and component, named with frame and unit, and
# every value finite (a number, not nan or inf); and not all zero.
#   gait_hooke_columns_test.sh LANDER_GAIT GAIT.yaml WORKDIR
set -eu
lg=$1 gait=$2 dir=$3
rm -rf "$dir"
"$lg" gait "$gait" -o "$dir" > /dev/null
csv=$dir/series.csv
header=$(head -1 "$csv")
expected=0
for l in 1 2 3 4; do
  for j in 1 2 3; do
    for kind in "FJ$j:N" "MJ$j:N*m" "Fbody_U$j:N" "Mbody_U$j:N*m"; do
      for a in x y z; do
        name="L${l}_${kind%%:*}_${a}@W[${kind#*:}]"
        case ",$header," in
          *",$name,"*) expected=$((expected + 1)) ;;
          *) echo "FAIL: no column $name in $csv"; exit 1 ;;
        esac
      done
    done
  done
done
awk -F, -v expected="$expected" '
  NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^L[1-4]_(FJ|MJ|Fbody_U|Mbody_U)[1-3]_[xyz]@W\[/) col[i] = $i; next }
  {
    for (i in col) {
      if ($i !~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/) { printf "FAIL: %s = %s in row %d\n", col[i], $i, NR; bad = 1; exit 1 }
      if ($i + 0 != 0) nonzero[i] = 1
    }
    rows++
  }
  END {
    if (bad) exit 1
    n = 0; for (i in col) n++
    if (n != expected) { printf "FAIL: %d Hooke columns, expected %d\n", n, expected; exit 1 }
    for (i in col) if (!(i in nonzero)) { printf "FAIL: %s is zero in every row\n", col[i]; exit 1 }
    printf "ok: %d Hooke reaction columns x %d rows, all finite\n", n, rows
  }' "$csv"
