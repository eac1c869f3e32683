#!/usr/bin/env bash
# Fuzzes one target (or all of them, one after another) for a chosen time:
#
#   ./fuzz/run.sh TARGET SECONDS [libFuzzer options...]
#   ./fuzz/run.sh all SECONDS [libFuzzer options...]
#   ./fuzz/run.sh list
#
# TARGET is fuzz_obj, fuzz_ply, fuzz_stl, fuzz_off, fuzz_scene or fuzz_cli; SECONDS is the time
# per target (0 only replays the corpus: every seed and regression file once). Builds the fuzz
# preset first (clang, ASan + UBSan, build/fuzz/). Each run starts from the seeds in
# fuzz/corpus/TARGET/ and keeps what it discovers in build/fuzz/corpus/TARGET/, so the checked-in
# corpus only changes by hand. Limits, as the robustness issue states them: 256 MB of memory and
# 1 second per input. A crash, leak, timeout or out-of-memory is saved under
# build/fuzz/artifacts/TARGET/ and ends the run with a non-zero exit; once fixed, copy the input
# to fuzz/corpus/TARGET/regression-NAME so that every later run replays it.
set -euo pipefail
cd "$(dirname "$0")/.."

targets=(fuzz_obj fuzz_ply fuzz_stl fuzz_off fuzz_scene fuzz_cli)

usage() {
  echo "usage: $0 TARGET|all SECONDS [libFuzzer options...]   (targets: ${targets[*]})" >&2
  exit 2
}

[ "${1:-}" = "list" ] && { printf '%s\n' "${targets[@]}"; exit 0; }
[ $# -ge 2 ] || usage
which=$1
seconds=$2
shift 2
[[ "$seconds" =~ ^[0-9]+$ ]] || usage
if [ "$which" = all ]; then
  selected=("${targets[@]}")
else
  [[ " ${targets[*]} " == *" $which "* ]] || usage
  selected=("$which")
fi

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# ASan's quarantine (256 MB by default) would count against the 256 MB limit and report
# out-of-memory where the code holds little; a small one still catches use-after-free.
export ASAN_OPTIONS="${ASAN_OPTIONS:-quarantine_size_mb=16:detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

status=0
for target in "${selected[@]}"; do
  work=build/fuzz/corpus/$target
  artifacts=build/fuzz/artifacts/$target
  mkdir -p "$work" "$artifacts"
  options=(-rss_limit_mb=256 -timeout=1 -max_len=65536 -print_final_stats=1
           "-artifact_prefix=$artifacts/")
  [ -f "fuzz/dict/$target.dict" ] && options+=("-dict=fuzz/dict/$target.dict")
  if [ "$seconds" -eq 0 ]; then
    options+=(-runs=0)
  else
    options+=("-max_total_time=$seconds")
  fi
  echo "== $target: ${seconds}s"
  if ! "build/fuzz/fuzz/$target" "${options[@]}" "$@" "$work" "fuzz/corpus/$target"; then
    echo "== $target FAILED: see the input saved in $artifacts/" >&2
    status=1
  fi
done
exit $status
