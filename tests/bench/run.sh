#!/usr/bin/env bash
# The benchmarks of alta's filters on a full-size MERL file: see README.md in
# this folder for what each one measures and the figures last measured.
#
#   tests/bench/run.sh [BUILD_DIR]        (default ./build)
#
# It builds nothing: build first (cmake --build BUILD_DIR), or run
# `cmake --build BUILD_DIR --target bench`, which builds and then runs this.
#
# Environment:
#   ALTA_BENCH_RUNS  runs per benchmark (default 5; the median is quoted)
#   ALTA_BENCH_DIR   work directory (default ${TMPDIR:-/tmp}/alta-bench-$USER);
#                    the MERL file is kept there between runs, the streams and
#                    outputs (about 0.9 GB) are removed at the end
#   ALTA_BENCH_KEEP  1 keeps the streams and outputs too
#
# Wall times are hyperfine's median and minimum (one warm-up run) when
# hyperfine and jq are installed, otherwise those of /usr/bin/time's elapsed
# times; "cpu s" is the median of user + system time of all the processes
# (less sensitive than wall time to other work on a shared machine). Peak
# RSS is /usr/bin/time's %M, the largest over the runs; for a pipeline it is
# that of its largest process (the kernel reports the maximum over the
# descendants), which is what the per-filter target is about.
#
# Exit status: 0 when the correctness checks pass (missed performance targets
# are reported, not failed: these are benchmarks, not tests), 1 when a check
# fails, 2 when something needed is missing.
# The benchmarks' commands are in single quotes: they expand in the sh that
# hyperfine and time(1) start, with the variables exported below.
# shellcheck disable=SC2016
set -euo pipefail

build=${1:-./build}
runs=${ALTA_BENCH_RUNS:-5}
work=${ALTA_BENCH_DIR:-${TMPDIR:-/tmp}/alta-bench-${USER:-$(id -un)}}

die() { echo "run.sh: $*" >&2; exit 2; }

[[ $runs =~ ^[0-9]+$ && $runs -ge 1 ]] || die "ALTA_BENCH_RUNS must be a positive integer, not '$runs'"
[[ -d $build ]] || die "no build directory '$build'; build first: cmake --preset default && cmake --build build -j2"
build=$(cd "$build" && pwd)
export BIN=$build/bin
gen=$build/bench/alta-bench-make-merl
for t in alta-read-merl alta-reparam alta-write-text alta-info alta-clip alta-write-merl; do
  [[ -x $BIN/$t ]] || die "$BIN/$t is missing; build first: cmake --build '$build'"
done
[[ -x $gen ]] || die "$gen is missing; build with -DALTA_BUILD_BENCHMARKS=ON"
[[ -x /usr/bin/time ]] || die "/usr/bin/time is missing: apt-get install time"
use_hyperfine=0
if command -v hyperfine >/dev/null && command -v jq >/dev/null; then use_hyperfine=1; fi

mkdir -p "$work"
export W=$work F=$work/bench.binary S1=$work/s1.alta S2=$work/s2.alta S4=$work/s4.alta
cleanup() {
  [[ ${ALTA_BENCH_KEEP:-0} == 1 ]] ||
    rm -f "$S1" "$S2" "$S4" "$W"/s2p.alta "$W"/out.txt "$W"/out2.txt "$W"/f2.binary \
      "$W"/time.* "$W"/hf.json "$W"/stage.*
}
trap cleanup EXIT

# --- inputs (not timed) -------------------------------------------------------
# The MERL file is made again when the generator is newer than it.
if [[ ! -s $F || ! -s $W/bench.info || $gen -nt $F ]]; then
  "$gen" "$F" > "$W/bench.info"
fi
expected=$(awk '$1 == "samples:" { print $2 }' "$W/bench.info")
[[ -n $expected ]] || die "the generator did not print its sample count ($W/bench.info)"
"$BIN/alta-read-merl" "$F" > "$S1"
"$BIN/alta-reparam" --to CARTESIAN "$S1" > "$S2"
cat "$S1" "$S1" "$S1" "$S1" > "$S4"

