#!/usr/bin/env bash
# Records what users get from alta: the outputs of the README's pipelines on
# the bundled data, of every pipeline case (its stdout, stderr, exit status
# and every file it leaves in $SCRATCH), and of every exporter on a model of
# every component, into OUTDIR, then prints one "SHA-256  path" line per
# output, sorted.
#
#   bash tests/compat/record.sh BINDIR OUTDIR > manifest
#
# OUTDIR is emptied first. Streams and model files record the command lines
# that made them (their history), so everything runs under one fixed root,
# $ALTA_COMPAT_ROOT (default /tmp/alta-compat), with the data reached
# through symbolic links there: the same build gives the same bytes from any
# checkout. Two fields vary from run to run and are set to 0 before hashing
# (compat.py): a fitted model's seconds, and "in N s" in fitters' -v lines.
# check.sh compares the manifest with tests/compat/manifest.sha256.
set -u -o pipefail

if [ $# -ne 2 ] || [ ! -d "$1" ]; then
  echo "usage: bash $0 BINDIR OUTDIR" >&2
  exit 2
fi
BIN=$(cd "$1" && pwd)
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
TESTS=$(cd "$HERE/.." && pwd)
ROOT=${ALTA_COMPAT_ROOT:-/tmp/alta-compat}
OUT=$2
SHARED_SRC=${ALTA_SHARED_DATA:-$TESTS/../../shared/data}

rm -rf "$ROOT/run"
mkdir -p "$ROOT/run" "$OUT"
OUT=$(cd "$OUT" && pwd)
find "$OUT" -mindepth 1 -delete
mkdir -p "$ROOT/run/tests"
ln -sfn "$TESTS/data" "$ROOT/run/tests/data"
ln -sfn "$TESTS/data" "$ROOT/data"
[ -d "$SHARED_SRC" ] && ln -sfn "$(cd "$SHARED_SRC" && pwd)" "$ROOT/shared"
mkdir -p "$ROOT/pybin"
if py=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) && [ -x "$py" ]; then
  ln -sfn "$py" "$ROOT/pybin/python3"
fi
export PATH="$BIN:$ROOT/pybin:$PATH" DATA="$ROOT/data" SHARED="$ROOT/shared" LC_ALL=C
export TZ=UTC

# Runs a bash snippet in directory $1 with stdout, stderr and status kept as
# $2.out, $2.err and $2.code under OUTDIR.
run_in() {
  local dir=$1 name=$2 snippet=$3
  mkdir -p "$(dirname "$OUT/$name")"
  (cd "$dir" && timeout 300 bash -u -o pipefail -c "$snippet") </dev/null \
    >"$OUT/$name.out" 2>"$OUT/$name.err"
  echo $? >"$OUT/$name.code"
}

# --- The README's pipelines and the quick start, on the bundled data. ----
W=$ROOT/run/readme
mkdir -p "$W"
run_in "$W" readme/quickstart '
alta-read-text $DATA/gold-metallic-paint.alta | alta-reparam --to CARTESIAN > gold.stream
alta-info gold.stream
alta-write-text gold.stream -o gold-cartesian.alta
alta-fit --model "lambert + beckmann" -v gold.stream -o gold.model
alta-eval gold.model gold.stream | alta-compare gold.stream -
alta-export-glsl gold.model -o gold.glsl
alta-export-glsl --explorer gold.model -o gold.brdf
alta-export-cpp gold.model -o gold.h
alta-export-matlab --name gold_fit gold.model -o gold_fit.m
alta-dump gold.model > gold.model.json
alta-dump gold.stream > gold.stream.json'
run_in "$W" readme/merl '
alta-read-text $DATA/gold-metallic-paint.alta | alta-write-merl > gold.binary
alta-read-merl gold.binary | alta-info
alta-read-merl gold.binary | alta-clip --max 0.8,0.8,10 | alta-reparam --to CARTESIAN \
  | alta-write-text > gold-merl-cartesian.alta
alta-read-text $DATA/gold-metallic-paint.alta | alta-reparam --to RUSIN_TH_TD_PD \
  | alta-write-merl > gold-rusin.binary
