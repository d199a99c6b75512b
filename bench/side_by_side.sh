#!/usr/bin/env bash
# One table of every integrator on the default bench and of the default walk,
# for each build given (each built against its own Simbody library: the quick
# start's build/ on the Release library, and one configured with
# MRKNEE_SIMBODY=debian or by plain cmake on Debian's), in one run:
#   bench/side_by_side.sh build build-debian
# Each build's mrknee_bench runs its VsReference benchmarks (one core each, one
# after the other) and the rows come out together as a Markdown table.
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: bench/side_by_side.sh BUILD_DIR [BUILD_DIR...]" >&2; exit 2; }
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
for b in "$@"; do
  [ -x "$b/bench/mrknee_bench" ] || { echo "side_by_side: no $b/bench/mrknee_bench (build it first)" >&2; exit 2; }
  echo "side_by_side: $b" >&2
  MRKNEE_BENCH_ROWS=$rows "$b/bench/mrknee_bench" --benchmark_filter='VsReference' >/dev/null
done
echo "| run, integrator | Simbody | x real time (CPU) | x real time (wall) | realizations / ms | knee dev, 12-bit (deg) | knee dev, ideal (deg) | metric z | worst metric |"
echo "|---|---|---|---|---|---|---|---|---|"
sort -t$'\t' -s -k1,1 "$rows" | awk -F'\t' '{printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9}'
