#!/usr/bin/env bash
# Checks that every tracked C++ file (.cpp, .h) is formatted as .clang-format says, and names
# the files that are not. The ctest test `format` runs it, so CI (scripts/test.sh) checks it.
#
#   ./scripts/check_format.sh             # check; exit 1 naming the files to reformat
#   CLANG_FORMAT=clang-format-14 ./scripts/check_format.sh
#
# Fix a file with `clang-format -i FILE`.
set -euo pipefail
cd "$(dirname "$0")/.."

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "check_format: $clang_format not found (Debian package clang-format; scripts/setup.sh" \
    "installs it)" >&2
  exit 1
fi

# Tracked files only, so that build folders and files not yet added are left alone; without
# git (a source tarball) every .cpp and .h outside build/.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.h')
else
  mapfile -t files < <(find . -path ./build -prune -o -type f \( -name '*.cpp' -o -name '*.h' \) \
    -print | sed 's|^\./||' | sort)
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "check_format: no C++ files found" >&2
  exit 1
fi

# One clang-format for all files; each violation it reports starts with "FILE:LINE:COLUMN:".
status=0
report=$("$clang_format" --dry-run -Werror --style=file "${files[@]}" 2>&1) || status=$?
mapfile -t unformatted < <(printf '%s\n' "$report" |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ "$status" -ne 0 ] && [ ${#unformatted[@]} -eq 0 ]; then
  printf '%s\n' "$report" >&2
  echo "check_format: $clang_format failed (exit $status)" >&2
  exit 1
fi

if [ ${#unformatted[@]} -gt 0 ]; then
  echo "check_format: ${#unformatted[@]} of ${#files[@]} files are not clang-formatted:" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  echo "Run: clang-format -i ${unformatted[*]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says"
