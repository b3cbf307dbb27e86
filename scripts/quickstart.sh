#!/bin/bash
# Installs the dependencies, builds alta, and runs the main job on a real
# MERL material bundled in tests/data: read it, convert it to CARTESIAN,
# describe it, and write it as ALTA text into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
bin=build/bin
mkdir -p out
"$bin/alta-read-text" tests/data/gold-metallic-paint.alta \
  | "$bin/alta-reparam" --to CARTESIAN > out/gold-metallic-paint.stream
"$bin/alta-info" out/gold-metallic-paint.stream
"$bin/alta-write-text" out/gold-metallic-paint.stream -o out/gold-metallic-paint-cartesian.alta
echo "wrote out/gold-metallic-paint-cartesian.alta"