alta-read-text $DATA/gold-metallic-paint.alta > gold.stream
alta-fit --model "lambert + beckmann" gold.stream > gold.model
alta-eval gold.model --grid merl | alta-write-merl > gold-fit.binary
alta-eval gold.model --grid RUSIN_TH_TD --resolution 16,8 --min 0,0 --max 1.5,1.5 | alta-write-text > grid.alta'
# The README's images: ALTA's example slice fitted, and readme/merl's fit
# (gold.model) written as ALTA's 512 x 512 STARK_2D slice and read back.
if [ -d "$ROOT/shared" ]; then
  run_in "$W" readme/exr '
alta-read-exr -v $SHARED/alta/data-example-01.exr | alta-fit --model "lambert + beckmann" > fabric.model
alta-eval gold.model --grid STARK_2D --resolution 512,512 \
  | alta-write-exr --fill 0 > gold-fit.exr
alta-read-exr -v gold-fit.exr | alta-info
alta-read-text $SHARED/alta/Kirby2.dat > kirby2.stream
alta-eval $SHARED/alta/Kirby2.brdf kirby2.stream | alta-compare kirby2.stream -'
fi
# The README's MERL slice as an image on MERL's own bins.
run_in "$W" readme/merl-slice-exr '
alta-read-merl gold.binary | alta-slice --param RUSIN_TH_TD_PD --fix phi_d=90deg \
  | alta-write-exr > gold-slice.exr
alta-read-exr -v gold-slice.exr | alta-info'
# The README's pictures: readme/merl's slice and its fit's error.
run_in "$W" readme/png '
alta-read-merl gold.binary | alta-slice --param RUSIN_TH_TD_PD --fix phi_d=90deg > gold-slice.stream
alta-write-png --log --scale 4 gold-slice.stream > gold-slice.png
alta-eval gold.model gold-slice.stream | alta-diff gold-slice.stream - \
  | alta-write-png --colormap diverging --scale 4 > gold-error.png'
run_in "$W" readme/retro '
alta-read-text $DATA/retro-gray-tape.dat | alta-clip --min -1,-1,-1 --ymax 0.1 | alta-info
alta-read-text $DATA/retro-gray-tape.dat | alta-write-text --binary > retro.bin.alta
alta-read-text retro.bin.alta | alta-write-text > retro.txt.alta
alta-read-text $DATA/retro-gray-tape.dat | alta-fit --fitter rational-ls --np 10 --nq 10 -v > retro-rational.model
alta-read-text $DATA/retro-gray-tape.dat | alta-fit --fitter rational-ls --np 10 --nq 10 --allow-poles > retro-poles.model'
# The README's interpolation, moments and albedo.
run_in "$W" readme/interpolate '
alta-read-text $DATA/retro-gray-tape.dat > retro.stream
alta-interpolate retro.stream --grid ISOTROPIC_TL_TV_PROJ_DPHI --resolution 9,61,61 \
  --min 0.2618,-1.5708,-1.5708 --max 1.0472,1.5708,1.5708 > retro-dense.stream
alta-info retro-dense.stream
alta-read-text $DATA/gold-metallic-paint.alta > gold.stream
alta-interpolate --method linear gold.stream retro-dense.stream | alta-info
alta-moments --order 3 gold.stream
alta-moments --order 2 --json retro.stream'
run_in "$W" readme/albedo '
alta-albedo --theta 0:10:80 gold.model
alta-moments --model gold.model --param RUSIN_TH_TD --order 2'
if [ -d "$ROOT/shared" ]; then
  run_in "$W" readme/moments-alta '
alta-read-exr --keep-invalid $SHARED/alta/data-example-01.exr | alta-moments --alta --order 3'
fi
run_in "$W" readme/fitters '
alta-read-text $DATA/gold-metallic-paint.alta > gold.stream
for f in ceres eigen nlopt ipopt; do
  alta-fit --fitter $f --model "lambert + beckmann" -v gold.stream -o fit-$f.model
  alta-eval fit-$f.model gold.stream | alta-compare gold.stream -
done
alta-fit --model "lambert + blinn" --multistart 4 gold.stream -o multistart.model
alta-fit --model "lambert + ggx*schlick*smith-ggx" --metric cosine gold.stream -o cosine.model
alta-fit --model "lambert + beckmann" --metric relative --per-channel beckmann.alpha gold.stream -o relative.model
alta-fit --model "lambert + beckmann" --metric log --fix beckmann.alpha gold.stream -o log.model
alta-fit --init cosine.model --max-iterations 3 gold.stream -o init.model
alta-fit --fitter rational-ls --np 20 --nq 20 -v gold.stream > gold-rational.model
alta-fit --fitter rational-ls --basis legendre --numerator-degree 3 --denominator-degree 2 gold.stream > gold-legendre.model
alta-eval gold-rational.model gold.stream | alta-compare gold.stream -
for m in gold-rational gold-legendre; do
  alta-export-glsl $m.model -o $m.glsl
  alta-export-glsl --explorer $m.model -o $m.brdf
  alta-export-cpp $m.model -o $m.h
  alta-export-matlab $m.model -o $m.m
