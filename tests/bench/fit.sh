#!/bin/bash
# The fitting benchmark: two full-size MERL files of Lambert + Beckmann with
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
# Two files: the benchmark's own, and one with a darker diffuse term (the
# kind of file whose fit once measured 1.78 s against 1.08 s in the solver);
# their runs are interleaved, so that the machine's drift from minute to
# minute falls on both alike.
sets=("0.12,0.23,0.34 0.65,0.45,0.25 0.15" "0.05,0.03,0.01 0.6,0.5,0.3 0.15")
for k in 0 1; do
  read -r kd ks alpha <<<"${sets[$k]}"
  "$build/bench/alta-bench-make-merl" --kd "$kd" --ks "$ks" --alpha "$alpha" "$work/f$k.binary" > "$work/info$k"
done

declare -a times0 times1
peak=0
for ((r = 0; r < runs; r++)); do
  for k in 0 1; do
    /usr/bin/time -f '%e %M' -o "$work/time" \
      bash -c "'$bin/alta-read-merl' '$work/f$k.binary' | '$bin/alta-fit' --model 'lambert + beckmann' -v > '$work/m$k' 2> '$work/log$k'"
    read -r t m < "$work/time"
    eval "times$k+=(\"\$t\")"
    ((m > peak)) && peak=$m
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
status=0
for k in 0 1; do
  read -r kd ks alpha <<<"${sets[$k]}"
  eval "t=(\"\${times$k[@]}\")"
  # Pipeline peak: time(1) reports the largest process.
  echo "fit of kd $kd, ks $ks, alpha $alpha: median $(median "${t[@]}") s over $runs runs (target <= 0.8 s)"
  grep 'fitter' "$work/log$k"
  python3 - "$work/log$k" "$kd" "$ks" "$alpha" <<'PY' || status=1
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
done
echo "peak RSS $((peak / 1024)) MiB (target <= 200 MB)"
exit $status
