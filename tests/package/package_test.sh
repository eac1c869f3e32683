#!/usr/bin/env bash
# The installed package as a user meets it:
#   package_test.sh SOURCE_DIR BUILD_DIR SHADELAB_CLI
# (CMAKE, GENERATOR, MAKE_PROGRAM, CXX, CXX_LAUNCHER, PKG_CONFIG, SANITIZE from the environment,
# set by tests/package/CMakeLists.txt). Installs the build into a temporary prefix and checks:
# the public headers are exactly shadelab/shadelab.h's include closure; no installed text names
# the source or build tree; examples/cpp, configured with CMAKE_PREFIX_PATH set to the prefix,
# builds and writes demo.png with the pixels of `shadelab render -o`; a program built with
# `pkg-config --static` alone links and runs.
set -euo pipefail
source_dir=$(realpath "$1")
build_dir=$(realpath "$2")
cli=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# A sanitized library needs its runtime in every program it is linked into.
sanitize=()
if [ -n "${SANITIZE:-}" ]; then sanitize=("-fsanitize=$SANITIZE"); fi
flags=(-std=c++20 "${sanitize[@]}")
cxx=("$CXX")
launcher_arg=()
if [ -n "${CXX_LAUNCHER:-}" ]; then
  cxx=("$CXX_LAUNCHER" "$CXX")
  launcher_arg=("-DCMAKE_CXX_COMPILER_LAUNCHER=$CXX_LAUNCHER")
  # ccache: the temporary folder's name is not part of what is hashed, so a rerun hits.
  export CCACHE_BASEDIR=$work
fi

"$CMAKE" --install "$build_dir" --prefix "$prefix" >"$work/install.log" ||
  { cat "$work/install.log"; fail "cmake --install"; }
[ -n "$(find "$prefix" -name libshadelab.a)" ] || fail "no libshadelab.a under the prefix"
pc_file=$(find "$prefix" -name shadelab.pc)
[ -n "$pc_file" ] || fail "no shadelab.pc under the prefix"

# The public headers: what the umbrella includes, no more, no less.
include_dir=$prefix/include
installed=$(cd "$include_dir" && find . -type f | sed 's|^\./||' | sort)
closure=$(echo '#include <shadelab/shadelab.h>' |
  "$CXX" "${flags[@]}" -I"$include_dir" -x c++ - -MM -MT closure |
  tr ' \\' '\n\n' | sed -n "s|^$include_dir/||p" | sort) ||
  fail "shadelab/shadelab.h does not find its includes among the installed headers"
if [ "$installed" != "$closure" ]; then
  diff <(echo "$installed") <(echo "$closure") >&2 || true
  fail "installed headers (<) differ from shadelab/shadelab.h's include closure (>)"
fi
if grep -rlF -e "$source_dir" -e "$build_dir" "$include_dir" "$prefix"/lib*/ --include='*.h' \
  --include='*.cmake' --include='*.pc'; then
  fail "installed files above name the source or build tree"
fi

# examples/cpp against the installed package.
"$CMAKE" -S "$source_dir/examples/cpp" -B "$work/example" -G "$GENERATOR" \
  -DCMAKE_MAKE_PROGRAM="$MAKE_PROGRAM" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX" \
  "${launcher_arg[@]}" -DCMAKE_CXX_FLAGS="${sanitize[*]}" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configuring examples/cpp"; }
grep -qx "Shadelab_DIR:PATH=$prefix/.*" "$work/example/CMakeCache.txt" ||
  fail "find_package(Shadelab) found $(grep '^Shadelab_DIR' "$work/example/CMakeCache.txt")"
"$CMAKE" --build "$work/example" >"$work/build.log" 2>&1 ||
  { cat "$work/build.log"; fail "building examples/cpp"; }
mkdir "$work/run"
(cd "$work/run" && "$work/example/render_demo") || fail "render_demo exited with $?"
[ -f "$work/run/demo.png" ] || fail "render_demo wrote no demo.png in the current folder"
"$cli" render -o "$work/cli.png" || fail "shadelab render exited with $?"
# Bytes first (the encoder is deterministic), pixels when they differ.
cmp -s "$work/run/demo.png" "$work/cli.png" ||
  /usr/bin/python3 "$source_dir/bench/identity/same_pixels.py" "$work/run/demo.png" "$work/cli.png" ||
  fail "demo.png's pixels differ from those of \`shadelab render -o\`"

# A one-file program built with pkg-config only.
export PKG_CONFIG_PATH=${pc_file%/*}
[ "$("$PKG_CONFIG" --variable=pcfiledir shadelab)" = "$PKG_CONFIG_PATH" ] ||
  fail "pkg-config did not find the installed shadelab.pc"
# Compiled and linked apart, as a build system does (and ccache caches only the compile; from
# the temporary folder, so that its base_dir makes the paths in it relative).
# shellcheck disable=SC2046  # the flags are words
(cd "$work" && "${cxx[@]}" "${flags[@]}" $("$PKG_CONFIG" --cflags shadelab) -c \
  -o pkg_config_check.o "$source_dir/tests/package/pkg_config_check.cpp") ||
  fail "compiling with pkg-config's flags"
# shellcheck disable=SC2046
"$CXX" "${sanitize[@]}" "$work/pkg_config_check.o" -o "$work/pkg_config_check" \
  $("$PKG_CONFIG" --libs --static shadelab) || fail "linking with pkg-config's flags"
"$work/pkg_config_check" "$work/sphere.png" || fail "pkg_config_check exited with $?"
[ -s "$work/sphere.png" ] || fail "pkg_config_check wrote no sphere.png"
echo "package: installed, example and pkg-config program built and run"
