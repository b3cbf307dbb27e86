#!/usr/bin/env bash
# Checks that every C++ file of the tree is formatted as .clang-format says.
#
#   bash tests/format/check.sh [ROOT]
#
# ROOT (by default the checkout that holds this script) is searched for
# *.cpp and *.h files: those git tracks when ROOT is the top of a git
# checkout, otherwise every one under ROOT (build directories and .git left
# out). Paths listed in ROOT/.clang-format-ignore (one per line, relative to
# ROOT; '#' starts a comment) are skipped; a listed path that is not there
# fails the check, so that the list cannot outlive its files. Each file goes
# through `clang-format --dry-run -Werror` ($CLANG_FORMAT, default
# clang-format). Prints every file that drifts and "N passed, N failed";
# exits 1 if any file drifts, 2 when clang-format cannot be run.
set -u

ROOT=$(cd "${1:-$(dirname "${BASH_SOURCE[0]}")/../..}" && pwd) || exit 2
CLANG_FORMAT=${CLANG_FORMAT:-clang-format}
if ! command -v "$CLANG_FORMAT" >/dev/null 2>&1; then
  echo "format: '$CLANG_FORMAT' not found; install clang-format or set CLANG_FORMAT" >&2
  exit 2
fi
cd "$ROOT" || exit 2
export LC_ALL=C

declare -A ignored=()
failed=0
passed=0
if [ -f .clang-format-ignore ]; then
  while IFS= read -r line || [ -n "$line" ]; do
    line=${line%%#*}
    line=$(echo $line)  # trims the blanks around it
    [ -n "$line" ] || continue
    line=${line#./}
    ignored[$line]=1
    if [ ! -e "$line" ]; then
      echo "stale  $line: listed in .clang-format-ignore but not there"
      failed=$((failed + 1))
    fi
  done <.clang-format-ignore
fi

if [ "$(git rev-parse --show-toplevel 2>/dev/null)" = "$ROOT" ]; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h' | sort)
else
  mapfile -t files < <(find . \( -name .git -o -name build -o -name 'build-*' \) -prune -o \
    -type f \( -name '*.cpp' -o -name '*.h' \) -print | sed 's|^\./||' | sort)
fi

err=$(mktemp "${TMPDIR:-/tmp}/alta-format.XXXXXX")
trap 'rm -f "$err"' EXIT
skipped=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue  # tracked but deleted in the work tree
  if [ -n "${ignored[$f]:-}" ]; then
    skipped=$((skipped + 1))
    continue
  fi
  if "$CLANG_FORMAT" --dry-run -Werror --style=file "$f" >/dev/null 2>"$err"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    places=$(grep -c 'error:' "$err")
    [ "$places" -eq 1 ] && places="1 place" || places="$places places"
    echo "drift  $f ($places; clang-format -i $f fixes it)"
  fi
done

echo
[ "$skipped" -gt 0 ] && echo "($skipped skipped: .clang-format-ignore)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
