#!/bin/bash
# The OpenEXR benchmarks: alta-write-exr on a 512 x 512 RGB dataset (every
# pixel of ALTA's data-example-01.exr, in ALTA's layout of STARK_2D),
# alta-read-exr on that file, and a 512 x 512 model evaluation written as
# an image (target: under 0.3 s), and a full MERL file sliced at phi_d =
# 90 degrees to an image (target: under 0.5 s). Prints hyperfine's
# median and minimum wall time of ALTA_BENCH_RUNS runs (default 10, after
# one warm-up), the median cpu time and the peak RSS of /usr/bin/time.
#   tests/bench/exr.sh [BUILD_DIR]
# Needs the shared data (ALTA_SHARED_DATA, default ../shared/data),
# hyperfine, jq and /usr/bin/time. Exit status 1 when a check fails, 2
# when something is missing; a missed target is reported, not failed.
# The commands are in single quotes: they expand in the sh that hyperfine
# and time(1) start, with the variables exported below.
# shellcheck disable=SC2016
set -euo pipefail
NAME=exr.sh
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-10}
shared=${ALTA_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
export BIN=$build/bin F=$shared/alta/data-example-01.exr
[[ -r $F ]] || die "no $F (the shared data)"
W=$(mktemp -d)
export W
trap 'rm -rf "$W"' EXIT

# Inputs, not timed: every pixel as a stream, and a model of the slice.
"$BIN/alta-read-exr" --keep-invalid "$F" >"$W/s.bin"
cat >"$W/m.json" <<'JSON'
{"model": {"channels": 3, "terms": [
  {"factors": [{"type": "lambert", "parameters": [{"name": "kd", "values": [0.26, 0.061, 0.051]}]}]},
  {"factors": [{"type": "beckmann", "parameters": [{"name": "ks", "values": [0.077, 0.035, 0.029]},
                                                    {"name": "alpha", "values": [0.35]}]}]}]}}
JSON
# A full MERL file: the model at every cell MERL holds above the horizon.
"$BIN/alta-eval" "$W/m.json" --grid merl | "$BIN/alta-write-merl" >"$W/full.merl"

bench_heading

bench "write-exr 512 x 512 RGB (half, zip)" - '"$BIN/alta-write-exr" "$W/s.bin" > "$W/o.exr"'
bench "write-exr 512 x 512 RGB (half, piz)" - \
  '"$BIN/alta-write-exr" --compression piz "$W/s.bin" > "$W/o.exr"'
bench "write-exr 512 x 512 RGB (float, zip)" - '"$BIN/alta-write-exr" --float "$W/s.bin" > "$W/o.exr"'
bench "write-exr 512 x 512 RGB (half, none)" - \
  '"$BIN/alta-write-exr" --compression none "$W/s.bin" > "$W/o.exr"'
bench "read-exr data-example-01.exr (205,898 kept)" - '"$BIN/alta-read-exr" "$F" > "$W/r.bin"'
bench "read-exr --keep-invalid data-example-01.exr" - \
  '"$BIN/alta-read-exr" --keep-invalid "$F" > "$W/r.bin"'
bench "eval 512 x 512 | write-exr (lambert + beckmann)" 0.3 \
  '"$BIN/alta-eval" "$W/m.json" "$W/s.bin" | "$BIN/alta-write-exr" > "$W/o.exr"'
bench "full MERL | slice phi_d = 90 deg | write-exr" 0.5 \
  '"$BIN/alta-read-merl" "$W/full.merl" | "$BIN/alta-slice" --param RUSIN_TH_TD_PD --fix phi_d=90deg | "$BIN/alta-write-exr" > "$W/o.exr"'

# Checks: what was read and written is what it should be.
n=$("$BIN/alta-read-exr" "$F" | "$BIN/alta-info" | awk '/^samples:/ { print $2 }')
"$BIN/alta-eval" "$W/m.json" "$W/s.bin" | "$BIN/alta-write-exr" | "$BIN/alta-read-exr" --keep-invalid >"$W/e.bin"
m=$("$BIN/alta-info" "$W/e.bin" | awk '/^samples:/ { print $2 }')
"$BIN/alta-read-exr" "$W/o.exr" >"$W/slice.bin"
k=$("$BIN/alta-info" "$W/slice.bin" | awk '/^samples:/ { print $2 }')
echo "checks: read-exr kept $n samples (want 205898); the evaluation's image reads back $m (want 262144);"
echo "  the MERL slice's image $k (want 8100, MERL's 90 x 90 cells of theta_h x theta_d)"
[[ $n == 205898 && $m == 262144 && $k == 8100 ]] || exit 1
