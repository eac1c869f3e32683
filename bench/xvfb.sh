# shellcheck shell=bash
# Sourced by the benchmarks that need an X server (bench/python/run.sh, bench/batch/run.sh):
# `start_xvfb WxHxD` starts one Xvfb for the whole run on a free display number, which Xvfb picks
# and writes to fd 3, exports DISPLAY, and sets xvfb_pid. It uses "$tmp" (the caller's temporary
# folder) for its display file and log; the caller's EXIT trap calls stop_xvfb.
xvfb_pid=""

# shellcheck disable=SC2154  # tmp is the caller's
start_xvfb() {
  Xvfb -displayfd 3 -screen 0 "$1" -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
  xvfb_pid=$!
  for _ in $(seq 200); do [ -s "$tmp/display" ] && break; sleep 0.05; done
  [ -s "$tmp/display" ] || { echo "run.sh: Xvfb did not start: $(cat "$tmp/xvfb.log")" >&2; exit 1; }
  DISPLAY=":$(head -1 "$tmp/display")"
  export DISPLAY
}

stop_xvfb() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
}
