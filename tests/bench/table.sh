#!/bin/bash
# The table benchmarks: alta-read-table on a CSV of 1,000,000 rows (a
# header row, then four angles in degrees and three values per row, 61
# MB; target: under 1 s), from the file and through a pipe, with a
# selection, and on into alta-write-text. The table is written by a short
# Python script, not timed. Prints what lib.sh's bench prints, for
# ALTA_BENCH_RUNS runs (default 10).
#   tests/bench/table.sh [BUILD_DIR]
# Needs python3, hyperfine, jq and /usr/bin/time. Exit status 1 when a
# check fails, 2 when something is missing; a missed target is reported,
# not failed.
# shellcheck disable=SC2016
set -euo pipefail
NAME=table.sh
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-10}
command -v python3 >/dev/null || die "python3 is missing"
W=$(mktemp -d)
export W BIN=$build/bin
trap 'rm -rf "$W"' EXIT

# Half the rows at 633 nm, half at 532, so that --select keeps half.
python3 - "$W/t.csv" <<'PY'
import random, sys
random.seed(1)
with open(sys.argv[1], "w") as f:
    f.write("theta_i,phi_i,theta_o,phi_o,lambda,R,G,B\n")
    for i in range(1000000):
        f.write("%.4f,%.4f,%.4f,%.4f,%d,%.6g,%.6g,%.6g\n" % (
            random.uniform(0, 90), random.uniform(0, 360), random.uniform(-90, 90),
            random.uniform(0, 360), 633 if i % 2 else 532,
            random.random(), random.random(), random.random()))
PY
export C="--columns theta_i=1,phi_i=2,theta_o=3,phi_o=4,value=6-8 --kind rgb --degrees"

bench_heading
bench "read-table 1,000,000 rows x 8 columns (61 MB)" 1 '"$BIN/alta-read-table" $C "$W/t.csv" > "$W/s.bin"'
bench "read-table from a pipe" 1 'cat "$W/t.csv" | "$BIN/alta-read-table" $C > "$W/s.bin"'
bench "read-table --select 5=633 (half the rows)" - \
  '"$BIN/alta-read-table" $C --select 5=633 "$W/t.csv" > "$W/s.bin"'
bench "read-table | write-text" - '"$BIN/alta-read-table" $C "$W/t.csv" | "$BIN/alta-write-text" > "$W/s.alta"'

# Checks: every row was read, and the selection kept half of them.
n=$("$BIN/alta-read-table" $C "$W/t.csv" | "$BIN/alta-info" | awk '/^samples:/ { print $2 }')
k=$("$BIN/alta-read-table" $C --select 5=633 "$W/t.csv" | "$BIN/alta-info" |
  awk '/^samples:/ { print $2 }')
echo "checks: read-table read $n samples (want 1000000), --select 5=633 kept $k (want 500000)"
[[ $n == 1000000 && $k == 500000 ]] || exit 1
