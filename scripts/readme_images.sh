#!/usr/bin/env bash
# Renders the pictures in the README with the built CLI (run scripts/setup.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${SHADELAB:-./build/release/shadelab}
out=docs/images
mkdir -p "$out"
light='position=3,4,5 diffuse=1,0.95,0.9 specular=1,1,1'
fill='position=-5,1,2 diffuse=0.15,0.25,0.6 specular=0.15,0.25,0.6 attenuation=1,0.02,0.01'

$bin render --size 800x600 -o "$out/demo.png"
for shading in flat gouraud phong; do
  $bin render sphere:10:20 --size 320x240 --shading "$shading" --color 0.9,0.5,0.3 \
    --light "$light" --light "$fill" --shininess 40 -o "$out/sphere_$shading.png"
done
bunny=/usr/share/glmark2/models/bunny.obj
if [ -f "$bunny" ]; then
  $bin render "$bunny" --size 640x480 --ssaa 2 --color 0.8,0.8,0.75 --light "$light" \
    --light "$fill" --ks 0.3 --shininess 24 --srgb -o "$out/bunny.png"
fi
# What real files carry (issue 20): an OpenSCAD part in an orthographic view with a headlight,
# assimp's house with its twelve materials, and the bunny beside its depth image.
cad=/usr/share/openscad/testdata/stl/adns2610_dev_circuit_inv.stl
if [ -f "$cad" ]; then
  $bin render "$cad" --projection orthographic --up-axis z --azimuth 30 --elevation 35 \
    --color 0.7,0.78,0.9 --ks 0.2 --light "space=camera position=-2,3,2" \
    --light "type=directional direction=1,0.5,-1 intensity=0.35" --size 480x320 --ssaa 2 \
    --srgb --background 1,1,1 -o "$out/cad_orthographic.png"
fi
house=/usr/share/assimp/models/OBJ/regr01.obj
if [ -f "$house" ]; then
  $bin render "$house" --eye -300,-1100,320 --target 620,380,120 --up 0,0,1 --size 320x240 \
    --ssaa 2 --srgb --ks 0.1 --cull back --background 0.15,0.17,0.2 \
    --light "type=directional direction=0.5,0.8,-1" -o "$out/materials_house.png"
fi
if [ -f "$bunny" ]; then
  work=$(mktemp -d)
  $bin render "$bunny" --size 320x240 --ssaa 2 --srgb --ks 0.3 --shininess 24 \
    --depth "$work/depth.npy" -o "$work/colour.png"
  /usr/bin/python3 tools/depth_figure.py "$work/colour.png" "$work/depth.npy" "$out/bunny_depth.png"
  rm -rf "$work"
fi
for mode in screen perspective; do
  $bin render --scene examples/receding_floor.toml --interpolation "$mode" -o "$out/floor_$mode.png"
done
# The README's Python example, run as written (from the build tree's package).
(cd "$out" && PYTHONPATH="$OLDPWD/build/release/python" /usr/bin/python3 - <<'PY'
import numpy, shadelab
renderer = shadelab.Renderer()  # keeps its buffers and meshes from one frame to the next
shadelab.save_image(numpy.hstack([renderer.render("sphere:24:48", shininess=n, size=(240, 180))
                                  for n in (4, 16, 64)]), "shininess.png")
PY
mv shininess.png python_shininess.png)
# The README's batch example: a sweep's contact sheet (issue 22).
if [ -f "$bunny" ]; then
  work=$(mktemp -d)
  $bin batch examples/batch/shininess_sheet.toml -o "$work" --quiet
  mv "$work/sheet.png" "$out/batch_shininess_sheet.png"
  rm -rf "$work"
fi
# The viewer's window (README, "Interactive viewer"), under a virtual X server: the script
# places the two lights where their markers show and takes a screenshot of the whole window.
if [ -f "$bunny" ] && command -v xvfb-run >/dev/null; then
  script=$(mktemp)
  trap 'rm -f "$script"' EXIT
  cat >"$script" <<STEPS
set light 0 position 0.9 0.9 1.3
set light 1 position -1.1 0.1 0.9
wait frames 3
screenshot window $out/viewer.png
STEPS
  xvfb-run -a -s "-screen 0 1920x1080x24" $bin view "$bunny" --size 900x680 \
    --color 0.85,0.8,0.7 --light "$light" --light "$fill" --ks 0.4 --shininess 24 \
    --script "$script"
  # Issue 23: a pixel explained in the viewer (docs/viewer.md), Gouraud so that the vertices
  # where the model was evaluated are marked.
  cat >"$script" <<STEPS
set light 0 position 0.9 0.9 1.3
set light 1 position -1.1 0.1 0.9
set shading gouraud
explain 480 330
wait frames 3
screenshot window $out/viewer_explain.png
STEPS
  xvfb-run -a -s "-screen 0 1920x1080x24" $bin view "$bunny" --size 900x680 \
    --color 0.85,0.8,0.7 --light "$light" --light "$fill" --ks 0.4 --shininess 24 \
    --script "$script"
fi
# The web page (README, "In the browser"): the browser test's screenshot of the page with a
# pixel explained, taken in headless Chromium from build/web (scripts/build_web.sh).
if [ -f build/web/index.html ]; then
  SHADELAB_CLI=$bin node --test-name-pattern=screenshot tests/web/browser.test.mjs
  cp build/web-test/page.png "$out/web_page.png"
fi
echo "wrote $out"
