#!/usr/bin/env bash
# Builds the web page's static site into build/web/ (docs/web.md): the native release (the
# identity test and the lecture's files compare with it), the single-threaded and the threaded
# WebAssembly modules (Debian's emscripten), the page (apps/web/page/) and the files it opens
# (files/: the bunny, the gallery's scene files and meshes), then the steps in
# scripts/build_web.d/. The site needs no server of its own and nothing from the network: any
# static file server serves it; scripts/serve_web.py also sends the two headers that let the
# page load the threaded module.
#
#   ./scripts/build_web.sh            every step
#   ./scripts/build_web.sh STEP...    only these (native wasm wasm-threads site), for development
#
# Build folders: build/release (native), build/wasm, build/wasm-threads. Running it again
# rebuilds what changed and assembles the site afresh; a failed step stops it with its name and
# leaves the previous site in place.
set -Eeuo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
site=$root/build/web

# Debian's emcc runs its JavaScript tools with node, which must find Debian's node modules.
export NODE_PATH=/usr/share/nodejs
jobs=${SHADELAB_WEB_JOBS:-2}

step_name=""
trap 'echo "build_web.sh: error: step \"$step_name\" failed (see above)" >&2' ERR

say() { echo "== build_web.sh: $*"; }

need() {
  command -v "$1" >/dev/null 2>&1 || {
    echo "build_web.sh: error: $1 not found ($2; scripts/setup.sh installs it)" >&2
    exit 1
  }
}

launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

step_native() {
  if [ ! -f build/release/build.ninja ]; then
    cmake --preset release "${launcher[@]}"
  fi
  cmake --build --preset release --target shadelab -j "$jobs"
}

# One Emscripten build folder: $1 the folder, $2 ON for the threaded module.
wasm_build() {
  need emcmake "Debian package emscripten"
  local dir=$1 threads=$2
  if [ ! -f "$dir/build.ninja" ]; then
    emcmake cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DSHADELAB_WEB_THREADS="$threads" -DSHADELAB_BUILD_TESTS=OFF -DSHADELAB_BUILD_BENCH=OFF \
      -DSHADELAB_VIEWER=OFF -DSHADELAB_PYTHON=OFF "${launcher[@]}"
  fi
  cmake --build "$dir" --target shadelab_web -j "$jobs"
}

step_wasm() { wasm_build build/wasm OFF; }
step_wasm_threads() { wasm_build build/wasm-threads ON; }

# The site, assembled in build/web.new and then put in place of build/web.
step_site() {
  local page=apps/web/page
  if [ ! -f "$page/index.html" ]; then
    echo "build_web.sh: error: $page/index.html not found (the page's sources)" >&2
    return 1
  fi
  local bunny=/usr/share/glmark2/models/bunny.obj
  if [ ! -f "$bunny" ]; then
    echo "build_web.sh: error: $bunny not found (Debian package glmark2-data)" >&2
    return 1
  fi
  local new=$root/build/web.new
  rm -rf "$new"
  mkdir -p "$new/files"
  cp -R "$page/." "$new/"
  for module in build/wasm/shadelab.js build/wasm/shadelab.wasm \
    build/wasm-threads/shadelab-threads.js build/wasm-threads/shadelab-threads.wasm \
    build/wasm-threads/shadelab-threads.worker.js; do
    if [ ! -f "$module" ]; then
      echo "build_web.sh: error: $module not built (run the wasm and wasm-threads steps)" >&2
      return 1
    fi
    cp "$module" "$new/"
  done
  # The files the page opens, under the paths its state names them by (relative to files/,
  # which is the module's working directory): the gallery's scene files keep their meshes
  # beside them, as in the tree.
  cp "$bunny" "$new/files/bunny.obj"
  mkdir -p "$new/files/gallery"
  cp -R scenes/gallery/. "$new/files/gallery/"
  (cd "$new/files" && find . -type f ! -name index.json | sed 's|^\./||' | LC_ALL=C sort |
    /usr/bin/python3 -c 'import json, sys; print(json.dumps([l.strip() for l in sys.stdin], indent=1))' \
    >index.json)

  # Further steps of the site (the lecture's figures and exercises, ...): each
  # scripts/build_web.d/NN-name.sh, in name order, run with bash from the checkout, with
  #   SHADELAB_WEB_SITE   the site being assembled (build/web.new), to add files to
  #   SHADELAB_CLI        the native shadelab, to render or convert with
  # and failing the build when it fails.
  local hook
  for hook in scripts/build_web.d/*.sh; do
    [ -e "$hook" ] || continue
    step_name="site: $hook"
    say "$hook"
    SHADELAB_WEB_SITE=$new SHADELAB_CLI=$root/build/release/shadelab bash "$hook"
  done
  rm -rf "$site"
  mv "$new" "$site"
}

steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(native wasm wasm-threads site)
for step in "${steps[@]}"; do
  case $step in
    native | wasm | wasm-threads | site) ;;
    *)
      echo "build_web.sh: error: unknown step '$step' (expected native, wasm, wasm-threads, site)" >&2
      exit 2
      ;;
  esac
done
for step in "${steps[@]}"; do
  step_name=$step
  say "$step"
  start=$SECONDS
  "step_${step//-/_}"
  say "$step done in $((SECONDS - start)) s"
done

if [ -d "$site" ]; then
  cat <<EOF
The site is in $site (open index.html through a server, not as a file).
Serve it on this machine, with the headers the threaded module needs:
  python3 scripts/serve_web.py $site
or with any static file server (the page then uses the single-threaded module), e.g.
  python3 -m http.server --bind 127.0.0.1 --directory $site 8000
EOF
fi
