# libFuzzer targets: one per reader (OBJ, PLY, STL, OFF), the TOML scene file, and the command
# line parser. Built with clang only (`cmake --preset fuzz`); run with fuzz/run.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHADELAB_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

# The layers the readers live in, built again with coverage and sanitizer instrumentation. The
# renderer (raster/, render/, shading/) and the image code are no input parsers and stay out, so
# that a fuzz build does not depend on them.
set(SHADELAB_SOURCES "")
foreach(layer core mesh scene)
  include(${PROJECT_SOURCE_DIR}/src/shadelab/${layer}/sources.cmake)
endforeach()
list(TRANSFORM SHADELAB_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)

# UB is an error that stops the run (the default would print and go on, and libFuzzer would
# never see it).
set(SHADELAB_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer)

# toml++ from its headers, so that its parser is instrumented too (Debian's shared library is
# not, and the fuzzer could not see its branches).
add_library(shadelab_fuzz_toml INTERFACE)
target_include_directories(shadelab_fuzz_toml SYSTEM INTERFACE ${TOMLPP_INCLUDE_DIRS})
target_compile_definitions(shadelab_fuzz_toml INTERFACE TOML_HEADER_ONLY=1)

add_library(shadelab_fuzz_lib STATIC ${SHADELAB_SOURCES}
  ${PROJECT_SOURCE_DIR}/apps/cli/render_options.cpp)
target_include_directories(shadelab_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR}/apps)
target_compile_options(shadelab_fuzz_lib PRIVATE ${SHADELAB_WARNINGS})
target_compile_options(shadelab_fuzz_lib PUBLIC ${SHADELAB_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(shadelab_fuzz_lib PUBLIC -fsanitize=fuzzer,address,undefined)
target_link_libraries(shadelab_fuzz_lib PUBLIC shadelab_fuzz_toml Threads::Threads)

set(SHADELAB_FUZZ_TARGETS fuzz_obj fuzz_ply fuzz_stl fuzz_off fuzz_scene fuzz_cli)
foreach(target ${SHADELAB_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${SHADELAB_WARNINGS})
  target_link_libraries(${target} PRIVATE shadelab_fuzz_lib)
endforeach()
add_custom_target(fuzz_targets DEPENDS ${SHADELAB_FUZZ_TARGETS})
