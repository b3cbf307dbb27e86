#!/bin/bash
# The global stage's benchmark: on every bundled MERL slice
# (shared/data/merl-slices, 20 materials) and for four models, the default
# `alta-fit` (no --init, no --multistart) against the best cost any of
#   the default fit, --no-global (the model's own start only), and
#   --multistart N (the global stage, then N - 1 random starts with their
#   scales solved for; default N 64)
# reaches. Prints a Markdown table (the default's cost, the best, their
# relative gap, each fit's time) and fails when a default fit is more than
# 0.1% above the best.
#   tests/bench/global.sh [BUILD_DIR] [METRIC ...]     (default metric l2)
# ALTA_BENCH_STARTS sets N; ALTA_BENCH_MATERIALS a space-separated subset.
set -euo pipefail
build=${1:-build}
shift || true
metrics=("${@:-l2}")
here=$(cd "$(dirname "$0")" && pwd)
shared=${ALTA_SHARED:-$here/../../../shared}/data/merl-slices
[[ -d $shared ]] || shared=$here/../../../shared/data/merl-slices
exec python3 - "$build/bin" "$shared" "${ALTA_BENCH_STARTS:-64}" "${ALTA_BENCH_MATERIALS:-}" "${metrics[@]}" <<'PY'
import os, re, subprocess, sys, tempfile, time
bin, shared, starts, only, *metrics = sys.argv[1:]
models = [("lambert + beckmann", ["--per-channel", "beckmann.alpha"], "lambert + beckmann (alpha per channel)"),
          ("lambert + blinn", [], "lambert + blinn"),
          ("lambert + ggx", [], "lambert + ggx"),
          ("lambert + cook-torrance", [], "lambert + cook-torrance")]
materials = sorted(f[:-5] for f in os.listdir(shared) if f.endswith(".alta"))
if only:
    materials = [m for m in materials if m in only.split()]
work = tempfile.mkdtemp()

def fit(stream, model, extra, flags):
    began = time.monotonic()
    p = subprocess.run([f"{bin}/alta-fit", "-m", model, *extra, *flags, "-v", "--no-progress",
                        "-o", f"{work}/m"], stdin=open(stream, "rb"), capture_output=True, text=True)
    seconds = time.monotonic() - began
    if p.returncode != 0:
        sys.exit(f"alta-fit {model} {flags} failed: {p.stderr}")
    cost = float(re.search(r"cost \S+ -> (\S+) in", p.stderr).group(1))
    return cost, seconds

failures = 0
for metric in metrics:
    print(f"\n### metric {metric}\n")
    print("| material | model | default cost | best cost | gap | default s | --no-global s | "
          f"--multistart {starts} s |")
    print("|---|---|---|---|---|---|---|---|")
    gaps, times = [], []
    for material in materials:
        stream = f"{work}/{material}.stream"
        subprocess.run([f"{bin}/alta-read-text", f"{shared}/{material}.alta", "-o", stream], check=True)
        for model, extra, label in models:
            m = ["--metric", metric]
            default, t_default = fit(stream, model, extra, m)
            local, t_local = fit(stream, model, extra, m + ["--no-global"])
            multi, t_multi = fit(stream, model, extra, m + ["--multistart", starts])
            best = min(default, local, multi)
            gap = (default - best) / best if best > 0 else 0.0
            gaps.append(gap)
            times.append(t_default)
            mark = "" if gap <= 1e-3 else " **FAIL**"
            failures += gap > 1e-3
            print(f"| {material} | {label} | {default:.6g} | {best:.6g} | {gap:.1e}{mark} | "
                  f"{t_default:.2f} | {t_local:.2f} | {t_multi:.2f} |", flush=True)
    times.sort()
    print(f"\n{metric}: {sum(g <= 1e-3 for g in gaps)} of {len(gaps)} default fits within 0.1% of "
          f"the best; worst gap {max(gaps):.2e}; default fit median {times[len(times) // 2]:.2f} s")
sys.exit(1 if failures else 0)
PY
