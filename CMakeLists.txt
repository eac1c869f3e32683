cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SHADELAB_WERROR "Treat warnings as errors" OFF)
option(SHADELAB_BUILD_TESTS "Build the test suite" ON)
option(SHADELAB_BUILD_BENCH "Build the benchmarks (bench/)" ON)
option(SHADELAB_VIEWER "Build the interactive viewer (shadelab view; needs SDL2 and Dear ImGui)" ON)
option(SHADELAB_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(SHADELAB_PYTHON "Build the Python package (python/; needs pybind11-dev and python3-dev)" OFF)
# bench/floor.sh's measuring build only: the tile kernels return at once, so a frame does all
# its work but the pixels' (coverage, depth test, shading) and its images are background only.
option(SHADELAB_FLOOR_NO_PIXEL_WORK "Measuring build: skip the tiled pipeline's pixel work" OFF)
# ccache (setup.sh installs it) makes a rebuild, and a second build folder of one checkout (the
# build without the viewer), take unchanged objects from the cache: the compile commands name
# the sources by absolute path and, but for the few files given the executable's path, never the
# build folder, so both folders' commands hash alike. A launcher given by the caller wins.
option(SHADELAB_CCACHE "Compile through ccache when it is installed" ON)
find_program(SHADELAB_CCACHE_PROGRAM ccache)
if(SHADELAB_CCACHE AND SHADELAB_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SHADELAB_CCACHE_PROGRAM})
endif()

set(SHADELAB_WARNINGS -Wall -Wextra -Wshadow -Wdouble-promotion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # g++ 12 warns falsely about std::string concatenation at -O2 (GCC bug 105329).
  list(APPEND SHADELAB_WARNINGS -Wno-restrict)
endif()
# No fused multiply-add contraction: the scalar reference and the SIMD paths must round alike.
add_compile_options(-ffp-contract=off)
if(SHADELAB_FLOOR_NO_PIXEL_WORK)
  message(WARNING "SHADELAB_FLOOR_NO_PIXEL_WORK: a measuring build that draws no triangle")
  add_compile_definitions(SHADELAB_FLOOR_NO_PIXEL_WORK)
endif()
if(SHADELAB_WERROR)
  list(APPEND SHADELAB_WARNINGS -Werror)
endif()
# The sanitizers as -fsanitize takes them: a comma-separated list, empty for none.
set(SHADELAB_SANITIZE "" CACHE STRING
  "Sanitizers to build with (-fsanitize=LIST), e.g. address,undefined or thread; empty for none")
# A build folder configured when this was an option() holds it as a BOOL, OFF.
set_property(CACHE SHADELAB_SANITIZE PROPERTY TYPE STRING)
if(NOT SHADELAB_SANITIZE)
  set_property(CACHE SHADELAB_SANITIZE PROPERTY VALUE "")
endif()
set_property(CACHE SHADELAB_SANITIZE PROPERTY STRINGS "" "address,undefined" "thread")
string(REPLACE "," ";" SHADELAB_SANITIZERS "${SHADELAB_SANITIZE}")
foreach(sanitizer ${SHADELAB_SANITIZERS})
  if(NOT sanitizer MATCHES "^(address|undefined|thread|leak)$")
    message(FATAL_ERROR "SHADELAB_SANITIZE: unknown sanitizer '${sanitizer}' in "
      "'${SHADELAB_SANITIZE}' (expected a comma-separated list of address, undefined, thread "
      "and leak)")
  endif()
endforeach()
if("thread" IN_LIST SHADELAB_SANITIZERS AND "address" IN_LIST SHADELAB_SANITIZERS)
  message(FATAL_ERROR "SHADELAB_SANITIZE: thread and address cannot be combined")
endif()
if(SHADELAB_SANITIZE)
  add_compile_options(-fsanitize=${SHADELAB_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SHADELAB_SANITIZE})
endif()

# The core library's layers, the pipeline from mesh to image (each lists its sources in
# src/shadelab/<layer>/sources.cmake); the native build adds image/ below.
# explain: every pixel explained (shadelab explain), on top of render.
set(SHADELAB_LIBRARY_LAYERS core mesh scene shading raster render explain)

# The WebAssembly build (Emscripten) is the core library alone, for the web page: cmake/web.cmake.
if(EMSCRIPTEN)
  include(cmake/web.cmake)
  return()
endif()

find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# ISA-L's igzip compresses the PNG encoder's strips (src/shadelab/image/png_io.cpp).
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
# libjpeg-turbo writes JPEG output (src/shadelab/image/image_file.cpp); the tests decode it.
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)

# Each layer lists its own sources (src/shadelab/<layer>/sources.cmake), so the tree shows the
# pipeline and a change to one layer touches one list. The core library is the pipeline from
# mesh to image; it has no window or figure code.
set(SHADELAB_SOURCES "")
foreach(layer ${SHADELAB_LIBRARY_LAYERS} image)
  include(src/shadelab/${layer}/sources.cmake)
