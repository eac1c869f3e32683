#!/usr/bin/env bash
# clang++ (Debian's clang 14) compiles the library's compiler- and instruction-set-specific
# sources: each kernel file with its own flags, the wrappers of core/ and the front end, where
# GCC accepts what clang may not (__builtin_shuffle, deduction for aggregates, unused members).
# -fsyntax-only with the project's warnings as errors, two files at a time: it compiles no
# object and costs a fraction of a clang build, which `CXX=clang++ cmake -B build/clang
# --preset release` makes in full (docs/web/port.md). Exits 1 naming the files that fail.
set -euo pipefail
cd "$(dirname "$0")/.."
clangxx=${CLANGXX:-clang++}
if ! command -v "$clangxx" >/dev/null; then
  echo "$clangxx not found (Debian package clang): cannot check the clang build"
  exit 1
fi
# FILE and its flags (as the layers' sources.cmake give them), one a line.
list='src/shadelab/core/text_parse.cpp
src/shadelab/shading/illumination_batch_sse2.cpp
src/shadelab/shading/illumination_batch_avx2.cpp -mavx2
src/shadelab/shading/illumination_batch_avx512.cpp -mavx512f
src/shadelab/raster/tile_coverage_sse2.cpp
src/shadelab/raster/tile_coverage_avx2.cpp -mavx2
src/shadelab/raster/tile_coverage_avx512.cpp -mavx512f -mavx512bw -mavx512dq -mavx512vl
src/shadelab/raster/tile_encode_sse2.cpp
src/shadelab/raster/tile_encode_avx2.cpp -mavx2
src/shadelab/render/vertex_lanes_sse2.cpp
src/shadelab/render/vertex_lanes_avx2.cpp -mavx2
src/shadelab/render/vertex_lanes_avx512.cpp -mavx512f
src/shadelab/render/kernels.cpp
src/shadelab/render/sample_data.cpp
src/shadelab/render/tiled/front_end.cpp
src/shadelab/render/tiled/coloured_draws.cpp'
failed=$(printf '%s\n' "$list" | CLANGXX="$clangxx" xargs -P2 -L1 sh -c '
  if ! "$CLANGXX" -std=c++20 -fsyntax-only -ffp-contract=off -Wall -Wextra -Wshadow \
      -Wdouble-promotion -Werror -Isrc "$0" "$@" 2>&1; then echo "FAILED: $0"; fi')
if printf '%s\n' "$failed" | grep -q '^FAILED: '; then
  printf '%s\n' "$failed"
  exit 1
fi
echo "clang++ compiles the $(printf '%s\n' "$list" | wc -l) compiler-specific sources"