mib() { awk -v k="$1" 'BEGIN { printf "%.1f", k / 1024 }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

rows=()
missed=0
failed=0

# bench NAME MAX_SECONDS MAX_MIB COMMAND: measures COMMAND (a sh command line
# using $BIN, $F, $S1, $S2, $S4, $W) and adds a row to the table. A limit of
# "-" means no target. Sets the globals wall, best, cpu and rss_kib.
bench() {
  local name=$1 max_s=$2 max_mib=$3 cmd=$4 i
  : > "$W/time.all"
  if ((use_hyperfine)); then
    # Its warnings about slow first runs are noise on a shared machine; its
    # errors (a failing command) are shown.
    hyperfine --style none --runs "$runs" --warmup 1 --export-json "$W/hf.json" "$cmd" \
      > /dev/null 2> "$W/time.hf" || { cat "$W/time.hf" >&2; die "'$name' failed"; }
    wall=$(jq '.results[0].median' "$W/hf.json")
    best=$(jq '.results[0].min' "$W/hf.json")
  else
    sh -c "$cmd"  # warm-up
  fi
  for ((i = 0; i < runs; ++i)); do
    /usr/bin/time -f '%e %M %U %S' -o "$W/time.one" sh -c "$cmd" || die "'$name' failed"
    tail -n 1 "$W/time.one" >> "$W/time.all"
  done
  if ! ((use_hyperfine)); then
    wall=$(awk '{ print $1 }' "$W/time.all" | median)
    best=$(awk 'NR == 1 || $1 < m { m = $1 } END { print m }' "$W/time.all")
  fi
  rss_kib=$(awk '$2 > m { m = $2 } END { print m }' "$W/time.all")
  cpu=$(awk '{ print $3 + $4 }' "$W/time.all" | median)
  local target="" ok=pass
  if [[ $max_s != - ]]; then
    target="<= $max_s s"
    awk -v a="$wall" -v b="$max_s" 'BEGIN { exit !(a <= b) }' || ok=MISS
  fi
  if [[ $max_mib != - ]]; then
    target+="${target:+, }<= $max_mib MiB"
    awk -v a="$rss_kib" -v b="$max_mib" 'BEGIN { exit !(a <= b * 1024) }' || ok=MISS
  fi
  [[ $ok == pass ]] || missed=$((missed + 1))
  rows+=("$(printf '%-34s %8.3f %6.3f %6.2f %9s   %-24s %s' "$name" "$wall" "$best" "$cpu" "$(mib "$rss_kib")" "$target" "$ok")")
  printf '  %-34s %8.3f s %7.2f s cpu %9s MiB\n' "$name" "$wall" "$cpu" "$(mib "$rss_kib")" >&2
}

# growth NAME RSS_X1 RSS_X4: a row saying whether peak RSS grew with the input.
growth() {
  local ok=pass
  # Allowed: 10% or 4 MiB over the one-dataset figure, whichever is larger.
  awk -v a="$3" -v b="$2" 'BEGIN { s = b * 0.1; if (s < 4096) s = 4096; exit !(a <= b + s) }' || ok=MISS
  [[ $ok == pass ]] || missed=$((missed + 1))
  rows+=("$(printf '%-34s %8s %6s %6s %9s   %-24s %s' "$1" "" "" "" "$(mib "$3")" "~ x1 ($(mib "$2") MiB)" "$ok")")
}

check() {  # check NAME OK(0|1) DETAIL
  local ok=pass
  if [[ $2 != 0 ]]; then ok=FAIL; failed=$((failed + 1)); fi
  rows+=("$(printf '%-38s %-48s %s' "$1" "$3" "$ok")")
}

echo "alta benchmarks: load average $(cut -d' ' -f1-3 /proc/loadavg); $runs runs each, $( ((use_hyperfine)) && echo 'hyperfine median' || echo 'time(1) median'), in $W" >&2

# --- a, b: pipelines -----------------------------------------------------------
bench "a. merl | reparam | write-text" 1.5 64 \
  '"$BIN/alta-read-merl" "$F" | "$BIN/alta-reparam" --to CARTESIAN | "$BIN/alta-write-text" > "$W/out.txt"'
pipe_wall=$wall pipe_rss=$rss_kib
# One more run with every stage timed on its own: which filter takes what,
# and the whole pipeline's memory (the sum), to set against ALTA's one process.
sh -c '/usr/bin/time -f "%e %M %U %S" -o "$W/stage.1" "$BIN/alta-read-merl" "$F" \
  | /usr/bin/time -f "%e %M %U %S" -o "$W/stage.2" "$BIN/alta-reparam" --to CARTESIAN \
  | /usr/bin/time -f "%e %M %U %S" -o "$W/stage.3" "$BIN/alta-write-text" > "$W/out.txt"'
stage_sum=0 stages=""
stage_names=(read-merl reparam write-text)
for s in 1 2 3; do
  read -r e k u y < <(tail -n 1 "$W/stage.$s")
  stage_sum=$((stage_sum + k))
  stages+="$(printf '\n  %-11s %5.2f s wall %5.2f s cpu %6s MiB' "${stage_names[s - 1]}" "$e" \
    "$(awk -v u="$u" -v y="$y" 'BEGIN { print u + y }')" "$(mib "$k")")"
done

bench "b. merl | reparam > /dev/null" 0.3 64 \
  '"$BIN/alta-read-merl" "$F" | "$BIN/alta-reparam" --to CARTESIAN > /dev/null'

# --- c: each filter alone, its input from a file -------------------------------
bench "c. read-merl F > s1" - 64 '"$BIN/alta-read-merl" "$F" > "$S1"'
bench "c. cat F | read-merl > /dev/null" - 64 'cat "$F" | "$BIN/alta-read-merl" > /dev/null'
bench "c. reparam s1 > s2" - 64 '"$BIN/alta-reparam" --to CARTESIAN "$S1" > "$S2"'
rss_reparam_file=$rss_kib
bench "c. cat s1 | reparam > s2" - 64 'cat "$S1" | "$BIN/alta-reparam" --to CARTESIAN > "$W/s2p.alta"'
rss_reparam_pipe=$rss_kib
bench "c. write-text s2 > out" - 64 '"$BIN/alta-write-text" "$S2" > "$W/out2.txt"'
bench "c. info s1" - 64 '"$BIN/alta-info" "$S1" > /dev/null'
rss_info=$rss_kib
bench "c. clip --max 1,1,1 s1" - 64 '"$BIN/alta-clip" --max 1,1,1 "$S1" > /dev/null'
rss_clip=$rss_kib
bench "c. write-merl s1 > f2" - 64 '"$BIN/alta-write-merl" "$S1" > "$W/f2.binary"'
bench "c. cat s1 | write-merl > f2" - 64 'cat "$S1" | "$BIN/alta-write-merl" > "$W/f2.binary"'

# Four datasets in one stream (4x the input): peak RSS must not grow. The
# sinks of one-dataset formats (write-text, write-merl) refuse such a stream.
bench "c. reparam s4 > /dev/null" - 64 '"$BIN/alta-reparam" --to CARTESIAN "$S4" > /dev/null'
growth "   peak RSS x4 vs x1 (file)" "$rss_reparam_file" "$rss_kib"
bench "c. cat s4 | reparam > /dev/null" - 64 'cat "$S4" | "$BIN/alta-reparam" --to CARTESIAN > /dev/null'
growth "   peak RSS x4 vs x1 (pipe)" "$rss_reparam_pipe" "$rss_kib"
bench "c. info s4" - 64 '"$BIN/alta-info" "$S4" > /dev/null'
growth "   peak RSS x4 vs x1" "$rss_info" "$rss_kib"
bench "c. clip --max 1,1,1 s4" - 64 '"$BIN/alta-clip" --max 1,1,1 "$S4" > /dev/null'
growth "   peak RSS x4 vs x1" "$rss_clip" "$rss_kib"

# --- d: correctness alongside --------------------------------------------------
rc=0; cmp -s "$F" "$W/f2.binary" || rc=1
check "d. write-merl(read-merl F) == F" $rc "cmp, $(stat -c %s "$F") bytes"
got=$("$BIN/alta-info" "$S1" | awk '$1 == "samples:" { print $2 }')
rc=0; [[ $got == "$expected" ]] || rc=1
check "d. info s1: samples" $rc "$got, generator says $expected"
got=$("$BIN/alta-info" "$S4" | awk '$1 == "samples:" { print $2 }' | sort -u | tr '\n' ' ')
n=$("$BIN/alta-info" "$S4" | grep -c '^samples:' || true)
rc=0; [[ $n == 4 && $got == "$expected " ]] || rc=1
check "d. info s4: 4 datasets" $rc "$n datasets of ${got% } samples"
lines=$(grep -vc '^#' "$W/out.txt" || true)
rc=0; [[ $lines == "$expected" ]] || rc=1
check "d. pipeline a: data lines" $rc "$lines lines of text"
# The two differ in their history (the command lines), not in their samples.
rc=0
cmp -s <("$BIN/alta-write-text" "$S2" | grep -v '^#HISTORY') \
  <("$BIN/alta-write-text" "$W/s2p.alta" | grep -v '^#HISTORY') || rc=1
check "d. reparam: file input == pipe input" $rc "their samples, as text"

# --- report --------------------------------------------------------------------
echo
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -n 1); load average now $(cut -d' ' -f1-3 /proc/loadavg); niceness $(nice); $runs runs; $( ((use_hyperfine)) && echo 'hyperfine median' || echo 'time(1) median')"
printf '%-34s %8s %6s %6s %9s   %-24s %s\n' benchmark 'median s' 'min s' 'cpu s' 'peak MiB' target result
printf '%s\n' "${rows[@]}"
echo
echo "pipeline a by stage (one run, the stages running at once):$stages"
echo "pipeline a, all stages together: $(mib "$stage_sum") MiB"
awk -v t="$pipe_wall" -v k="$pipe_rss" -v s="$stage_sum" 'BEGIN {
  printf "vs ALTA data2data (7.7 s, 243 MB): %.1fx the speed; %.1fx less memory in the largest filter, %.1fx for the whole pipeline\n",
    7.7 / t, 243e6 / (k * 1024), 243e6 / (s * 1024) }'
echo "$missed performance target(s) missed, $failed check(s) failed"
((failed == 0)) || exit 1
