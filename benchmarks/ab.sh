#!/bin/bash
# Side-by-side timing of two bench_lexls binaries (doc/benchmarks.md 1.4d, 1.4e): the VM's speed
# drifts by up to 30 % within minutes, so two builds are only compared when run alternately.
# usage: benchmarks/ab.sh BINARY_A BINARY_B [ROUNDS]   (CROWDWALK_SHARED_DIR as for bench_lexls)
# prints, per workload, the minimum over the rounds of each binary's median µs (and its median
# iterations), and B / A.
if [ $# -lt 2 ] || [ ! -x "$1" ] || [ ! -x "$2" ]; then
  echo "usage: $0 BINARY_A BINARY_B [ROUNDS] (two executable bench_lexls binaries)" >&2
  exit 2
fi
A=$1; B=$2; R=${3:-3}
for r in $(seq $R); do
  for b in A B; do
    bin=${!b}
    $bin --report --repetitions=3 2>/dev/null | grep -E "^\| (mpc|random|lexls)" | awk -F'|' -v tag=$b '{gsub(/ /,"",$2); print tag, $2, $4, $8}'
  done
done | awk '{k=$2; v=$3; if(!(k in a)) {a[k]=1e9; b[k]=1e9}; if($1=="A" && v<a[k]) {a[k]=v; ia[k]=$4}; if($1=="B" && v<b[k]) {b[k]=v; ib[k]=$4}} END {for (k in a) printf "%-50s A %8.1f (%s it)  B %8.1f (%s it)  B/A %.2f\n", k, a[k], ia[k], b[k], ib[k], b[k]/a[k]}' | sort
