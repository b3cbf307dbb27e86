#!/usr/bin/env bash
# Checks that users get what they got when tests/compat/manifest.sha256 was
# recorded: runs record.sh and compares every output's hash with the
# manifest's. A difference names the outputs that changed; when a change is
# meant, record the manifest anew and say why in the commit:
#
#   bash tests/compat/check.sh BINDIR            compare
#   bash tests/compat/check.sh BINDIR --record   write manifest.sha256
#
# Prints "N passed, N failed" (outputs that match, outputs that differ or
# are missing or new); exits 1 on any difference.
set -u -o pipefail
if [ $# -lt 1 ] || [ ! -d "$1" ]; then
  echo "usage: bash $0 BINDIR [--record]" >&2
  exit 2
fi
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=${ALTA_COMPAT_ROOT:-/tmp/alta-compat}
mkdir -p "$ROOT"
# One run at a time uses the fixed root.
exec 9>"$ROOT/lock"
flock 9
got=$ROOT/manifest
bash "$HERE/record.sh" "$1" "$ROOT/out" >"$got" || exit 1
if [ "${2:-}" = --record ]; then
  cp "$got" "$HERE/manifest.sha256"
  echo "recorded $(wc -l <"$got") outputs in $HERE/manifest.sha256"
  exit 0
fi
python3 - "$HERE/manifest.sha256" "$got" <<'PY'
import sys
def load(p):
    with open(p) as f:
        return dict(reversed(l.rstrip("\n").split("  ", 1)) for l in f if l.strip())
want, got = load(sys.argv[1]), load(sys.argv[2])
bad = 0
for path in sorted(set(want) | set(got)):
    if path not in got:
        print("missing  " + path)
    elif path not in want:
        print("new      " + path)
    elif want[path] != got[path]:
        print("changed  " + path)
    else:
        continue
    bad += 1
print("%d passed, %d failed" % (len(set(want) & set(got)) - sum(
    1 for p in set(want) & set(got) if want[p] != got[p]), bad))
sys.exit(1 if bad else 0)
PY
