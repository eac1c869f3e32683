#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a rendered demo image:
# installs the Debian packages Shadelab needs, builds it (release preset), renders demo.png and
# builds the web site (build/web/).
set -euo pipefail
cd "$(dirname "$0")/.."

# Build tools and libraries, then the data the tests read: Mesa's llvmpipe for the reference
# renderer, the Stanford bunny (glmark2-data), and the broken mesh files of two test suites.
# clang and its runtime libraries (libFuzzer, ASan, UBSan, TSan) build the fuzz targets;
# clang-format checks the C++ formatting (the format test).
# SDL2 and Dear ImGui are the viewer's window (`shadelab view`); xvfb and xauth give its
# end-to-end test a virtual X server (xvfb-run). ISA-L (libisal-dev) is the PNG encoder's deflate;
# libjpeg-turbo (libjpeg62-turbo-dev) writes JPEG. python3-numpy checks that the .npy data
# images load in numpy. The Python package (python/) is built with pybind11 (pybind11-dev,
# python3-pybind11) against python3-dev, and tested with pytest (python3-pytest); pip
# (python3-pip, python3-setuptools) installs it into .venv (python3-venv).
packages=(
  build-essential cmake ninja-build pkg-config clang clang-format libclang-rt-14-dev
  libpng-dev libisal-dev libjpeg62-turbo-dev libtomlplusplus-dev libgtest-dev libbenchmark-dev
  libsdl2-dev libimgui-dev xvfb xauth
  libegl-dev libgl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0
  glmark2-data assimp-testmodels openscad-testing-data
  python3-numpy python3-dev python3-pybind11 pybind11-dev python3-pytest python3-venv
  python3-setuptools python3-pip
  # The teaching notebook (notebooks/): its widgets (python3-ipywidgets), and its execution by
  # the tests with nbclient in a python3-ipykernel kernel (python3-nbclient, python3-nbformat).
  python3-ipywidgets python3-ipykernel python3-nbclient python3-nbformat
  # Batch rendering (`shadelab batch`): JSON Lines jobs are read with nlohmann-json3-dev; the
  # tests run batches on a real Dask cluster (python3-distributed) and a single-node Slurm
  # (slurm-wlm, with munge for its authentication), both started by the tests themselves.
  nlohmann-json3-dev python3-distributed slurm-wlm munge
  # The web build (scripts/build_web.sh): Emscripten compiles the library to WebAssembly and runs
  # on Node.js; the browser test drives Debian's Chromium with puppeteer-core (from npm, below).
  emscripten chromium nodejs
  # A compiler cache: CI's build without the viewer reuses the objects of the release build
  # (.ci/run), and scripts/build_web.sh's WebAssembly builds use it when it is there.
  ccache
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian's package, unless the nodejs installed already brings its own npm (a Node.js
# packaged upstream, which conflicts with Debian's npm).
command -v npm >/dev/null || missing+=(npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset release >/dev/null
cmake --build --preset release

# The Python package, installed into .venv in the checkout (with Debian's NumPy, pytest and
# Jupyter visible through --system-site-packages), reusing build/release so nothing compiles twice.
[ -x .venv/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv
SHADELAB_CMAKE_BUILD_DIR=build/release .venv/bin/pip install --no-deps --no-build-isolation \
  --no-index --quiet .
.venv/bin/python -c "import shadelab"
# A Jupyter kernel that runs .venv's Python: Debian's own "python3" kernel runs /usr/bin/python3,
# which does not see .venv's shadelab; this one shadows it for Jupyter started from .venv.
.venv/bin/python -m ipykernel install --sys-prefix --name python3 \
  --display-name "Python 3 (shadelab .venv)" >/dev/null 2>&1
echo "Installed the Python package shadelab into $(pwd)/.venv (run .venv/bin/python)"

if [ "${1:-}" != "--no-demo" ]; then
  ./build/release/shadelab render -o demo.png
  echo "Rendered the demo scene to $(pwd)/demo.png"
fi

# The web build's JavaScript tools, pinned by apps/web/package-lock.json: puppeteer-core drives
# the Chromium installed above, so no install script runs and no browser is downloaded.
if [ ! -f apps/web/node_modules/.package-lock.json ] ||
   [ apps/web/package-lock.json -nt apps/web/node_modules/.package-lock.json ] ||
   [ apps/web/package.json -nt apps/web/node_modules/.package-lock.json ]; then
  (cd apps/web && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
fi
# The web site into build/web/ (its tests, web.*, read it there).
if [ -x scripts/build_web.sh ]; then
  ./scripts/build_web.sh
fi
