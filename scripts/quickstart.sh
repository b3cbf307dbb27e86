#!/bin/bash
# Installs the dependencies, builds alta, and runs the main job on a real
# MERL material bundled in tests/data: read it, convert it to CARTESIAN,
# describe it, write it as ALTA text, fit lambert + beckmann to it, and
# export the fit as GLSL and as a BRDF Explorer file, all into out/.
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
# Fit a diffuse + Beckmann model, measure it, and take it where it is used:
# a GLSL function and a BRDF Explorer file.
"$bin/alta-fit" --model 'lambert + beckmann' -v out/gold-metallic-paint.stream \
  -o out/gold-metallic-paint.model
"$bin/alta-eval" out/gold-metallic-paint.model out/gold-metallic-paint.stream \
  | "$bin/alta-compare" out/gold-metallic-paint.stream -
"$bin/alta-export-glsl" out/gold-metallic-paint.model -o out/gold-metallic-paint.glsl
"$bin/alta-export-glsl" --explorer out/gold-metallic-paint.model -o out/gold-metallic-paint.brdf
echo "wrote out/gold-metallic-paint-cartesian.alta, .model, .glsl and .brdf (BRDF Explorer)"
