#!/usr/bin/env bash
# How fast a scene could be drawn if its pixels cost nothing: the llvmpipe comparison
# (shadelab_compare) of the three bunny scenes (or others), run alternately with the release build and with a
# measuring build whose tile kernels return at once (SHADELAB_FLOOR_NO_PIXEL_WORK: coverage, the
# depth test and shading skipped; the vertex stage, set-up, binning, the tiles' listing, clearing,
# encoding and the image's writing all done as usual). The ratio of the measuring build is the
# most any faster rasterization kernel or lighting could reach with the rest of the pipeline as it
# is. Prints Markdown and writes it to bench/results/<date>-<short commit>-floor-<kinds>.md.
#
# usage: bench/floor.sh [--rounds N] [--scenes LIST] [--no-build]
#   --rounds N     alternating runs of each build (default 3), each 10 timed rounds per scene
#   --scenes LIST  shadelab_compare's scenes (default bunny-phong,bunny-gouraud,bunny-flat)
#   --no-build     use build/release and build/floor as they are
set -euo pipefail
cd "$(dirname "$0")/.."

rounds=3
scenes="bunny-phong,bunny-gouraud,bunny-flat"
do_build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "floor.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

if [ "$do_build" = 1 ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target shadelab_compare
  cmake -S . -B build/floor -G Ninja -DCMAKE_BUILD_TYPE=Release -DSHADELAB_WERROR=ON \
    -DSHADELAB_BUILD_TESTS=OFF -DSHADELAB_FLOOR_NO_PIXEL_WORK=ON >/dev/null 2>&1
  cmake --build build/floor --target shadelab_compare
fi
for b in build/release build/floor; do
  [ -x "$b/bench/shadelab_compare" ] || { echo "floor.sh: $b/bench/shadelab_compare not built" >&2; exit 2; }
done

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$rounds"); do
  for b in release floor; do
    echo "round $r: $b..." >&2
    "build/$b/bench/shadelab_compare" --scenes "$scenes" --no-rss 2>/dev/null \
      | grep -E '^\| [a-z]+-[a-z]+ \|' >"$tmp/$b-$r.md"
  done
done

commit="$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
# Named by the scenes' kinds: ...-floor-bunny.md, ...-floor-sphere-quad.md.
kinds="$(echo "$scenes" | tr ',' '\n' | sed 's/-.*//' | awk '!seen[$0]++' | paste -sd- -)"
out="bench/results/$(date -u +%Y-%m-%d)-$commit-floor-$kinds.md"
python3 - "$tmp" "$rounds" "$commit" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$scenes" <<'EOF' | tee "$out"
import re, statistics, sys

tmp, rounds, commit, when, scenes = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]

def rows(path):
    # scene -> (Shadelab Renderer ms, llvmpipe ms, target ratio), the medians the comparison
    # prints: Shadelab's from llvmpipe's and the ratio, which has more digits than the ms column
    table = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        gl = float(re.match(r'[0-9.]+', cells[4]).group())
        table[cells[0]] = (gl / float(cells[6]), gl, float(cells[8].rstrip('x')))
    return table

runs = {b: [rows(f'{tmp}/{b}-{r}.md') for r in range(1, rounds + 1)] for b in ('release', 'floor')}
median = statistics.median
print(f'# Frames without their pixel work, {when}, commit {commit}\n')
print(f'`bench/floor.sh --rounds {rounds} --scenes {scenes}`: {rounds} alternating runs of '
      '`shadelab_compare` with the release build and with the measuring build '
      '(SHADELAB_FLOOR_NO_PIXEL_WORK), each against llvmpipe in the same run; medians over the '
      'runs of the medians each prints (llvmpipe\'s over the runs of both builds).\n')
print('| scene | target | llvmpipe ms | budget at the target ms | Shadelab ms | ratio '
      '| Shadelab without pixel work ms | ratio without pixel work | pixel work ms '
      '| left for pixel work at the target ms | pixel work needed faster by |')
print('|---|---|---|---|---|---|---|---|---|---|---|')
for scene in runs['release'][0]:
    target = runs['release'][0][scene][2]
    # llvmpipe's frame does not depend on the build: its median over every run
    gl = median([t[scene][1] for b in runs for t in runs[b]])
    ms = median([t[scene][0] for t in runs['release']])
    ratio = median([t[scene][1] / t[scene][0] for t in runs['release']])
    floor = median([t[scene][0] for t in runs['floor']])
    ceiling = median([t[scene][1] / t[scene][0] for t in runs['floor']])
    budget = gl / target
    left = budget - floor
    needed = 'met' if ms <= budget else (f'{(ms - floor) / left:.1f}x' if left > 0 else 'unreachable')
    print(f'| {scene} | {target:g}x | {gl:.1f} | {budget:.2f} | {ms:.2f} | {ratio:.2f} | '
          f'{floor:.2f} | {ceiling:.2f} | {ms - floor:.2f} | {left:.2f} | {needed} |')
print('\npixel work: the frame less the frame without it (coverage, depth test and shading of the '
      'pixels). With the rest of the frame as it is, the target needs the pixel work to fit in '
      'what the budget leaves; where nothing is left, no kernel or lighting however fast reaches '
      'it. (The frame without pixel work is an upper bound on the rest: record fetches that the '
      'pixel work hides in a real frame wait in the open there.)')
EOF
echo "wrote $out" >&2
