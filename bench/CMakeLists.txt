# Benchmarks (see bench/README.md). Built by default, never part of the test suite: speed is
# decided by running these, not by timed tests.

# Shadelab against Mesa's llvmpipe on the scenes of issue 3 (llvmpipe_scenes.cpp), with image
# agreement.
add_executable(shadelab_compare compare_llvmpipe.cpp llvmpipe_scenes.cpp)
target_compile_options(shadelab_compare PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_compare PRIVATE shadelab_lib shadelab_gl_reference)

# Reads one mesh file K times in-process and prints the median: a reader's time alone.
add_executable(shadelab_read_bench read_mesh.cpp)
target_compile_options(shadelab_read_bench PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_read_bench PRIVATE shadelab_lib)

# The inner kernels per instruction set (Google Benchmark, Debian's libbenchmark-dev).
find_package(benchmark REQUIRED)
add_executable(shadelab_kernels kernels.cpp)
target_compile_options(shadelab_kernels PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_kernels PRIVATE shadelab_lib benchmark::benchmark)

# The mesh work the unit tests once timed (check, repair, the shading-mesh builds that were once
# quadratic) and the scene file's size limit (Google Benchmark).
add_executable(shadelab_mesh_bench mesh_ops.cpp)
target_compile_options(shadelab_mesh_bench PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_mesh_bench PRIVATE shadelab_lib benchmark::benchmark)
# The meshes built in code that the unit tests check (tests/support/test_meshes.h).
target_include_directories(shadelab_mesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
