#!/bin/bash
# alta's fits against published ones, under the published fit's own metric,
# on every bundled MERL slice (shared/data/merl-slices, 20 materials):
#   abc  Löw et al. 2012's ABC fits (reference-fits/abc_low2012_merl_fits.csv,
#        'lambert + abc', kD as lambert.kd), under their E2 metric
#        (low2012-e2): the published parameters evaluated on the slice
#        against the default `alta-fit -m 'lambert + abc' --metric low2012-e2`
#        of that slice.
# The published fits were made on full MERL files, so they are a bar to
# clear on a slice, not a target to copy. Prints a Markdown table (each
# figure as alta-compare prints it, sqrt(sum w e^2 / sum w), their ratio,
# the fit's time and whether it converged) and fails when an alta fit's
# figure is above the published one's.
#   tests/bench/published.sh [BUILD_DIR]
# ALTA_BENCH_MATERIALS: a space-separated subset.
set -euo pipefail
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
shared=${ALTA_SHARED:-$here/../../../shared}/data
[[ -d $shared ]] || shared=$here/../../../shared/data
exec python3 - "$build/bin" "$shared" "${ALTA_BENCH_MATERIALS:-}" <<'PY'
import csv, json, os, re, subprocess, sys, tempfile, time
bin, shared, only = sys.argv[1:]
work = tempfile.mkdtemp()
metric = "low2012-e2"

def run(args, **kw):
    p = subprocess.run(args, capture_output=True, **kw)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} failed: {p.stderr.decode(errors='replace')}")
    return p

def figure(model, stream):
    values = run([f"{bin}/alta-eval", model, stream]).stdout
    compared = run([f"{bin}/alta-compare", "--json", stream, "-"], input=values).stdout
    return json.loads(compared)[metric]

def abc_model(row, path):
    rgb = lambda k: [float(row[f"{k}_{c}"]) for c in "rgb"]
    terms = [
        {"factors": [{"type": "lambert", "parameters": [{"name": "kd", "values": rgb("kD")}]}]},
        {"factors": [{"type": "abc", "parameters": [
            {"name": "A", "values": rgb("A")}, {"name": "B", "values": [float(row["B"])]},
            {"name": "C", "values": [float(row["C"])]},
            {"name": "ior", "values": [float(row["ior"])]}]}]}]
    json.dump({"model": {"channels": 3, "outputKind": "rgb", "units": "perSteradian",
                         "terms": terms}}, open(path, "w"))

print(f"| material | published ABC, {metric} | alta's ABC fit, {metric} | alta / published | "
      "fit s | converged |")
print("|---|---|---|---|---|---|")
worse, ratios, seconds = 0, [], []
for row in csv.DictReader(open(f"{shared}/reference-fits/abc_low2012_merl_fits.csv")):
    name = row["name"]
    if only and name not in only.split():
        continue
    stream = f"{work}/{name}.stream"
    run([f"{bin}/alta-read-text", f"{shared}/merl-slices/{name}.alta", "-o", stream])
    published = f"{work}/{name}-published.json"
    abc_model(row, published)
    fitted = f"{work}/{name}.model"
    began = time.monotonic()
    p = run([f"{bin}/alta-fit", "-m", "lambert + abc", "--metric", metric, "-v", "--no-progress",
             "-o", fitted, stream], text=True)
    seconds.append(time.monotonic() - began)
    converged = "did not converge" not in p.stderr
    a, b = figure(published, stream), figure(fitted, stream)
    ratios.append(b / a)
    mark = "" if b <= a * (1 + 1e-9) else " **WORSE**"
    worse += b > a * (1 + 1e-9)
    print(f"| {name} | {a:.6g} | {b:.6g} | {b / a:.3f}{mark} | {seconds[-1]:.2f} | "
          f"{'yes' if converged else 'no'} |", flush=True)
ratios.sort()
seconds.sort()
print(f"\n{sum(r <= 1 + 1e-9 for r in ratios)} of {len(ratios)} alta fits no worse than the "
      f"published under {metric}; ratio median {ratios[len(ratios) // 2]:.3f}, worst "
      f"{ratios[-1]:.3f}; fit median {seconds[len(seconds) // 2]:.2f} s")
sys.exit(1 if worse else 0)
PY
