#!/usr/bin/env bash
# Issue 22's speed and memory targets for `shadelab batch`, in one run: 200 thumbnails as one
# batch against a shell loop of `shadelab render` processes and against f3d one process per
# image; the per-job time a batch adds to load, frame and encode; two shards against one; the
# peak memory of 10,000 jobs against 200. Writes bench/results/<date>-<short commit>-batch.md
# and prints it (progress on standard error). About 2-3 minutes on two cores.
#
#   bench/batch/run.sh [REPEATS]        (default 5: rounds of the 200 thumbnails)
#
# Environment: SHADELAB = the CLI (default build/release/shadelab of this checkout, which
# scripts/setup.sh builds), SHADELAB_BENCH_ARGS = more options for harness.py (--sections LIST,
# --f3d-images N, --big N, ...), SHADELAB_BENCH_RESULT = where to write the results instead.
# f3d and Xvfb are Debian packages only this benchmark needs: missing ones are installed here
# with apt-get. f3d 1.3 needs an X server: one Xvfb is started here and stopped by its PID.
set -euo pipefail
cd "$(dirname "$0")/../.."
repeats="${1:-5}"
shadelab="$(realpath -m "${SHADELAB:-build/release/shadelab}")"
python=/usr/bin/python3

[ -x "$shadelab" ] || {
  echo "run.sh: $shadelab not built (scripts/setup.sh, or cmake --build --preset release)" >&2
  exit 2
}
"$shadelab" batch --help >/dev/null 2>&1 || {
  echo "run.sh: $shadelab has no batch command" >&2
  exit 2
}

missing=()
command -v f3d >/dev/null || missing+=(f3d)
command -v Xvfb >/dev/null || missing+=(xvfb)
command -v xvfb-run >/dev/null || missing+=(xauth)
if [ ${#missing[@]} -gt 0 ]; then
  echo "run.sh: installing the benchmark's competitor: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends \
    "${missing[@]}" >&2
fi

tmp="$(mktemp -d)"
# shellcheck source=bench/xvfb.sh
. bench/xvfb.sh
cleanup() {
  stop_xvfb
  rm -rf "$tmp"
}
trap cleanup EXIT
start_xvfb 1280x1024x24

short="$(git -C "$(dirname "$shadelab")" rev-parse --short HEAD 2>/dev/null || echo unknown)"
result="${SHADELAB_BENCH_RESULT:-bench/results/$(date -u +%Y-%m-%d)-${short}-batch.md}"
# shellcheck disable=SC2086  # SHADELAB_BENCH_ARGS is a list of options
"$python" bench/batch/harness.py --shadelab "$shadelab" --repeats "$repeats" \
  --xvfb-pid "$xvfb_pid" ${SHADELAB_BENCH_ARGS:-} >"$tmp/result.md"
mkdir -p "$(dirname "$result")"
cp "$tmp/result.md" "$result"
cat "$result"
echo "run.sh: wrote $result" >&2
