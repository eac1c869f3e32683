list(APPEND SHADELAB_TEST_SOURCES
  render/alpha_test.cpp
  render/colours_render_test.cpp
  render/data_images_test.cpp
  render/golden_test.cpp
  render/kernel_table_test.cpp
  render/packaged_meshes_render_test.cpp
  render/renderer_test.cpp
  render/shader_contract_test.cpp
  render/tiled_pipeline_test.cpp
  render/vertex_colours_test.cpp
  render/vertex_lanes_test.cpp
)

# The portable (SSE2) kernels (vertex lanes, tiles, illumination) end to end: the pipeline tests
# and the golden images again with the run-time choice forced to them (the kernel tests compare
# both variants directly, but a machine with AVX2 would otherwise never render a frame through the
# SSE2 ones).
add_test(NAME PortableKernels.TiledPipelineRenderersAndGoldenImages
  COMMAND shadelab_tests "--gtest_filter=TiledPipeline.*:ShaderContract.*:KernelTable.*:Renderer*:Golden*:FileMaterials.*:VertexColours.*")
set_tests_properties(PortableKernels.TiledPipelineRenderersAndGoldenImages PROPERTIES
  ENVIRONMENT SHADELAB_ISA=sse2 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The same through the AVX2 kernels, which a CPU with AVX-512 would otherwise never render a frame
# with either: it takes the AVX-512 tile coverage by default.
add_test(NAME Avx2Kernels.TiledPipelineRenderersAndGoldenImages
  COMMAND shadelab_tests "--gtest_filter=TiledPipeline.*:ShaderContract.*:KernelTable.*:Renderer*:Golden*:FileMaterials.*:VertexColours.*")
set_tests_properties(Avx2Kernels.TiledPipelineRenderersAndGoldenImages PROPERTIES
  ENVIRONMENT SHADELAB_ISA=avx2 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# As for the other kernels: the AVX2 vertex-stage object must define no global symbol but its
# entry points.
add_test(NAME IsaKernel.Avx2VertexLanesObjectDefinesOnlyItsEntryPoint
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'vertexLanesAvx2' -e 'gouraudLanesAvx2' -e 'DW.ref.__gxx_personality_v0'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/render/vertex_lanes_avx2.cpp.o")
add_test(NAME IsaKernel.Avx512VertexLanesObjectDefinesOnlyItsEntryPoint
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'vertexLanesAvx512' -e 'gouraudLanesAvx512' -e 'DW.ref.__gxx_personality_v0'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/render/vertex_lanes_avx512.cpp.o")
