#!/usr/bin/env bash
# Frame times of two builds of `shadelab`, interleaved in one run, so that a shared, noisy
# machine slows both alike:
#   bench/ab.sh OLD_SHADELAB NEW_SHADELAB [ROUNDS]
# Each round runs `shadelab bench` once with each binary on every scene below (old and new in
# turn, alternating which goes first); the table gives the median over rounds of each run's median
# frame time and new/old. Issue 19 asks for frames within 2% of 915890b.
set -euo pipefail
cd "$(dirname "$0")/.."
old=$(realpath "$1")
new=$(realpath "$2")
rounds=${3:-7}
bunny=/usr/share/glmark2/models/bunny.obj
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shadelab_compare's full-screen quad (bench/llvmpipe_scenes.cpp): every pixel Phong-shaded once.
cat >"$work/quad.toml" <<'TOML'
[render]
cull = "back"
two_sided = false
[camera]
eye = [0, 0, 1]
target = [0, 0, 0]
fov = 90
near = 0.1
far = 10
[[light]]
position = [-0.8889, 0.5, 0.4]
intensity = [0.6, 0.3, 0.2]
attenuation = [1, 0.3, 0.3]
[[light]]
position = [0.8889, 0.5, 0.4]
intensity = [0.2, 0.5, 0.3]
attenuation = [1, 0.3, 0.3]
[[light]]
position = [-0.8889, -0.5, 0.4]
intensity = [0.2, 0.3, 0.6]
attenuation = [1, 0.3, 0.3]
[[light]]
position = [0.8889, -0.5, 0.4]
intensity = [0.5, 0.5, 0.5]
attenuation = [1, 0.3, 0.3]
[[object]]
mesh = "plane"
scale = [1.8667, 1.05, 1]
[object.material]
color = [0.7, 0.75, 0.8]
TOML
# Explicit cameras (about what the automatic framing gave before issue 20), so that a change of
# the framing does not change what is timed.
bunny_camera="--eye 0.69,0.97,2.77 --target 0,0,0 --near 1.35 --far 4.65"
sphere_camera="--eye 0.633,0.886,2.53 --target 0,0,0 --near 1.244 --far 4.244"
scenes=(
  "bunny-phong|$bunny --size 1920x1080 $bunny_camera --cull back --shading phong"
  "bunny-gouraud|$bunny --size 1920x1080 $bunny_camera --cull back --shading gouraud"
  "bunny-flat|$bunny --size 1920x1080 $bunny_camera --cull back --shading flat"
  "sphere-phong|sphere:500:1000 --size 1920x1080 $sphere_camera --cull back --shading phong --light position=3,4,5 --light position=-4,2,3 --light position=0,-3,4 --light position=2,0,-5"
  "sphere-gouraud|sphere:500:1000 --size 1920x1080 $sphere_camera --cull back --shading gouraud --light position=3,4,5 --light position=-4,2,3 --light position=0,-3,4 --light position=2,0,-5"
  "sphere-flat|sphere:500:1000 --size 1920x1080 $sphere_camera --cull back --shading flat --light position=3,4,5 --light position=-4,2,3 --light position=0,-3,4 --light position=2,0,-5"
  "sphere-phong-1-thread|sphere:500:1000 --size 1920x1080 $sphere_camera --cull back --shading phong --threads 1 --light position=3,4,5 --light position=-4,2,3 --light position=0,-3,4 --light position=2,0,-5"
  "quad-phong|--scene $work/quad.toml --size 1920x1080"
)

median_ms() { sed -n 's/.*"median_ms": \([0-9.]*\).*/\1/p'; }
median_of() {
  sort -g "$1" | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}
for ((round = 0; round < rounds; ++round)); do
  for entry in "${scenes[@]}"; do
    name=${entry%%|*}
    read -ra args <<<"${entry#*|}"
    order=(old new)
    ((round % 2)) && order=(new old)
    for which in "${order[@]}"; do
      bin=$old
      [ "$which" = new ] && bin=$new
      "$bin" bench "${args[@]}" --frames 30 2>&1 | median_ms >>"$work/$name.$which"
    done
  done
done

echo "| scene | old ms | new ms | new/old |"
echo "|---|---|---|---|"
for entry in "${scenes[@]}"; do
  name=${entry%%|*}
  o=$(median_of "$work/$name.old")
  n=$(median_of "$work/$name.new")
  awk -v s="$name" -v o="$o" -v n="$n" 'BEGIN { printf "| %s | %.3f | %.3f | %.3f |\n", s, o, n, n / o }'
done
echo
echo "$rounds rounds of 30 frames each, medians of medians."
