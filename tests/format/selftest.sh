#!/usr/bin/env bash
# Tests tests/format/check.sh on a small tree of its own: a file as
# clang-format writes it passes, a drifted one fails and is named, a
# drifted one listed in .clang-format-ignore is skipped, a stale entry of
# that list fails, and in a git checkout only tracked files count.
#
#   bash tests/format/selftest.sh
#
# Exits 77 (ctest: skipped) when clang-format is not installed.
set -u

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
CHECK="$HERE/check.sh"
CLANG_FORMAT=${CLANG_FORMAT:-clang-format}
if ! command -v "$CLANG_FORMAT" >/dev/null 2>&1; then
  echo "format selftest: '$CLANG_FORMAT' not found: skipped"
  exit 77
fi
export CLANG_FORMAT
T=$(mktemp -d "${TMPDIR:-/tmp}/alta-format-selftest.XXXXXX")
trap 'rm -rf "$T"' EXIT
export LC_ALL=C

passed=0
failed=0
# check NAME WANT_STATUS [TEXT...]: the last run exited WANT_STATUS and its
# output holds every TEXT (or, for !TEXT, does not).
check() {
  local name=$1 want=$2 line problem=""
  shift 2
  [ "$rc" -eq "$want" ] || problem="exit status $rc, expected $want"
  for line in "$@"; do
    if [[ $line == '!'* ]]; then
      grep -qF -- "${line#!}" "$T/out" && problem="${problem:+$problem; }has '${line#!}'"
    else
      grep -qF -- "$line" "$T/out" || problem="${problem:+$problem; }lacks '$line'"
    fi
  done
  if [ -z "$problem" ]; then
    passed=$((passed + 1))
    echo "ok   $name"
  else
    failed=$((failed + 1))
    echo "FAIL $name: $problem; output:"
    sed 's/^/     | /' "$T/out"
  fi
}
run() {
  bash "$CHECK" "$1" >"$T/out" 2>&1
  rc=$?
}

tree="$T/tree"
mkdir -p "$tree/src" "$tree/build"
cp "$HERE/../../.clang-format" "$tree/"
drifted='#include <cstdio>
int  main( int argc,char**argv ){ if(argc>1) {std::puts(argv[1]);}
  return 0;}
'
printf '%s' "$drifted" >"$tree/src/drifted.cpp"
# What clang-format itself writes, whatever its version.
printf '%s' "$drifted" | "$CLANG_FORMAT" --style=file --assume-filename="$tree/src/x.cpp" \
  >"$tree/src/formatted.cpp"
cp "$tree/src/formatted.cpp" "$tree/src/formatted.h"
printf '%s' "$drifted" >"$tree/src/ignored.h"
printf '%s' "$drifted" >"$tree/build/generated.cpp"  # a build directory: not looked at
printf '%s' "$drifted" >"$tree/src/notes.txt"         # not C++: not looked at
printf '# why: a comment\n\n  src/ignored.h  # trailing comment\n' >"$tree/.clang-format-ignore"

if cmp -s "$tree/src/drifted.cpp" "$tree/src/formatted.cpp"; then
  echo "FAIL the drifted sample is formatted already; change it"
  exit 1
fi

run "$tree"
check "a drifted file fails and is named; formatted and ignored files pass" 1 \
  "drift  src/drifted.cpp (" "clang-format -i src/drifted.cpp fixes it)" "!ignored.h" \
  "!formatted" "(1 skipped: .clang-format-ignore)" "2 passed, 1 failed"
rm "$tree/src/drifted.cpp"
run "$tree"
check "formatted files pass" 0 "(1 skipped: .clang-format-ignore)" "2 passed, 0 failed"
"$CLANG_FORMAT" -i --style=file "$tree/src/ignored.h"
echo 'src/gone.h' >>"$tree/.clang-format-ignore"
run "$tree"
check "a stale entry of .clang-format-ignore fails" 1 \
  "stale  src/gone.h: listed in .clang-format-ignore but not there" "2 passed, 1 failed"

# In a git checkout, the tracked files count and no others.
sed -i '/gone.h/d' "$tree/.clang-format-ignore"
printf '%s' "$drifted" >"$tree/src/tracked-drift.cpp"
git -C "$tree" init -q &&
  git -C "$tree" add .clang-format .clang-format-ignore src/formatted.cpp src/tracked-drift.cpp
printf '%s' "$drifted" >"$tree/src/untracked.cpp"
run "$tree"
check "a git checkout: tracked files only" 1 \
  "drift  src/tracked-drift.cpp (" "!untracked" "1 passed, 1 failed"

echo
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
