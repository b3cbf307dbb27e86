#!/bin/bash
# Fits lambert + beckmann and lambert + blinn to the 20 MERL slices of
# shared/data (ALTA_SHARED_DATA, default ../shared/data) and prints ALTA's
# L2 of each fit (alta-compare), for the table in the README. ALTA's
# data2brdf reached 0.366 on gold-metallic-paint and 5.39 on teflon with
# diffuse + Beckmann.
#   tests/bench/slices.sh [BUILD_DIR]
set -euo pipefail
bin=${1:-build}/bin
shared=${ALTA_SHARED_DATA:-$(dirname "$0")/../../../shared/data}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-24s %14s %14s\n' material lambert+beckmann lambert+blinn
for f in "$shared"/merl-slices/*.alta; do
  name=$(basename "$f" .alta)
  "$bin/alta-read-text" "$f" > "$work/s"
  row=$(printf '%-24s' "$name")
  for model in 'lambert + beckmann' 'lambert + blinn'; do
    "$bin/alta-fit" --model "$model" --multistart 4 -q "$work/s" > "$work/m"
    l2=$("$bin/alta-eval" "$work/m" "$work/s" | "$bin/alta-compare" "$work/s" - | awk '$1 == "l2" {print $2}')
    row+=$(printf ' %14.6g' "$l2")
  done
  echo "$row"
done
