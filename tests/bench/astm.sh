#!/bin/bash
# The ASTM benchmarks: alta-read-astm on Cornell's acryl_blue.astm (1,439
# rows of 4 angles and 31 wavelengths, 455 KB; target: under 0.1 s), from
# the file and through a pipe, and read on into alta-write-text and
# through alta-reparam --to RUSIN_TH_TD_PD. Prints hyperfine's median and
# minimum wall time of ALTA_BENCH_RUNS runs (default 10, after one
# warm-up), the median cpu time and the peak RSS of /usr/bin/time.
#   tests/bench/astm.sh [BUILD_DIR]
# Needs the shared data (ALTA_SHARED_DATA, default ../shared/data),
# hyperfine, jq and /usr/bin/time. Exit status 1 when a check fails, 2
# when something is missing; a missed target is reported, not failed.
# The commands are in single quotes: they expand in the sh that hyperfine
# and time(1) start, with the variables exported below.
# shellcheck disable=SC2016
set -euo pipefail
NAME=astm.sh
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-10}
shared=${ALTA_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
export BIN=$build/bin F=$shared/astm/acryl_blue.astm
[[ -r $F ]] || die "no $F (the shared data)"
W=$(mktemp -d)
export W
trap 'rm -rf "$W"' EXIT

bench_heading

bench "read-astm acryl_blue.astm (1,439 x 31)" 0.1 '"$BIN/alta-read-astm" "$F" > "$W/s.bin"'
bench "read-astm from a pipe" 0.1 'cat "$F" | "$BIN/alta-read-astm" > "$W/s.bin"'
bench "read-astm | write-text" - '"$BIN/alta-read-astm" "$F" | "$BIN/alta-write-text" > "$W/s.alta"'
bench "read-astm | reparam --to RUSIN_TH_TD_PD" - \
  '"$BIN/alta-read-astm" "$F" | "$BIN/alta-reparam" --to RUSIN_TH_TD_PD > "$W/r.bin"'

# Checks: what was read is the file's rows.
n=$("$BIN/alta-read-astm" "$F" | "$BIN/alta-info" | awk '/^samples:/ { print $2 }')
rows=$(awk '/^VARS/ { v = 1; next } v && NF { n++ } END { print n }' "$F")
echo "checks: read-astm read $n samples (want $rows, the file's rows after VARS)"
[[ $n == "$rows" && $n == 1439 ]] || exit 1
