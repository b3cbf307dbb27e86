#!/bin/bash
# Writes the seed corpus of every fuzz target anew, tests/fuzz/corpus/<target>/,
# from the fixtures of tests/data (cut to a few rows), small files written
# here, and what the tools make of them (streams, model files, their JSON):
#
#   bash tests/fuzz/make-corpus.sh BINDIR     # BINDIR: build/bin, the tools
#
# The seeds are committed; run this only to change them, and commit the
# result (tests/fuzz/README.md says where each comes from).
set -euo pipefail
bin=$(cd "${1:?usage: make-corpus.sh BINDIR}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
data=$here/../data
shared=${ALTA_SHARED_DATA:-$here/../../../shared/data}
out=$here/corpus
export PATH=$bin:$PATH
scratch=$(mktemp -d "${TMPDIR:-/tmp}/alta-corpus.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
rm -rf "$out"
mkdir -p "$out"/{stream,alta_data,merl,model_frame,model_json,alta_function,exr,astm,table,rgl}

# ALTA data: the two small fixtures as they are, the first rows of the
# others, and a file of each kind the reader tells apart.
cd "$out/alta_data"
cp "$data/brdf_small_simu_two_layers_txt.alta" two-layers-text.alta
cp "$data/brdf_small_simu_two_layers_binary.alta" two-layers-binary.alta
head -n 30 "$data/Kirby2.dat" >kirby2-head.dat
head -n 25 "$data/gold-metallic-paint.alta" >gold-head.alta
head -n 25 "$data/retro-gray-tape.dat" >retro-head.dat
printf '#DIM 2 2\n#PARAM_IN UNKNOWN\n#VS 2\n1 2 0.5 0.25 0.5 0.75 1.5 2.5\n3 4 0.125 1 0 0.25 0.5 1.25\n' >vs2.alta
printf '#DIM 1 2\n#VS 1\n1 0.5 0.25 0.125 0.0625\n2 1 3 0.5 0.25\n' >vs1.alta
printf '#DIM 1 3\n#PARAM_OUT SPECTRAL\n#WAVELENGTHS 400 550 700\n0.1 1 2 3\n0.2 4 5 6\n' >spectral.alta
printf '#ALTA_BEGIN_HEADER\n#DIM 2 1\n#OUTPUT_KIND luminance\n#UNITS per-steradian-cosine\n#HEADER_ESCAPES backslash\n#ORIGIN a\\x20b\\\\c\\n\n#HISTORY alta-read-text\\tx\n# a comment\n#ALTA_END_HEADER\n0,1,2\r\n3\t4 5\n' >escapes.alta
alta-read-text two-layers-text.alta | alta-write-text --binary >two-layers-rewritten-binary.alta
printf '#DIM 1 1\n#FORMAT binary\n#ENDIAN big\n#BEGIN_STREAM\n\x3f\xf0\x00\x00\x00\x00\x00\x00\x40\x00\x00\x00\x00\x00\x00\x00\n#END_STREAM\n' >big-endian-binary.alta

# Streams: what alta-read-text makes of those, two datasets in one stream,
# a model file, and a stream cut short. Files are named as they are here,
# relative, so that the histories the tools record hold no directory.
streams=$out/stream
alta-read-text two-layers-text.alta >"$streams/two-layers.stream"
alta-read-text kirby2-head.dat >"$streams/kirby2-head.stream"
alta-read-text vs2.alta >"$streams/vs2.stream"
alta-read-text vs1.alta >"$streams/vs1.stream"
alta-read-text spectral.alta >"$streams/spectral.stream"
alta-read-text escapes.alta >"$streams/escapes.stream"
alta-read-text gold-head.alta >"$scratch/gold.stream"
alta-read-text two-layers-text.alta | alta-reparam --to CARTESIAN >"$scratch/two.stream"
(cd "$data" && alta-read-text Kirby2.dat) >"$scratch/kirby2.stream"
cd "$streams"
cat vs2.stream kirby2-head.stream >two-datasets.stream
head -c 200 two-layers.stream >cut-short.stream

# Model files: fits of the small fixtures, analytic and rational.
models=$out/model_frame
cd "$scratch"
fit() { alta-fit -q --no-progress "$@"; }
fit --model 'lambert + beckmann' gold.stream >"$models/lambert-beckmann.model"
fit --model 'ggx*schlick*smith-ggx' two.stream >"$models/ggx-schlick-smith.model"
fit --model 'lambert + blinn' --shared blinn.n two.stream >"$models/lambert-blinn-shared.model"
fit --fitter rational-ls --basis monomial --raw-coordinates --np 3 --nq 3 kirby2.stream \
  >"$models/kirby2-rational.model"
fit --fitter rational-ls --np 6 --nq 4 gold.stream >"$models/gold-rational.model"
cat "$models/lambert-beckmann.model" two.stream >"$models/model-then-dataset.stream"

# Their JSON, as alta-dump prints it and people edit it.
cd "$out/model_json"
for m in "$models"/*.model; do
  alta-dump "$m" >"$(basename "$m" .model).json"
done
printf '{"model": {"channels": 1, "terms": [{"factors": [{"type": "lambert"}]}]}}\n' >minimal.json

# ALTA's function files: the example ALTA ships (tests/fuzz/README.md), and
# one block of each plugin alta reads.
cd "$out/alta_function"
cp "$shared/alta/nonlinear-example-01.brdf" .
head='#ALTA FUNC HEADER\n#DIM 6 1\n#PARAM_IN CARTESIAN\n#ALTA HEADER END\n\n'
printf "$head"'#FUNC nonlinear_function_beckmann\nKs 0.5\na 0.2\n' >beckmann.brdf
printf "$head"'#FUNC nonlinear_fresnel_schlick\nR 0.04\n#FUNC nonlinear_function_retroblinn\nKs 0.3\nN 20\n' \
  >schlick-retroblinn.brdf
printf "$head"'#FUNC nonlinear_fresnel_retroschlick\nR 0.1\n#FUNC nonlinear_function_retrobeckmann\nKs 1\na 0.3\n#FUNC nonlinear_function_diffuse\nkd 0.2\n' \
  >retroschlick-retrobeckmann.brdf
# ALTA's rational functions: its Kirby2 fit (monomials, 1 coordinate), and
# a Chebyshev one of 2 coordinates and 2 channels written here.
cp "$shared/alta/Kirby2.brdf" .
printf '#ALTA FUNC HEADER\n#CMD --func rational_function_chebychev\n#DIM 2 2\n#PARAM_IN STARK_2D\n#ALTA HEADER END\n\n#FUNC rational_function\n#MIN 0 0\n#MAX 1 1\n#NP 3\n#NQ 2\n0 0 0.5\n1 0 0.25\n0 1 -0.125\n0 0 1\n1 0 0.5\n#NP 3\n#NQ 2\n0 0 1\n1 0 2\n0 1 3\n0 0 1\n1 0 -0.25\n' \
  >chebyshev.brdf

# MERL: the first byte chooses how the rest becomes a file (merl.cpp).
cd "$out/merl"
python3 - <<'EOF'
import struct
dims = struct.pack('<3i', 90, 90, 180)
cells = lambda *v: struct.pack('<%dd' % len(v), *v)
# Laid over a file of -1 cells: a few cells in each plane.
rgb = cells(0.5, 1.25, 3.0, -1.0) * 3
open('full-size.seed', 'wb').write(b'\x01' + dims + rgb)
open('full-size-keep-negative.seed', 'wb').write(b'\x03' + dims + rgb)
open('full-size-wrong-dimensions.seed', 'wb').write(b'\x01' + struct.pack('<3i', 90, 90, 360) + rgb)
# As they are: a short file, a file that is text.
open('short.seed', 'wb').write(b'\x00' + dims + cells(1.0, 2.0))
open('text.seed', 'wb').write(b'\x00#DIM 3 3\n0 0 0 1 1 1\n')
EOF

# OpenEXR: the first byte chooses the reader's options (exr.cpp), 0 for
# none. Images of tests/data/make-exr.py (another program's), one read as
# COS_TH_TD with its pixels outside the range kept, and what alta-write-exr
# makes of rgba's pixels (half and zip; float, none and --fill).
cd "$scratch"
for kind in rgba y spectral tiled; do
  python3 "$data/make-exr.py" "$kind" "$kind.exr"
  { printf '\x00'; cat "$kind.exr"; } >"$out/exr/$kind.seed"
done
{ printf '\x05'; cat rgba.exr; } >"$out/exr/rgba-projected.seed"
alta-read-exr --keep-invalid rgba.exr | alta-write-exr >alta-half.exr
{ printf '\x01'; cat alta-half.exr; } >"$out/exr/alta-half-zip.seed"
alta-read-exr rgba.exr | alta-write-exr --float --compression none --fill 0 >alta-float.exr
{ printf '\x00'; cat alta-float.exr; } >"$out/exr/alta-float-filled.seed"

# ASTM E1392: the first byte chooses the unit of the angles (astm.cpp), 0
# for none. A file laid out as Cornell's are (their header keys, blank
# lines, four angles in radians to six decimals, 31 wavelengths; numbers
# made up here), and a file of each layout the reader tells apart.
cd "$out/astm"
python3 - <<'PY'
import math
keys = ["LAB_NAME A lab", "LAB_ADD 1 A Street", "LAB_OPERATOR An Operator", "",
        "SYSTEM_NAME A gonioreflectometer", "APERTURE Circular", "", "SAMPLE_NAME A sample",
        "SAMPLE_TYPE Acrylic", "", "MEAS_NAME BRDF", "FILE_NAME cornell-layout.astm",
        "MEAS_DATE UNKNOWN", "NUM_POINTS 10"]
waves = ",".join("%dnm" % w for w in range(400, 701, 10))
rows = []
for i in range(10):
    ti, ts, ps = 0.174533 * (1 + i % 8), 0.1 * (i + 1), -math.pi + 0.7 * i
    vals = ",".join("%.6f" % (0.01 * (i + 1) * (1 + k / 31) ** 2) for k in range(31))
    rows.append("%.6f,%.6f,%.6f,%.6f,%s" % (ti, 0, ts, ps, vals))
text = "\n".join(keys + ["VARS theta_i,phi_i,theta_s,phi_s," + waves, ""] + rows) + "\n"
open("cornell-layout.seed", "wb").write(b"\x00" + text.encode())
PY
printf '\x00SAMPLE_NAME rgb\r\nNUM_POINTS 2\r\nVARS B, G, R, phi_s, theta_s, phi_i, theta_i\r\n\r\n3, 2, 1, -2.5, 0.5, 0.25, 0.125,\r\n6 5 4 -3 0.75 -1 1e-1\r\n' >rgb.seed
printf '\x00VARS theta_i phi_i theta_s phi_s X Y Z\n0 0 0.5 3.14 0.25 0.5 0.75\n' >xyz.seed
printf '\x00NUM_POINTS 1\nVARS theta_i,phi_i,theta_s,phi_s,BRDF\n0.1,0.2,0.3,0.4,0.5\n' >brdf.seed
printf '\x00VARS theta_i,theta_s,phi_s,400nm,412.5nm,425 nm\n0.5,0.25,-3,1,2,3\n0.5,0.5,3,4,5,6\n' >three-angles.seed
printf '\x02LAB_NAME x\nNUM_POINTS 2\nVARS theta_i,phi_i,theta_s,phi_s,R,G,B\n45,0,30,180,1,2,3\n80,-90,10,90,4,5,6\n' >degrees.seed
printf '\x00NUM_POINTS 3\nVARS theta_i,phi_i,theta_s,phi_s,R,G,B\n0,0,0,0,1,2,3\n0,0,0,0,1,,3\n' >wrong-row.seed

# Tables: the first byte chooses the columns, the delimiter and a
# selection (table.cpp). One seed per layout, and rows that trip it.
cd "$out/table"
printf '\x00# scan\n30,-30,2\n10,20,1\n' >by-position.seed
printf '\x01ti\tpi\tto\tpo\tf\n0.5\t0\t-0.25\t3\t1.5\n"0.1"\t6.5\t0.2\t0\t2\n' >by-name.seed
printf '\x02# th td pd r g b\n0.1 0.2 1.5 1 2 3\n0.3 0.4 0 4 5 6\n' >rusin-rgb.seed
printf '\x13ti;to;lambda;f\n0;10;633;0.5\n0;20;1;0.25\n5;-5;633;1\n' >lambda-select.seed
printf '\x00ti,to,f\n0,10,1\n0,"1""0",x\n' >bad-row.seed
# RGL tensor files: the first byte chooses the values and the reading of the
# valid mask (rgl.cpp), 0 for auto and auto. The files tests/data/make-rgl.py
# writes, each a few KB.
cd "$out/rgl"
for k in good spectral aniso cut magic offset shape dtype missing nan; do
  python3 "$data/make-rgl.py" "$k" "$scratch/$k.bsdf"
  { printf '\x00'; cat "$scratch/$k.bsdf"; } >"$k.seed"
done
{ printf '\x07'; cat "$scratch/good.bsdf"; } >luminance-inverted.seed
{ printf '\x0e'; cat "$scratch/spectral.bsdf"; } >spectral-ignore.seed
