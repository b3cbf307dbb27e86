#!/bin/bash
# The RGL benchmarks: alta-read-rgl on the database's golden yellow vinyl
# (vch_golden_yellow_rgb.bsdf: 8 incident directions, a 128 x 128 vndf and
# a 32 x 32 rgb grid each, 659 KB): its measured samples, and its BSDF on
# the full MERL grid (1,111,432 bins above the horizon; target: under 2 s),
# to /dev/null and on into alta-write-merl (the file BRDF Explorer opens).
# Prints what lib.sh's bench prints, for ALTA_BENCH_RUNS runs (default 5).
#   tests/bench/rgl.sh [BUILD_DIR]
# Needs the shared data (ALTA_SHARED_DATA, default ../shared/data),
# hyperfine, jq and /usr/bin/time. Exit status 1 when a check fails, 2
# when something is missing; a missed target is reported, not failed.
# The commands are in single quotes: they expand in the sh that hyperfine
# and time(1) start, with the variables exported below.
# shellcheck disable=SC2016
set -euo pipefail
NAME=rgl.sh
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-5}
shared=${ALTA_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
export BIN=$build/bin F=$shared/rgl/vch_golden_yellow_rgb.bsdf
[[ -r $F ]] || die "no $F (the shared data)"
W=$(mktemp -d)
export W
trap 'rm -rf "$W"' EXIT

bench_heading
bench "read-rgl measured samples (8 x 32 x 32)" - '"$BIN/alta-read-rgl" "$F" > "$W/s.bin"'
bench "read-rgl --grid merl > /dev/null" 2 '"$BIN/alta-read-rgl" "$F" --grid merl > /dev/null'
bench "read-rgl --grid merl | write-merl" 2 \
  '"$BIN/alta-read-rgl" "$F" --grid merl | "$BIN/alta-write-merl" > "$W/m.binary"'

# Checks: the MERL grid's bins above the horizon, all of them written.
n=$("$BIN/alta-read-rgl" "$F" --grid merl | "$BIN/alta-info" | awk '/^samples:/ { print $2 }')
echo "checks: read-rgl --grid merl wrote $n samples (want 1111432, the bins above the horizon)"
[[ $n == 1111432 ]] || exit 1
