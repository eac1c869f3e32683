#!/usr/bin/env bash
# Whole-process times (issue 3): `shadelab render` of the bunny at 1920x1080 to a PNG (read,
# render, encode, write), the bunny's OBJ and a 1M-triangle binary PLY read alone, and f3d under
# xvfb-run on the same file for comparison. Prints Markdown on standard output.
#
# usage: bench/whole_process.sh [BUILD_DIR]     (default build/release)
# Uses hyperfine when installed (Debian package hyperfine), else a bash loop of `date +%s%N`
# taking the median; f3d and xvfb-run (packages f3d, xvfb) are optional.
set -euo pipefail
cd "$(dirname "$0")/.."

build="${1:-build/release}"
shadelab="$build/shadelab"
read_bench="$build/bench/shadelab_read_bench"
bunny="/usr/share/glmark2/models/bunny.obj"
ply="${SHADELAB_BENCH_PLY:-/tmp/shadelab_bench_sphere_1m.ply}"
out_png="/tmp/shadelab_bench_bunny.png"
f3d_png="/tmp/shadelab_bench_f3d.png"
runs=10
warmup=2

for f in "$shadelab" "$read_bench"; do
  [ -x "$f" ] || { echo "whole_process.sh: $f not built (cmake --build --preset release)" >&2; exit 2; }
done
[ -f "$bunny" ] || { echo "whole_process.sh: $bunny missing (Debian package glmark2-data)" >&2; exit 2; }
if [ ! -f "$ply" ]; then
  echo "generating $ply..." >&2
  python3 bench/make_sphere_ply.py "$ply" >&2
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# time_command RUNS WARMUP CMD... -> prints "median min max" in ms.
time_command() {
  local n="$1" w="$2"
  shift 2
  if command -v hyperfine >/dev/null; then
    hyperfine --style none --shell=none --warmup "$w" --runs "$n" \
      --export-json "$tmp/h.json" "$*" >/dev/null
    python3 - "$tmp/h.json" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
print("%.1f %.1f %.1f" % (r["median"] * 1e3, r["min"] * 1e3, r["max"] * 1e3))
EOF
  else
    local i start end
    for ((i = 0; i < w; ++i)); do "$@" >/dev/null 2>&1; done
    : >"$tmp/times"
    for ((i = 0; i < n; ++i)); do
      start=$(date +%s%N)
      "$@" >/dev/null 2>&1
      end=$(date +%s%N)
      echo $(((end - start) / 1000)) >>"$tmp/times"
    done
    sort -n "$tmp/times" | awk '{ t[NR] = $1 / 1000 } END {
      m = NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2
      printf "%.1f %.1f %.1f\n", m, t[1], t[NR] }'
  fi
}

# read_command FILE -> "median min max" of shadelab_read_bench (in-process, warm page cache).
read_command() {
  "$read_bench" "$1" --repeat "$runs" --warmup 1 | python3 -c '
import json, sys
r = json.load(sys.stdin)
print("%.1f %.1f %.1f %d" % (r["median_ms"], r["min_ms"], r["max_ms"], r["triangles"]))'
}

# row NAME "median min max" TARGET_MS -> a table row; TARGET_MS empty for no target.
row() {
  local name="$1" target="$3" median min max met="-" target_text="-"
  read -r median min max _ <<<"$2"
  if [ -n "$target" ]; then
    target_text="< $target"
    met=$(awk -v m="$median" -v t="$target" 'BEGIN { print (m < t) ? "yes" : "no" }')
  fi
  echo "| $name | $median | $min-$max | $target_text | $met |"
}

# Asked only when installed: under `set -e -o pipefail` a missing hyperfine would end the script.
timer="bash loop of date +%s%N"
if command -v hyperfine >/dev/null; then
  timer="hyperfine $(hyperfine --version | awk '{print $2}') (--shell=none)"
fi

echo "## Whole process"
echo
echo "- timer: $timer; $runs runs after $warmup warm-up runs each unless said; reads are"
echo "  in-process medians of $runs loads (shadelab_read_bench) after one warm-up load"
echo "- load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| measurement | median ms | min-max ms | target ms | met |"
echo "|---|---|---|---|---|"

render_cmd=("$shadelab" render "$bunny" --size 1920x1080 -o "$out_png")
render_times=$(time_command "$runs" "$warmup" "${render_cmd[@]}")
row "\`shadelab render bunny.obj --size 1920x1080 -o out.png\` (whole process)" "$render_times" 100

bunny_read=$(read_command "$bunny")
row "bunny.obj read ($(stat -c %s "$bunny") bytes, $(awk '{print $4}' <<<"$bunny_read") triangles)" \
  "$bunny_read" 30
ply_read=$(read_command "$ply")
row "binary PLY read ($(stat -c %s "$ply") bytes, $(awk '{print $4}' <<<"$ply_read") triangles)" \
  "$ply_read" 100

f3d_note=""
f3d_times=""
if command -v f3d >/dev/null && command -v xvfb-run >/dev/null; then
  f3d_cmd=(xvfb-run -a f3d --output="$f3d_png" --resolution=1920,1080 "$bunny")
  rm -f "$f3d_png"
  if "${f3d_cmd[@]}" >"$tmp/f3d.log" 2>&1 && [ -s "$f3d_png" ]; then
    f3d_times=$(time_command 5 1 "${f3d_cmd[@]}")
    row "\`xvfb-run -a $(f3d --version 2>/dev/null | head -1) --output=out.png --resolution=1920,1080 bunny.obj\` (5 runs, 1 warm-up)" \
      "$f3d_times" ""
  else
    f3d_note="f3d could not render headless here: $(tail -1 "$tmp/f3d.log")"
  fi
else
  f3d_note="f3d or xvfb-run not installed (apt-get install f3d xvfb): f3d not measured"
fi

echo
if [ -n "$f3d_times" ]; then
  awk -v s="$(awk '{print $1}' <<<"$render_times")" -v f="$(awk '{print $1}' <<<"$f3d_times")" \
    'BEGIN { printf "f3d / Shadelab, whole process: %.1fx\n", f / s }'
  echo
fi
[ -n "$f3d_note" ] && { echo "$f3d_note"; echo; }

# Where one `shadelab render` spends its time (one run, --stats), so that PNG encoding is seen.
echo "One run with --stats: $("${render_cmd[@]}" --stats 2>&1 >/dev/null | grep '^time:')"
echo
echo "Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
