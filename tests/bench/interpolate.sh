#!/bin/bash
# The interpolation and moments benchmarks: alta-interpolate densifying
# CEA's retro-reflection tape (7,405 scattered samples) onto 9 x 61 x 61
# points of its parametrization by inverse distance (target: under 1 s),
# a MERL slice resampled bilinearly at those positions, and alta-moments
# of the slice (its grid), of a full MERL file's 1,458,000 bins (target:
# under 0.3 s), of the tape (interpolated onto 32^3 points), and of a
# lambert + beckmann fit over MERL's box (Gauss-Legendre at 32^3 and 64^3
# nodes) in the coordinates and under solid angle. Prints what lib.sh's bench prints, for ALTA_BENCH_RUNS runs
# (default 10).
#   tests/bench/interpolate.sh [BUILD_DIR]
# Needs the repository's tests/data, hyperfine, jq and /usr/bin/time. Exit
# status 1 when a check fails, 2 when something is missing; a missed
# target is reported, not failed.
# shellcheck disable=SC2016
set -euo pipefail
NAME=interpolate.sh
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh"
build=$(cd "${1:-build}" && pwd)
runs=${ALTA_BENCH_RUNS:-10}
data=$(cd "$(dirname "$0")/../data" && pwd)
W=$(mktemp -d)
export W BIN=$build/bin
trap 'rm -rf "$W"' EXIT
"$BIN/alta-read-text" "$data/retro-gray-tape.dat" >"$W/tape.bin"
"$BIN/alta-read-text" "$data/gold-metallic-paint.alta" >"$W/gold.bin"
export G="--grid ISOTROPIC_TL_TV_PROJ_DPHI --resolution 9,61,61 --min 0.2618,-1.5708,-1.5708 --max 1.0472,1.5708,1.5708"
"$BIN/alta-interpolate" "$W/tape.bin" $G >"$W/dense.bin"
"$BIN/alta-fit" --model 'lambert + beckmann' "$W/gold.bin" >"$W/gold.model" 2>/dev/null
# Every bin of MERL's layout, the fit's value in each (no bin below the
# horizon is written: a full MERL file as alta-read-merl gives it).
"$BIN/alta-eval" "$W/gold.model" --grid merl >"$W/full-merl.bin"

bench_heading
bench "interpolate tape onto 9 x 61 x 61 (idw, k = 8)" 1 '"$BIN/alta-interpolate" "$W/tape.bin" $G > "$W/o.bin"'
bench "interpolate gold slice at those positions (linear)" - \
  '"$BIN/alta-interpolate" --method linear "$W/gold.bin" "$W/dense.bin" > "$W/o.bin"'
bench "moments of the gold slice (90 x 90 grid, order 4)" - '"$BIN/alta-moments" "$W/gold.bin" > "$W/m.txt"'
bench "moments of a full MERL file (order 4)" 0.3 '"$BIN/alta-moments" "$W/full-merl.bin" > "$W/m.txt"'
bench "moments of the tape (32^3 interpolated, order 4)" - '"$BIN/alta-moments" "$W/tape.bin" > "$W/m.txt"'
bench "moments of a fit over MERL's box (order 4)" - \
  '"$BIN/alta-moments" --model "$W/gold.model" > "$W/m.txt"'
bench "the same under solid angle" - \
  '"$BIN/alta-moments" --model "$W/gold.model" --measure solid-angle > "$W/m.txt"'

# Checks: the densified grid's size, and the same bits on a second run.
n=$("$BIN/alta-info" "$W/dense.bin" | awk '/^samples:/ { print $2 }')
a=$("$BIN/alta-interpolate" "$W/tape.bin" $G | md5sum)
b=$("$BIN/alta-interpolate" "$W/tape.bin" $G | md5sum)
echo "checks: the densified tape holds $n values (want 25281); two runs $( [[ $a == "$b" ]] && echo "give the same bytes" || echo DIFFER)"
[[ $n == 25281 && $a == "$b" ]] || exit 1
