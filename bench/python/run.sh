#!/usr/bin/env bash
# Issue 21's speed and memory targets for the Python package, against Shadelab's own CLI and
# what Python users would reach for instead (VTK, Open3D, moderngl), in one run. Prints Markdown
# on standard output (progress on standard error):
#
#   bench/python/run.sh [REPEATS]        (default 7)
#
# Environment: SHADELAB = the CLI (default build/release/shadelab of this checkout),
# SHADELAB_PYTHONPATH = the folder holding the shadelab package (default build/release/python),
# PYTHON (default /usr/bin/python3), SHADELAB_BENCH_IMAGES = a folder that keeps every side's
# image, SHADELAB_BENCH_ARGS = more options for harness.py (--frames N, --sections LIST, ...).
# The competitors are Debian packages that only this benchmark needs; missing ones are installed
# here with apt-get (not by scripts/setup.sh: they are large). VTK and Open3D's window need an X
# server: one Xvfb is started here and stopped by its PID at the end.
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats="${1:-7}"
shadelab="$(realpath -m "${SHADELAB:-build/release/shadelab}")"
pythonpath="$(realpath -m "${SHADELAB_PYTHONPATH:-build/release/python}")"
python="${PYTHON:-/usr/bin/python3}"
bunny="${SHADELAB_BENCH_BUNNY:-/usr/share/glmark2/models/bunny.obj}"

[ -x "$shadelab" ] || {
  echo "run.sh: $shadelab not built (cmake --build --preset release)" >&2
  exit 2
}
[ -f "$bunny" ] || { echo "run.sh: $bunny missing (Debian package glmark2-data)" >&2; exit 2; }

missing=()
"$python" -c "import vtkmodules.vtkRenderingOpenGL2" 2>/dev/null || missing+=(python3-vtk9)
"$python" -c "import open3d" 2>/dev/null || missing+=(python3-open3d)
"$python" -c "import moderngl" 2>/dev/null || missing+=(python3-moderngl)
command -v Xvfb >/dev/null || missing+=(xvfb)
if [ ${#missing[@]} -gt 0 ]; then
  echo "run.sh: installing the benchmark's competitors: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" >&2
fi

tmp="$(mktemp -d)"
# shellcheck source=bench/xvfb.sh
. bench/xvfb.sh
cleanup() {
  stop_xvfb
  rm -rf "$tmp"
}
trap cleanup EXIT
start_xvfb 2560x1440x24

# shellcheck disable=SC2086  # SHADELAB_BENCH_ARGS is a list of options
"$python" bench/python/harness.py --shadelab "$shadelab" --pythonpath "$pythonpath" \
  --python "$python" --repeats "$repeats" --xvfb-pid "$xvfb_pid" \
  ${SHADELAB_BENCH_IMAGES:+--images "$SHADELAB_BENCH_IMAGES"} ${SHADELAB_BENCH_ARGS:-}
