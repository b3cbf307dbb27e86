# The runner the format benchmarks share (astm.sh, exr.sh, table.sh, ...):
# sourced after the script sets NAME (its name, for messages), `runs` and
# the work directory W. bench NAME TARGET_S COMMAND prints hyperfine's
# median and minimum wall time of `runs` runs (after one warm-up), the
# median cpu time and the peak RSS of /usr/bin/time, and whether the
# median meets TARGET_S ("-" for none). A missed target is reported, not
# failed; a command that fails stops the script with status 2.
# shellcheck shell=bash
die() { echo "$NAME: $*" >&2; exit 2; }
for t in hyperfine jq /usr/bin/time; do command -v "$t" >/dev/null || die "$t is missing"; done
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

bench_heading() {
  echo "load average $(cut -d' ' -f1-3 /proc/loadavg); $runs runs each"
  printf '%-52s %8s %8s %8s %8s  %s\n' benchmark "median s" "min s" "cpu s" "peak MiB" target
}

bench() {  # NAME TARGET_S COMMAND
  hyperfine --style none --runs "$runs" --warmup 1 --export-json "$W/hf.json" "$3" >/dev/null 2>"$W/hf.err" ||
    { cat "$W/hf.err" >&2; die "'$1' failed"; }
  : >"$W/time.all"
  for ((i = 0; i < runs; ++i)); do
    /usr/bin/time -f '%U %S %M' -o "$W/time.one" sh -c "$3"
    cat "$W/time.one" >>"$W/time.all"
  done
  local wall best cpu rss verdict=""
  wall=$(jq '.results[0].median' "$W/hf.json")
  best=$(jq '.results[0].min' "$W/hf.json")
  cpu=$(awk '{ print $1 + $2 }' "$W/time.all" | median)
  rss=$(awk '$3 > m { m = $3 } END { printf "%.1f", m / 1024 }' "$W/time.all")
  if [[ $2 != - ]]; then
    verdict="<= $2 s: $(awk -v a="$wall" -v b="$2" 'BEGIN { print a <= b ? "pass" : "MISS" }')"
  fi
  printf '%-52s %8.3f %8.3f %8.2f %8s  %s\n' "$1" "$wall" "$best" "$cpu" "$rss" "$verdict"
}
