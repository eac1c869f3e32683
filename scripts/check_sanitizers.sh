#!/usr/bin/env bash
# The checks CI runs besides the normal build: the test suite under the sanitizers and a short
# run of every fuzz target. Each step configures and builds its own preset first.
#
#   ./scripts/check_sanitizers.sh                 # all three steps
#   ./scripts/check_sanitizers.sh asan tsan fuzz  # or any of them
#   FUZZ_SECONDS=600 ./scripts/check_sanitizers.sh fuzz
#
#   asan  the whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer
#         (preset asan, g++, build/asan/); any report fails the test that caused it
#   tsan  the tests that run threads, with ThreadSanitizer (preset tsan, build/tsan/)
#   fuzz  each libFuzzer target for FUZZ_SECONDS (default 15) from its corpus (fuzz/run.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(asan tsan fuzz)
jobs=2

timed() {
  local name=$1
  shift
  local start=$SECONDS
  echo "== $name"
  "$@"
  echo "== $name: $((SECONDS - start)) s"
}

# Sanitizer reports must fail the run: UBSan only prints by default, and every report should
# come with a stack.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"

# The Mesa reference tests are left out of the TSan run: llvmpipe (swrast_dri.so) is not
# instrumented, so TSan cannot see how its own worker threads synchronise and reports races
# inside Mesa (a memcpy in swrast_dri.so under renderWithOpenGL), now and then. Our code on that
# path is the renderer, which the other tests cover under TSan. Under ASan they run, apart.
not_mesa='MesaReference'
# The viewer's window tests (ViewerWindow*: one of them is named "...AClick...") draw through
# SDL on the same uninstrumented llvmpipe, so TSan reports Mesa's own threads there as well.
window='ViewerWindow'
# The web site's tests (label web) check JavaScript and WebAssembly in Node and Chromium against
# the CLI, none of which the sanitizers instrument; the release suite runs them.
not_web='^web$'

build() {
  cmake --preset "$1" -DSHADELAB_BUILD_BENCH=OFF >/dev/null
  cmake --build --preset "$1" -j "$jobs"
}

for step in "${steps[@]}"; do
  case $step in
    asan)
      timed "asan: build" build asan
      timed "asan: whole test suite but the Mesa reference and the web site" \
        ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900 \
        -E "$not_mesa" -LE "$not_web"
      # LeakSanitizer's tracer now and then crashes stopping llvmpipe's threads, which are
      # still running at exit ("Tracer caught signal 11"): the Mesa tests run without it.
      ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" timed "asan: the Mesa reference tests" \
        ctest --test-dir build/asan -j "$jobs" --output-on-failure --timeout 900 \
        -R "$not_mesa"
      ;;
    tsan)
      timed "tsan: build" build tsan
      # The threaded code: the renderer (parallelFor, bands and tiles on every thread
      # count), the viewer's render thread, the thread-count determinism tests, the batch
      # runner's workers and mesh cache (and the contact sheets they feed), and the command
      # line end to end (its child processes are built with TSan too). The rest of the suite
      # runs on one thread, and under ASan above.
      timed "tsan: threaded tests" \
        ctest --test-dir build/tsan -j "$jobs" --output-on-failure --timeout 900 \
        -R 'Renderer|RenderWorker|Thread|Parallel|Tiled|Golden|Cli|ExitCodes|NastyGeometry|Batch|MeshCache|ContactSheet' \
        -E "$not_mesa|$window"
      ;;
    fuzz)
      timed "fuzz: every target for ${FUZZ_SECONDS:-15} s" \
        ./fuzz/run.sh all "${FUZZ_SECONDS:-15}"
      ;;
    *)
      echo "usage: $0 [asan|tsan|fuzz]..." >&2
      exit 2
      ;;
  esac
done
