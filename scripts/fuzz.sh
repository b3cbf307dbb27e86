#!/bin/bash
# Builds the fuzz preset (clang's libFuzzer with the address and
# undefined-behaviour sanitizers, build-fuzz/) and runs every target of
# tests/fuzz for SECONDS_PER_TARGET seconds each (default 60), one after the
# other:
#
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET]
#   ALTA_FUZZ_TARGETS="stream merl" bash scripts/fuzz.sh 600
#
# Each target runs on build-fuzz/corpus/<target>/, made from the committed
# seeds of tests/fuzz/corpus/<target>/ (which are never written to) and
# kept from one run to the next, so that a longer run goes on from what
# earlier ones found; remove it to start from the seeds again. Any finding
# fails the run: a crash, a sanitizer report, a leak, an input that takes
# more than 10 s, or memory over 512 MB (in all, or in one allocation). Its
# input is kept as build-fuzz/findings/<target>/<kind>-<hash>, which the
# target replays when given it as its argument, and the end of the target's
# log is printed. For each target the script prints libFuzzer's last
# status line (executions, coverage "cov", features "ft", corpus size
# "corp" in files/bytes, executions per second, memory) and ends with
# "fuzz: N passed, N failed".
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: bash scripts/fuzz.sh [SECONDS_PER_TARGET]" >&2
  exit 64
fi
read -r -a targets <<<"${ALTA_FUZZ_TARGETS:-stream alta_data merl model_frame model_json alta_function exr astm table rgl}"

bash scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# The reports of the sanitizers go to the target's log with the input that
# made them; UBSan's stack says where. A smaller quarantine than ASan's
# 256 MB leaves room under the memory limit for what the readers allocate.
export ASAN_OPTIONS="quarantine_size_mb=64:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

passed=0
failed=0
for t in "${targets[@]}"; do
  seeds=tests/fuzz/corpus/$t
  if [ ! -d "$seeds" ]; then
    echo "fuzz: no target '$t' (tests/fuzz/corpus/ has one directory per target)" >&2
    exit 64
  fi
  corpus=build-fuzz/corpus/$t
  findings=build-fuzz/findings/$t
  log=build-fuzz/logs/$t.log
  rm -rf "$findings"
  mkdir -p "$corpus" "$findings" build-fuzz/logs
  cp -n "$seeds"/* "$corpus"/
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=512 -malloc_limit_mb=512
    -print_final_stats=1 -artifact_prefix="$findings"/)
  [ -f "tests/fuzz/dict/$t.dict" ] && options+=(-dict="tests/fuzz/dict/$t.dict")
  status=0
  "build-fuzz/fuzz/fuzz_$t" "${options[@]}" "$corpus" >"$log" 2>&1 || status=$?
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1 || true)
  [ -n "$done_line" ] || done_line=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
  echo "fuzz_$t: ${done_line:-no status line}"
  if [ "$status" -ne 0 ] || compgen -G "$findings/*" >/dev/null; then
    failed=$((failed + 1))
    echo "fuzz_$t: FINDING (exit status $status); input in $findings/, log $log:" >&2
    tail -n 60 "$log" >&2
  else
    passed=$((passed + 1))
  fi
done
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
