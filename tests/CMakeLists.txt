find_package(GTest REQUIRED)
include(GoogleTest)

# Test sources mirror src/shadelab/: each folder lists its own files in sources.cmake.
set(SHADELAB_TEST_SOURCES "")
foreach(layer core mesh scene shading raster render image cli reference)
  include(${layer}/sources.cmake)
endforeach()

add_executable(shadelab_tests ${SHADELAB_TEST_SOURCES})
target_compile_options(shadelab_tests PRIVATE ${SHADELAB_WARNINGS})
# apps/ too: the CLI parser (apps/cli/render_options.cpp) is compiled into the tests.
target_include_directories(shadelab_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(shadelab_tests PRIVATE shadelab_lib GTest::gtest GTest::gtest_main)
# The Mesa reference tests (reference/) draw through EGL without a display. libglvnd's libOpenGL
# exports every GL entry point, so the reference calls them directly with no loader.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
target_link_libraries(shadelab_tests PRIVATE OpenGL::OpenGL OpenGL::EGL)
target_compile_definitions(shadelab_tests PRIVATE
  SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHADELAB_CLI_PATH="$<TARGET_FILE:shadelab>")
add_dependencies(shadelab_tests shadelab)

gtest_discover_tests(shadelab_tests DISCOVERY_TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