done
alta-read-text $DATA/Kirby2.dat > kirby2.stream
alta-fit --fitter rational-ls --basis monomial --raw-coordinates --np 3 --nq 3 -v kirby2.stream > kirby2-ls.model
alta-fit --fitter rational-qp --basis monomial --np 4 --nq 4 --dt 0.1 -v kirby2.stream > kirby2-qp.model
alta-fit --fitter rational-parallel --basis monomial --max-terms 8 --dt 0.1 -v kirby2.stream > kirby2-parallel.model
alta-fit --fitter rational-dca --basis monomial --np 4 --nq 4 -v kirby2.stream > kirby2-dca.model
for s in clp cgal ipopt; do
  alta-fit --fitter rational-qp --solver $s --basis monomial --np 4 --nq 4 --dt 0.1 kirby2.stream > kirby2-qp-$s.model
done
for m in kirby2-ls kirby2-qp kirby2-dca; do
  alta-export-cpp $m.model -o $m.h
  alta-export-matlab $m.model -o $m.m
  alta-eval $m.model kirby2.stream | alta-write-text > $m.eval.alta
done'

# --- Every component, through every exporter and alta-eval. --------------
W=$ROOT/run/components
mkdir -p "$W"
run_in "$W" components/all '
alta-read-text $DATA/gold-metallic-paint.alta | alta-reparam --to CARTESIAN > gold.stream
lobes=$(sed -n "/^\.SH LOBES/,/^\.SH FACTORS/s/^\.SS //p" '"$TESTS"'/../man/alta-models.7 | tr -d "\\\\")
factors=$(sed -n "/^\.SH FACTORS/,/^\.SH RATIONAL/s/^\.SS //p" '"$TESTS"'/../man/alta-models.7 | tr -d "\\\\")
for c in $lobes; do
  printf "{\"model\": {\"channels\": 3, \"terms\": [{\"factors\": [{\"type\": \"lambert\"}]}, {\"factors\": [{\"type\": \"%s\"}]}]}}\n" $c > lobe-$c.json
done
for c in $factors; do
  printf "{\"model\": {\"channels\": 3, \"terms\": [{\"factors\": [{\"type\": \"beckmann\"}, {\"type\": \"%s\"}]}]}}\n" $c > factor-$c.json
done
for m in lobe-*.json factor-*.json; do
  b=${m%.json}
  alta-export-glsl $m -o $b.glsl
  alta-export-glsl --explorer $m -o $b.brdf
  alta-export-cpp $m -o $b.h
  alta-export-matlab $m -o $b.m
  alta-eval $m gold.stream | alta-write-text > $b.eval.alta
done
ls'

# --- Every pipeline case, with its scratch directory kept. ---------------
# The cases' shared helpers (cuts.py), beside them as in the checkout.
mkdir -p "$ROOT/run/tests/cases"
cp "$TESTS"/cases/*.py "$ROOT/run/tests/cases/"
for dir in "$TESTS"/cases/*/; do
  dir=${dir%/}
  name=$(basename "$dir")
  [ -f "$dir/cmd" ] || continue
  # Its "increasing" check times a terminal's progress lines.
  [ "$name" = fit-progress-on-a-terminal ] && continue
  if [ -e "$dir/needs-shared" ] && [ ! -d "$ROOT/shared" ]; then continue; fi
  # A case reaches the fixtures as ../../data, as from its own directory.
  W=$ROOT/run/tests/cases/$name
  mkdir -p "$W" "$ROOT/run/scratch/$name"
  cp -R "$dir/." "$W"
  export SCRATCH=$ROOT/run/scratch/$name
  run_in "$W" "cases/$name" "$(cat "$dir/cmd")"
  mkdir -p "$OUT/cases/$name.scratch"
  cp -R "$SCRATCH/." "$OUT/cases/$name.scratch/"
done
cp -R "$ROOT/run/readme/." "$OUT/readme/"
cp -R "$ROOT/run/components/." "$OUT/components/"

python3 "$HERE/compat.py" manifest "$OUT"
