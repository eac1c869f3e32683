find_package(GTest REQUIRED)
include(GoogleTest)

# Test sources mirror src/shadelab/: each folder lists its own files in sources.cmake.
# A build without the viewer leaves out the test of its window (viewer/sources.cmake), and
# robustness/ checks instead that `shadelab view` says the build has none.
set(SHADELAB_TEST_SOURCES "")
set(SHADELAB_TEST_LAYERS core mesh scene shading raster render image gallery viewer cli reference
  robustness batch explain web)
foreach(layer ${SHADELAB_TEST_LAYERS})
  include(${layer}/sources.cmake)
endforeach()

add_executable(shadelab_tests ${SHADELAB_TEST_SOURCES} support/cli_path.cpp)
target_compile_options(shadelab_tests PRIVATE ${SHADELAB_WARNINGS})
# apps/ too: the CLI's help text (apps/cli/render_options.cpp) is compiled into the tests.
target_include_directories(shadelab_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/apps)
# The Mesa reference tests (reference/) draw through EGL without a display, with the OpenGL
# reference renderer of tools/gl_reference/.
target_link_libraries(shadelab_tests PRIVATE shadelab_batch shadelab_viewer shadelab_gallery
  shadelab_lib shadelab_gl_reference GTest::gtest GTest::gtest_main)
# libjpeg decodes the JPEG output (image/image_file_test.cpp).
target_link_libraries(shadelab_tests PRIVATE PkgConfig::JPEG)
# The web session's test reads the parameter table's JSON back (web/web_session_test.cpp).
target_link_libraries(shadelab_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(shadelab_tests PRIVATE
  SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# What depends on the build folder is compiled into one object each (the CLI's path here, the
# viewer test's xvfb-run below), so that the other test objects are the same in every build
# folder: CI's noviewer build then takes them from the compiler cache the release build filled.
target_compile_options(shadelab_tests PRIVATE
  -include ${CMAKE_CURRENT_SOURCE_DIR}/support/cli_path.h)
set_source_files_properties(support/cli_path.cpp PROPERTIES COMPILE_DEFINITIONS
  SHADELAB_CLI_EXECUTABLE="$<TARGET_FILE:shadelab>")
add_dependencies(shadelab_tests shadelab)

# The viewer's end-to-end test starts the real window on a virtual X server (Debian's xvfb, which
# scripts/setup.sh installs). Without xvfb-run the test fails and says so rather than passing.
if(SHADELAB_VIEWER)
  find_program(SHADELAB_XVFB_RUN xvfb-run)
  if(NOT SHADELAB_XVFB_RUN)
    message(WARNING
      "xvfb-run not found (Debian package xvfb): the viewer's end-to-end test will fail")
    set(SHADELAB_XVFB_RUN "")
  endif()
  # Only the window tests see the path, so the other test objects stay the same in every build.
  set_source_files_properties(viewer/viewer_window_test.cpp viewer/viewer_window_explain_test.cpp
    viewer/viewer_window_exercise_test.cpp PROPERTIES COMPILE_DEFINITIONS
    SHADELAB_XVFB_RUN="${SHADELAB_XVFB_RUN}")
endif()

# Each build folder's tests get their own temporary folder (GoogleTest's TempDir() reads
# TEST_TMPDIR), so two checkouts running the suite at once never share a test's files.
set(SHADELAB_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${SHADELAB_TEST_TMPDIR})
gtest_discover_tests(shadelab_tests DISCOVERY_TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "TEST_TMPDIR=${SHADELAB_TEST_TMPDIR}")

# The installed C++ package: `cmake --install` into a temporary prefix, examples/cpp built and
# run against it (label package).
add_subdirectory(package)

# Every tracked .cpp and .h formatted as .clang-format says (scripts/check_format.sh names the
# files that are not). Without clang-format the test fails and says so rather than passing.
find_program(SHADELAB_CLANG_FORMAT clang-format)
if(NOT SHADELAB_CLANG_FORMAT)
  message(WARNING "clang-format not found (Debian package clang-format): the format test will fail")
  set(SHADELAB_CLANG_FORMAT clang-format)
endif()
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format PROPERTIES ENVIRONMENT "CLANG_FORMAT=${SHADELAB_CLANG_FORMAT}")

# clang++ compiles the compiler- and instruction-set-specific sources (kernels, core wrappers) of
# the layers the fuzz build (clang too) leaves out; no objects, so CI pays seconds, not a build.
add_test(NAME clang_syntax COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_clang.sh)

# The Python package's tests (tests/python/, pytest from Debian's python3-pytest), one CTest test
# per file so that ctest -j runs them side by side. They import the package from the build tree
# and run the CLI built beside it, to compare the two front ends byte for byte.
if(SHADELAB_PYTHON)
  file(GLOB SHADELAB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${SHADELAB_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${test_name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SHADELAB_CLI=$<TARGET_FILE:shadelab>;SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# The Slurm test (tests/cluster/, label cluster): a sharded `shadelab batch` run as an array job
# on a single-node Slurm the test starts and stops itself (Debian's slurm-wlm and munge), against
# the same batch run locally. Only Debian's interpreter and python3-pytest are needed, not the
# Python package. Without Slurm or MUNGE installed the test is skipped and says so.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cluster.test_slurm_batch
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm_batch.py)
  set_tests_properties(cluster.test_slurm_batch PROPERTIES LABELS cluster TIMEOUT 120
    SKIP_REGULAR_EXPRESSION "[0-9]+ skipped" ENVIRONMENT
    "SHADELAB_CLI=$<TARGET_FILE:shadelab>;SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The web site's server and the page in a browser (web/site_tests.cmake).
  include(web/site_tests.cmake)
endif()

# The web page's state (apps/web/page/state.js, tests/web/page_state.test.mjs): URL fragment,
# render arguments and the panel's edits, under Debian's node. Needs no web build.
find_program(SHADELAB_NODE node)
if(SHADELAB_NODE)
  add_test(NAME web.page_state COMMAND ${SHADELAB_NODE} --test
    ${CMAKE_CURRENT_SOURCE_DIR}/web/page_state.test.mjs)
  set_tests_properties(web.page_state PROPERTIES LABELS web TIMEOUT 60)
endif()

# issue 23: the WebAssembly modules of the site in build/web (./scripts/build_web.sh) against
# this build's `shadelab render`, byte for byte, in node (tests/web/node_identity.test.mjs).
# Without the site, or without node, the test fails and says so rather than passing.
find_program(SHADELAB_NODE node)
if(NOT SHADELAB_NODE)
  message(WARNING "node not found (Debian package nodejs): web.node_identity will fail")
  set(SHADELAB_NODE node)
endif()
add_test(NAME web.node_identity
  COMMAND ${SHADELAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/node_identity.test.mjs)
set_tests_properties(web.node_identity PROPERTIES LABELS web TIMEOUT 120 ENVIRONMENT
  "SHADELAB_CLI=$<TARGET_FILE:shadelab>;SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};SHADELAB_WEB_DIR=${PROJECT_SOURCE_DIR}/build/web")
