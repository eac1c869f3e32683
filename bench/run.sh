#!/usr/bin/env bash
# Builds the release preset, runs the llvmpipe comparison (shadelab_compare) and the
# whole-process timings (whole_process.sh), and writes bench/results/<date>-<short commit>.md
# with the machine, the Mesa version, the commit and the tables; the same tables replace the
# "Latest results" of bench/README.md.
#
# usage: bench/run.sh [--build-dir DIR] [--no-build] [-- shadelab_compare options...]
#   --build-dir DIR  build (and run) in DIR, configured like the release preset, instead of the
#                    preset's build/release
#   --no-build       use the binaries already built
# e.g. bench/run.sh -- --frames 5 --scenes sphere-phong,threads
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=""
do_build=1
compare_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    --) shift; compare_args=("$@"); break ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

if [ -z "$build_dir" ]; then
  build_dir="build/release"
  if [ "$do_build" = 1 ]; then
    cmake --preset release >/dev/null
    cmake --build --preset release
  fi
elif [ "$do_build" = 1 ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSHADELAB_WERROR=ON >/dev/null
  cmake --build "$build_dir"
fi

commit="$(git rev-parse HEAD 2>/dev/null || echo unknown)"
short="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
# Uncommitted changes to what is measured (the library, the apps, the benchmark) are said.
dirty="$(git status --porcelain -- src apps bench tools CMakeLists.txt 2>/dev/null |
  { grep -v '^?? bench/results/' || true; } | wc -l)"
stamp="$(date +%Y-%m-%d)"
mkdir -p bench/results
result="bench/results/${stamp}-${short}.md"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# CPU ticks (USER_HZ) the whole machine spent busy: to tell afterwards how much of the run's CPU
# went to other processes (the machine may be shared).
busy_ticks() { awk '/^cpu / { print $2 + $3 + $4 + $7 + $8 + $9 }' /proc/stat; }
# User + system seconds of this shell's finished children, from `times` (run in this shell, not
# in a subshell, whose counts start at zero).
children_seconds() {
  awk 'NR == 2 { s = 0; for (i = 1; i <= 2; ++i) { split($i, p, "m"); s += p[1] * 60 + p[2] }
    print s }' "$1"
}
times >"$tmp/times_start"
busy_start=$(busy_ticks)
wall_start=$(date +%s%N)

echo "Running shadelab_compare (a few minutes)..." >&2
"$build_dir/bench/shadelab_compare" "${compare_args[@]}" >"$tmp/compare.md"
echo "Running whole_process.sh..." >&2
bench/whole_process.sh "$build_dir" >"$tmp/whole.md"

busy_end=$(busy_ticks)
wall_end=$(date +%s%N)
times >"$tmp/times_end"
own_seconds=$(awk -v a="$(children_seconds "$tmp/times_start")" \
  -v b="$(children_seconds "$tmp/times_end")" 'BEGIN { print b - a }')
interference=$(awk -v b="$((busy_end - busy_start))" -v o="$own_seconds" -v hz="$(getconf CLK_TCK)" \
  -v w="$((wall_end - wall_start))" -v n="$(nproc)" 'BEGIN {
  other = b / hz - o; if (other < 0) other = 0
  printf "%.1f CPU-seconds, %.0f%% of the machine during the %.0f s run", other,
    100 * other / (w / 1e9 * n), w / 1e9 }')

cpu="$(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
mesa_gl="$(grep -m1 '^- llvmpipe:' "$tmp/compare.md" | sed 's/^- llvmpipe: //; s/, LP_NUM_THREADS.*//')"
mesa_pkg="$(dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown)"
{
  echo "# Benchmark results, $stamp, commit $short"
  echo
  echo "- commit: \`$commit\`$([ "$dirty" -gt 0 ] && echo " plus $dirty uncommitted changed file(s) in src/ apps/ bench/ tools/ (working tree as measured)")"
  echo "- machine: \`$(uname -a)\`"
  echo "- CPU: $cpu, $(nproc) hardware threads"
  echo "- compiler: $(c++ --version | head -1); release preset (-O3 -ffp-contract=off)"
  echo "- Mesa: $mesa_gl (Debian libgl1-mesa-dri $mesa_pkg)"
  echo "- binaries: \`$build_dir\`, built $(date -r "$build_dir/bench/shadelab_compare" '+%Y-%m-%d %H:%M:%S %Z'); commit made $(git log -1 --format=%cd --date=format:'%Y-%m-%d %H:%M:%S' 2>/dev/null)"
  echo "- command: \`bench/run.sh${compare_args[*]:+ -- ${compare_args[*]}}\`"
  echo "- other processes' CPU time during the run: $interference (0% = a quiet machine)"
  echo
  cat "$tmp/compare.md"
  echo
  cat "$tmp/whole.md"
} >"$result"

# The latest tables also go into bench/README.md, between its results markers.
python3 - "$result" bench/README.md <<'EOF'
import re, sys
result, readme = sys.argv[1], sys.argv[2]
body = open(result).read()
body = re.sub(r"^# Benchmark results, ", "Measured ", body, count=1, flags=re.M)
body = re.sub(r"^## ", "### ", body, flags=re.M)
link = "(from [%s](%s))\n\n" % (result.split("/", 1)[1], result.split("/", 1)[1])
text = open(readme).read()
begin, end = "<!-- results:begin -->\n", "<!-- results:end -->"
if begin in text and end in text:
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    open(readme, "w").write(head + begin + link + body + "\n" + end + tail)
EOF
echo "Wrote $result" >&2