endforeach()

add_library(shadelab_lib STATIC ${SHADELAB_SOURCES})
# The source tree only while building: an installed copy has its headers under include/
# (the Installation section at the end).
target_include_directories(shadelab_lib PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_compile_options(shadelab_lib PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_lib PUBLIC PNG::PNG Threads::Threads PkgConfig::TOMLPP)
target_link_libraries(shadelab_lib PRIVATE PkgConfig::ISAL PkgConfig::JPEG)
# The Python extension is a shared object that links the library in. Without semantic
# interposition the compiler may still inline and specialise the library's own functions across
# calls, as in the non-PIC build, so the CLI built from the same objects loses nothing. The
# library is compiled so in every build, with or without the Python module, so that its objects
# are the same (CI's noviewer build takes them from the compiler cache the release build filled).
set_target_properties(shadelab_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(shadelab_lib PRIVATE -fno-semantic-interposition)

# Applications of the library, each a library of its own on top of shadelab_lib: the lecture's
# figures (`shadelab gallery`, and the overlays `shadelab render` draws), and the viewer's state,
# script and render thread (no window code: that is apps/viewer/).
include(src/shadelab/gallery/sources.cmake)
add_library(shadelab_gallery STATIC ${SHADELAB_GALLERY_SOURCES})
target_compile_options(shadelab_gallery PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_gallery PUBLIC shadelab_lib)

# Batch rendering (`shadelab batch`, Python's shadelab.batch): jobs from JSON Lines or TOML
# sweeps rendered in one process. nlohmann_json (Debian's nlohmann-json3-dev) reads the jobs.
find_package(nlohmann_json 3 REQUIRED)
include(src/shadelab/batch/sources.cmake)
add_library(shadelab_batch STATIC ${SHADELAB_BATCH_SOURCES})
target_compile_options(shadelab_batch PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_batch PUBLIC shadelab_gallery shadelab_lib)
target_link_libraries(shadelab_batch PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(shadelab_gallery shadelab_batch PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The viewer's state, script and render thread need no window library, so they are built (and
# tested) without the viewer's window too.
include(src/shadelab/viewer/sources.cmake)
add_library(shadelab_viewer STATIC ${SHADELAB_VIEWER_SOURCES})
target_compile_options(shadelab_viewer PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_viewer PUBLIC shadelab_gallery shadelab_lib)

if(SHADELAB_VIEWER)
  # The viewer's window (apps/viewer/): SDL2 and Dear ImGui from Debian's packages (libsdl2-dev,
  # libimgui-dev; scripts/setup.sh installs them). Debian's libimgui.a holds the core only; the
  # SDL2 and SDL_Renderer backends ship as sources with the package's examples and are compiled
  # here, without our warnings (they are not our code).
  pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  set(SHADELAB_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends" CACHE PATH
    "Folder holding Dear ImGui's imgui_impl_sdl.cpp and imgui_impl_sdlrenderer.cpp")
  foreach(backend imgui_impl_sdl.cpp imgui_impl_sdlrenderer.cpp)
    if(NOT EXISTS "${SHADELAB_IMGUI_BACKENDS_DIR}/${backend}")
      message(FATAL_ERROR "${SHADELAB_IMGUI_BACKENDS_DIR}/${backend} not found: the viewer needs "
        "the Dear ImGui backend sources of Debian's libimgui-dev (run scripts/setup.sh, set "
        "SHADELAB_IMGUI_BACKENDS_DIR to the folder that holds them, or configure with "
        "-DSHADELAB_VIEWER=OFF for a build without the viewer)")
    endif()
  endforeach()
  add_library(shadelab_imgui_backends STATIC
    ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_sdl.cpp
    ${SHADELAB_IMGUI_BACKENDS_DIR}/imgui_impl_sdlrenderer.cpp)
  target_include_directories(shadelab_imgui_backends PUBLIC /usr/include/imgui/backends)
  target_link_libraries(shadelab_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::SDL2)
endif()

# The executables. A source file added under apps/ is listed in its program's add_executable.
add_executable(shadelab apps/cli/main.cpp apps/cli/render_options.cpp apps/cli/error_exit.cpp
  apps/cli/gallery_command.cpp apps/cli/mesh_command.cpp apps/cli/batch_command.cpp
  apps/cli/explain_command.cpp)
target_compile_options(shadelab PRIVATE ${SHADELAB_WARNINGS})
target_compile_definitions(shadelab PRIVATE SHADELAB_VERSION="${PROJECT_VERSION}"
  SHADELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes/gallery"
  SHADELAB_HAS_VIEWER=$<BOOL:${SHADELAB_VIEWER}>)
target_include_directories(shadelab PRIVATE apps)
target_link_libraries(shadelab PRIVATE shadelab_batch shadelab_gallery shadelab_lib)

if(SHADELAB_VIEWER)
  # `shadelab view` execs shadelab-view from the same folder: only the viewer links SDL2 and its
  # chain of shared libraries, so that the other commands do not pay for loading them.
  add_executable(shadelab-view apps/viewer/view_main.cpp apps/viewer/view_command.cpp
    apps/viewer/viewer_window.cpp apps/viewer/viewer_panel.cpp apps/viewer/script_player.cpp
    apps/cli/error_exit.cpp)
  target_compile_options(shadelab-view PRIVATE ${SHADELAB_WARNINGS})
  target_include_directories(shadelab-view PRIVATE apps)
  target_link_libraries(shadelab-view PRIVATE shadelab_viewer shadelab_imgui_backends)
  add_dependencies(shadelab shadelab-view)
endif()

# The OpenGL reference renderer, which the Mesa tests and the llvmpipe benchmark both link.
if(SHADELAB_BUILD_TESTS OR SHADELAB_BUILD_BENCH)
  add_subdirectory(tools/gl_reference)
endif()

if(SHADELAB_PYTHON)
  # Debian's interpreter, whose packages (python3-numpy, ...) the module is used with, unless
  # another is named: a pyenv or conda python3 earlier on PATH would otherwise be found first.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()

if(SHADELAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SHADELAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SHADELAB_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# ------------------------------------------------------------------------------------------------
# Installation: `cmake --install BUILD --prefix P` installs the core library as a package
# (docs/cpp-library.md): its public headers under P/include/shadelab/, libshadelab.a, the CMake
# package Shadelab (find_package(Shadelab) gives the target Shadelab::shadelab), the pkg-config
# file shadelab.pc and the command-line programs. The gallery and viewer libraries, the tests and
# the benchmarks are not installed. tests/package/ installs into a temporary prefix and builds
# examples/cpp against it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public headers: shadelab/shadelab.h and exactly its include closure, which
# tests/package/ recomputes with the compiler from the installed copy. A header that a public
# one starts to include is added here, or that test fails. Configured with
# -DCMAKE_VERIFY_INTERFACE_HEADER_SETS=ON, the target shadelab_lib_verify_interface_header_sets
# compiles each of them on its own.
set(SHADELAB_PUBLIC_HEADERS
  src/shadelab/shadelab.h
  src/shadelab/core/error.h
  src/shadelab/core/huge_page_allocator.h
  src/shadelab/core/image_format.h
  src/shadelab/core/vec_math.h
  src/shadelab/image/image.h
  src/shadelab/image/image_file.h
  src/shadelab/mesh/mesh_arrays.h
  src/shadelab/mesh/mesh_loader.h
  src/shadelab/mesh/normals.h
  src/shadelab/mesh/triangle_mesh.h
  src/shadelab/render/data_images.h
  src/shadelab/render/renderer.h
  src/shadelab/scene/camera.h
  src/shadelab/scene/demo_scene.h
  src/shadelab/scene/light.h
  src/shadelab/scene/material.h
  src/shadelab/scene/parameter_table.h
  src/shadelab/scene/scene.h
  src/shadelab/scene/scene_file.h
  src/shadelab/scene/scene_schema.h)
target_sources(shadelab_lib PUBLIC FILE_SET HEADERS BASE_DIRS src FILES ${SHADELAB_PUBLIC_HEADERS})
# The headers are C++20 (std::span, defaulted comparisons), so a user's target is compiled as
# C++20 at least.
target_compile_features(shadelab_lib PUBLIC cxx_std_20)
# Installed as libshadelab.a, and known to users by the same name inside and outside this tree.
set_target_properties(shadelab_lib PROPERTIES OUTPUT_NAME shadelab EXPORT_NAME shadelab)
add_library(Shadelab::shadelab ALIAS shadelab_lib)

install(TARGETS shadelab_lib EXPORT ShadelabTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# `shadelab view` runs shadelab-view from its own folder, so the two are installed together.
install(TARGETS shadelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SHADELAB_VIEWER)
  install(TARGETS shadelab-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

set(SHADELAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Shadelab)
install(EXPORT ShadelabTargets NAMESPACE Shadelab:: DESTINATION ${SHADELAB_CMAKE_DIR})
configure_package_config_file(cmake/ShadelabConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ShadelabConfig.cmake INSTALL_DESTINATION ${SHADELAB_CMAKE_DIR})
# 0.x: a new minor version may break the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ShadelabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ShadelabConfig.cmake
  ${PROJECT_BINARY_DIR}/ShadelabConfigVersion.cmake DESTINATION ${SHADELAB_CMAKE_DIR})

# shadelab.pc finds its prefix from its own folder (${pcfiledir}), so it stays right whatever
# --prefix the install is given.
file(RELATIVE_PATH SHADELAB_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/shadelab.pc.in ${PROJECT_BINARY_DIR}/shadelab.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/shadelab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
