#!/usr/bin/env bash
# The web benchmark, all of it (docs/web/port.md):
#   bench/web/run.sh [NATIVE_SHADELAB]
# 1. builds the WebAssembly library, single-threaded and threaded (cmake presets web and
#    web-threads: build/web-st, build/web-mt), with wasm_render_check and the benchmark module;
# 2. in node: every case of bench/identity/cases.txt must give the native bytes, then the frame
#    time of each benchmark scene, native SHADELAB_ISA=sse2 against WebAssembly, alternating;
# 3. in headless Chromium (puppeteer-core: PUPPETEER_DIR, else apps/web/node_modules): the
#    first image's time from opening the page, frames per second while --kd changes every
#    frame, plain and cross-origin isolated, single-threaded and threaded.
# Prints Markdown for bench/results/; the JSON lines of the browser runs go to stderr as well.
set -euo pipefail
cd "$(dirname "$0")/../.."
native=$(realpath "${1:-build/release/shadelab}")
export NODE_PATH=/usr/share/nodejs
for preset in web web-threads; do
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j2 >/dev/null
done

site=$(mktemp -d)
trap 'rm -rf "$site"' EXIT
cp bench/web/page/* "$site/"
mkdir -p "$site/st" "$site/mt" "$site/files"
cp build/web-st/shadelab_bench.{js,wasm} "$site/st/"
cp build/web-mt/shadelab_bench.{js,wasm,worker.js} "$site/mt/"
cp /usr/share/glmark2/models/bunny.obj "$site/files/"

echo "## Commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src apps bench cmake || echo ' (with local changes)')"
echo
echo "$(nproc) CPUs; $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "Emscripten $(em++ --version | head -1 | sed 's/.*) //'), $(node --version) node, $(/usr/lib/chromium/chromium --version 2>/dev/null)"
echo
echo "### Identity in node (bench/identity/cases.txt)"
echo
# (Reported, not fatal: libm can put a pixel one level off, docs/web/port.md.)
bench/web/node_bench.py identity --native "$native" || true
echo
echo "### Frame time in node: WebAssembly against native SHADELAB_ISA=sse2"
echo
bench/web/node_bench.py speed --native "$native" --wasm-threads build/web-mt/wasm_render_check.js
echo
echo "### Chromium headless: bunny 800x600 Phong, one light, --kd changing every frame"
echo
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
node bench/web/browser_bench.mjs "$site" --runs 3 --seconds 4 | tee /dev/stderr | bench/web/browser_table.py
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
