# The WebAssembly build (Emscripten; included by the top-level CMakeLists.txt when EMSCRIPTEN is
# set): shadelab_lib from the library's layers and the image/ files that need neither libpng,
# ISA-L nor libjpeg, with the portable kernels built for SIMD128. No tests, benchmarks, viewer or
# Python: the page (apps/web/) is what links it. docs/web/port.md has the commands.
option(SHADELAB_WEB_THREADS "WebAssembly build with threads (-pthread; the page needs cross-origin isolation)" OFF)

# The vector kernels are the SSE2 sources: Emscripten's SSE2 headers turn them into SIMD128.
add_compile_options(-msimd128 -msse2)
# The library reports errors as exceptions (shadelab::Error), which the page shows; Emscripten's
# default leaves them uncaught (the program aborts). apps/web/CMakeLists.txt compiles the
# library and everything linking it with the exception handling each module can use:
# WebAssembly's own single-threaded, which costs nothing until a throw, and Emscripten's
# JavaScript-based one with -pthread, where Emscripten 3.1.6's WebAssembly exceptions are never
# caught.
if(SHADELAB_WEB_THREADS)
  add_compile_options(-pthread)
  add_link_options(-pthread)
endif()

set(SHADELAB_SOURCES "")
foreach(layer ${SHADELAB_LIBRARY_LAYERS})
  include(src/shadelab/${layer}/sources.cmake)
endforeach()
list(APPEND SHADELAB_SOURCES src/shadelab/image/image_compare.cpp)

add_library(shadelab_lib STATIC ${SHADELAB_SOURCES})
target_include_directories(shadelab_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(shadelab_lib PRIVATE ${SHADELAB_WARNINGS})
target_compile_features(shadelab_lib PUBLIC cxx_std_20)

# toml++ is header-only, but Emscripten's sysroot does not have it and all of /usr/include would
# bring the host's libc headers in: a folder holding only toml++ is added instead.
set(SHADELAB_TOMLPP_DIR "/usr/include/toml++" CACHE PATH "Folder of the toml++ headers (toml.h)")
if(NOT EXISTS "${SHADELAB_TOMLPP_DIR}/toml.h")
  message(FATAL_ERROR "${SHADELAB_TOMLPP_DIR}/toml.h not found: the web build needs the "
    "toml++ headers (Debian's libtomlplusplus-dev; scripts/setup.sh installs it), or set "
    "SHADELAB_TOMLPP_DIR")
endif()
set(SHADELAB_TOMLPP_INCLUDE "${PROJECT_BINARY_DIR}/tomlpp-include")
file(MAKE_DIRECTORY "${SHADELAB_TOMLPP_INCLUDE}")
file(CREATE_LINK "${SHADELAB_TOMLPP_DIR}" "${SHADELAB_TOMLPP_INCLUDE}/toml++" SYMBOLIC)
target_include_directories(shadelab_lib SYSTEM PUBLIC "${SHADELAB_TOMLPP_INCLUDE}")

# A render of the demo scene, the primitives and a mesh in node, printing a hash of each image's
# bytes, to compare with the native renderer's (tests/web/wasm_render_check.cpp).
add_executable(wasm_render_check tests/web/wasm_render_check.cpp)
target_link_libraries(wasm_render_check PRIVATE shadelab_lib)
target_link_options(wasm_render_check PRIVATE -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1
  -sNODERAWFS=1)
if(SHADELAB_WEB_THREADS)
  # The renderer's pool starts its threads on demand; workers made in advance start at once.
  target_link_options(wasm_render_check PRIVATE -sENVIRONMENT=node,worker -sPTHREAD_POOL_SIZE=4)
else()
  target_link_options(wasm_render_check PRIVATE -sENVIRONMENT=node)
endif()

# The browser benchmark's module (bench/web/bench_module.cpp, bench/web/page/): a frame from
# render options as RGBA, through plain exported functions.
add_executable(shadelab_bench bench/web/bench_module.cpp)
target_link_libraries(shadelab_bench PRIVATE shadelab_lib)
target_link_options(shadelab_bench PRIVATE -sMODULARIZE=1 -sEXPORT_NAME=createShadelabBench
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=134217728 -sFORCE_FILESYSTEM=1
  -sEXPORTED_FUNCTIONS=_sl_render,_sl_width,_sl_height,_sl_ms,_sl_error,_malloc,_free
  -sEXPORTED_RUNTIME_METHODS=FS,HEAPU8,stringToUTF8,lengthBytesUTF8,UTF8ToString)
if(SHADELAB_WEB_THREADS)
  target_link_options(shadelab_bench PRIVATE -sENVIRONMENT=web,worker
    -sPTHREAD_POOL_SIZE=navigator.hardwareConcurrency)
else()
  target_link_options(shadelab_bench PRIVATE -sENVIRONMENT=web,worker)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/apps/web/CMakeLists.txt)
  add_subdirectory(apps/web)
endif()
