#!/bin/bash
# The fitting benchmark: a full-size MERL file of Lambert + Beckmann with
# known parameters (none equal to the fit's starting values), fitted by
# `alta-read-merl F | alta-fit --model 'lambert + beckmann'`. Reports the
# median wall time and the peak RSS over ALTA_BENCH_RUNS runs (default 5),
# and checks that every parameter is recovered within 1e-4 relative.
#   tests/bench/fit.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
bin=$build/bin
runs=${ALTA_BENCH_RUNS:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
kd=0.12,0.23,0.34 ks=0.65,0.45,0.25 alpha=0.15
"$build/bench/alta-bench-make-merl" --kd $kd --ks $ks --alpha $alpha "$work/f.binary" > "$work/info"

times=() peak=0
for ((r = 0; r < runs; r++)); do
  /usr/bin/time -f '%e %M' -o "$work/time" \
    bash -c "'$bin/alta-read-merl' '$work/f.binary' | '$bin/alta-fit' --model 'lambert + beckmann' -v > '$work/m' 2> '$work/log'"
  read -r t m < "$work/time"
  times+=("$t")
  ((m > peak)) && peak=$m
done
median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
# Pipeline peak: time(1) reports the largest process.
echo "fit: median $median s over $runs runs, peak RSS $((peak / 1024)) MiB (target <= 1.8 s, <= 200 MB)"
grep 'fitter' "$work/log"

python3 - "$work/log" "$kd" "$ks" "$alpha" <<'PY'
import re, sys
log, kd, ks, alpha = sys.argv[1:]
want = {f"lambert.kd[{i}]": float(v) for i, v in enumerate(kd.split(","))}
want.update({f"beckmann.ks[{i}]": float(v) for i, v in enumerate(ks.split(","))})
want["beckmann.alpha"] = float(alpha)
got = dict(re.findall(r"^alta-fit:\s+(\S+) = (\S+)$", open(log).read(), re.M))
worst = 0.0
for k, v in want.items():
    err = abs(float(got[k]) - v) / v
    worst = max(worst, err)
    print(f"  {k:16} {float(got[k]):.15g}  (true {v}, relative error {err:.2e})")
print("recovery:", "pass" if worst <= 1e-4 else "FAIL", f"(worst {worst:.2e}, target 1e-4)")
sys.exit(0 if worst <= 1e-4 else 1)
PY
