#!/usr/bin/env bash
# build_web.sh's step for the lecture (docs/web/lecture.md), run from the checkout with
# SHADELAB_WEB_SITE (the site being assembled) and SHADELAB_CLI (the native shadelab):
#   figures.json         the gallery's figures as data, read by the same C++ sweep and sheet
#                        readers as the PNG gallery (`shadelab gallery --list-json`)
#   gallery/             the PNG gallery, index.html and NAME.png (figures 9-12 have panels,
#                        plots and zooms, that only the PNGs show)
#   files/exercises/     the exercises (scenes/exercises/*.exercise.toml) and index.json, the
#                        list of their file names in order
# and points the site's copy of figure 5's scene at the site's bunny (files/bunny.obj).
set -Eeuo pipefail
site=${SHADELAB_WEB_SITE:?set by build_web.sh}
cli=${SHADELAB_CLI:?set by build_web.sh}

"$cli" gallery --scenes scenes/gallery --list-json --path-prefix gallery/ >"$site/figures.json"
"$cli" gallery --scenes scenes/gallery -o "$site/gallery" --scene-links ../files/gallery/ 2>/dev/null

mkdir -p "$site/files/exercises"
cp scenes/exercises/*.exercise.toml "$site/files/exercises/"
(cd "$site/files/exercises" && ls -1 -- *.exercise.toml | LC_ALL=C sort |
  /usr/bin/python3 -c 'import json, sys; print(json.dumps([l.strip() for l in sys.stdin], indent=1))' \
  >index.json)

# The tree's scene names Debian's bunny by its absolute path; the site has its own copy.
scene=$site/files/gallery/05_terms.toml
if [ -f "$scene" ]; then
  /usr/bin/python3 - "$scene" <<'PY'
import sys
path = sys.argv[1]
text = open(path, encoding="utf-8").read()
old = 'mesh = "/usr/share/glmark2/models/bunny.obj"'
if old not in text:
    sys.exit(f"{path}: no {old} to point at the site's bunny")
open(path, "w", encoding="utf-8").write(text.replace(old, 'mesh = "../bunny.obj"'))
PY
fi
