#!/bin/bash
# Makes the README's pictures (docs/images/*.png) by running the README's
# own command block, the one after the line "<!-- readme-images -->", with
# the tools of BINDIR, in a scratch directory where tests/ and docs/images/
# stand as in the checkout:
#
#   bash scripts/readme-images.sh BINDIR            write docs/images/
#   bash scripts/readme-images.sh BINDIR --check    compare with them
#
# --check exits 1, naming the pictures, when the block no longer makes the
# committed bytes (the README then shows what its command does not make).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "${1:?usage: readme-images.sh BINDIR [--check]}" && pwd)
check=${2:-}
block=$(awk '/^<!-- readme-images -->$/ { on = 1; next }
             on && /^```sh$/ { inside = 1; next }
             inside && /^```$/ { exit }
             inside { print }' "$root/README.md")
[ -n "$block" ] || { echo "readme-images.sh: no command block after <!-- readme-images --> in README.md" >&2; exit 2; }
scratch=$(mktemp -d "${TMPDIR:-/tmp}/alta-readme-images.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
ln -s "$root/tests" "$scratch/tests"
mkdir -p "$scratch/docs/images"
(cd "$scratch" && PATH="$bin:$PATH" bash -euo pipefail -c "$block")
status=0
for made in "$scratch"/docs/images/*.png; do
  name=docs/images/$(basename "$made")
  if [ "$check" = --check ]; then
    cmp -s "$made" "$root/$name" || { echo "readme-images.sh: $name differs from what the README's block makes" >&2; status=1; }
  else
    cp "$made" "$root/$name"
    echo "wrote $name"
  fi
done
exit $status
