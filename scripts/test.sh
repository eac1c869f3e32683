#!/usr/bin/env bash
# Runs the whole test suite through CTest (release build; configures and builds it first).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release "$@"
