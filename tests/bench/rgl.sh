#!/bin/bash
# The RGL benchmarks: alta-read-rgl on the database's golden yellow vinyl
# (vch_golden_yellow_rgb.bsdf: 8 incident directions, a 128 x 128 vndf and
# a 32 x 32 rgb grid each, 659 KB): its measured samples, and its BSDF on
# the full MERL grid (1,111,432 bins above the horizon; target: under 2 s),
# to /dev/null and on into alta-write-merl (the file BRDF Explorer opens).
# Prints hyperfine's median and minimum wall time of ALTA_BENCH_RUNS runs
# (default 5, after one warm-up), the median cpu time and the peak RSS of
# /usr/bin/time.
#   tests/bench/rgl.sh [BUILD_DIR]
# Needs the shared data (ALTA_SHARED_DATA, default ../shared/data),
# hyperfine, jq and /usr/bin/time. Exit status 1 when a check fails, 2
# when something is missing; a missed target is reported, not failed.
# The commands are in single quotes: they expand in the sh that hyperfine
# and time(1) start, with the variables exported below.
# shellcheck disable=SC2016
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-5}
shared=${ALTA_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
export BIN=$build/bin F=$shared/rgl/vch_golden_yellow_rgb.bsdf
die() { echo "rgl.sh: $*" >&2; exit 2; }
[[ -r $F ]] || die "no $F (the shared data)"
for t in hyperfine jq /usr/bin/time; do command -v "$t" >/dev/null || die "$t is missing"; done
W=$(mktemp -d)
export W
trap 'rm -rf "$W"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "load average $(cut -d' ' -f1-3 /proc/loadavg); $runs runs each"
printf '%-52s %8s %8s %8s %8s  %s\n' benchmark "median s" "min s" "cpu s" "peak MiB" target
bench() {  # NAME TARGET_S COMMAND
  hyperfine --style none --runs "$runs" --warmup 1 --export-json "$W/hf.json" "$3" >/dev/null 2>"$W/hf.err" ||
    { cat "$W/hf.err" >&2; die "'$1' failed"; }
  : >"$W/time.all"
  for ((i = 0; i < runs; ++i)); do
    /usr/bin/time -f '%U %S %M' -o "$W/time.one" sh -c "$3"
    cat "$W/time.one" >>"$W/time.all"
  done
  local wall best cpu rss verdict=""
  wall=$(jq '.results[0].median' "$W/hf.json")
  best=$(jq '.results[0].min' "$W/hf.json")
  cpu=$(awk '{ print $1 + $2 }' "$W/time.all" | median)
  rss=$(awk '$3 > m { m = $3 } END { printf "%.1f", m / 1024 }' "$W/time.all")
  if [[ $2 != - ]]; then
    verdict="<= $2 s: $(awk -v a="$wall" -v b="$2" 'BEGIN { print a <= b ? "pass" : "MISS" }')"
  fi
  printf '%-52s %8.3f %8.3f %8.2f %8s  %s\n' "$1" "$wall" "$best" "$cpu" "$rss" "$verdict"
}

bench "read-rgl measured samples (8 x 32 x 32)" - '"$BIN/alta-read-rgl" "$F" > "$W/s.bin"'
bench "read-rgl --grid merl > /dev/null" 2 '"$BIN/alta-read-rgl" "$F" --grid merl > /dev/null'
bench "read-rgl --grid merl | write-merl" 2 \
  '"$BIN/alta-read-rgl" "$F" --grid merl | "$BIN/alta-write-merl" > "$W/m.binary"'

# Checks: the MERL grid's bins above the horizon, all of them written.
n=$("$BIN/alta-read-rgl" "$F" --grid merl | "$BIN/alta-info" | awk '/^samples:/ { print $2 }')
echo "checks: read-rgl --grid merl wrote $n samples (want 1111432, the bins above the horizon)"
[[ $n == 1111432 ]] || exit 1
