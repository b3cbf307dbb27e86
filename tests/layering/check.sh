#!/usr/bin/env bash
# Checks that libalta's module order holds (libalta/CMakeLists.txt,
# ARCHITECTURE.md): every module is compiled with an include path that
# reaches only its own headers and those of the modules it may use.
#
#   bash tests/layering/check.sh BUILDDIR CXX
#
# 1. For every pair of modules (m, n) where m may not use n, neither n's
#    public headers (alta/n/) nor its private ones (n/) are reachable from
#    m's include path.
# 2. A deliberately wrong include fails to compile: a lower module's file
#    including a higher module's header gets "No such file or directory",
#    and the same file compiles with the higher module's own include path
#    (so that the failure is the order's, not a broken snippet's).
# Prints one line per failure and "N passed, N failed"; exits 1 on failure.
set -u
if [ $# -ne 2 ]; then
  echo "usage: bash $0 BUILDDIR CXX" >&2
  exit 2
fi
layers=$1/libalta/layers
cxx=$2
list=$layers/modules.txt
[ -f "$list" ] || { echo "no $list: configure first" >&2; exit 2; }
passed=0
failed=0
fail() { echo "FAIL $*"; failed=$((failed + 1)); }

mapfile -t modules < <(cut -d: -f1 "$list")
for m in "${modules[@]}"; do
  uses=" $(grep "^$m:" "$list" | cut -d: -f2) $m "
  for n in "${modules[@]}"; do
    case "$uses" in *" $n "*) continue ;; esac
    if [ -e "$layers/$m/alta/$n" ] || [ -e "$layers/$m/$n" ]; then
      fail "$m may not use $n, but its include path reaches $n's headers"
    else
      passed=$((passed + 1))
    fi
  done
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/alta-layering.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# lower module, header of a higher one (needing no outside library).
wrong() {
  local lower=$1 header=$2 owner=$3
  printf '#include "%s"\nint main() {}\n' "$header" >"$tmp/wrong.cpp"
  if "$cxx" -std=c++20 -fsyntax-only -I "$layers/$lower" "$tmp/wrong.cpp" 2>"$tmp/err"; then
    fail "$lower includes $header and compiles"
  elif ! grep -q "No such file or directory" "$tmp/err"; then
    fail "$lower includes $header: it fails, but not for want of the header: $(head -1 "$tmp/err")"
  elif ! "$cxx" -std=c++20 -fsyntax-only -I "$layers/$owner" "$tmp/wrong.cpp" 2>"$tmp/err"; then
    fail "$header does not compile even from $owner: $(head -1 "$tmp/err")"
  else
    passed=$((passed + 1))
  fi
}
wrong param alta/stream/header.h stream
wrong param stream/sniff.h stream
wrong rational alta/fit/rational_data.h fit
wrong image alta/stream/header.h stream
wrong model alta/fit/rational_data.h fit
wrong io alta/filter/grid.h filter
wrong cli alta/filter/clip.h filter

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
