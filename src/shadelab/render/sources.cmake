list(APPEND SHADELAB_SOURCES
  src/shadelab/render/alpha_resolve.cpp
  src/shadelab/render/data_images.cpp
  src/shadelab/render/data_outputs.cpp
  src/shadelab/render/kernels.cpp
  src/shadelab/render/material_groups.cpp
  src/shadelab/render/renderer.cpp
  src/shadelab/render/sample_data.cpp
  src/shadelab/render/tiled/back_end.cpp
  src/shadelab/render/tiled/bins.cpp
  src/shadelab/render/tiled/coloured_draws.cpp
  src/shadelab/render/tiled/face_batch.cpp
  src/shadelab/render/tiled/front_end.cpp
  src/shadelab/render/tiled/tile_writer.cpp
  src/shadelab/render/tiled/triangle_store.cpp
  src/shadelab/render/vertex_colours.cpp
  src/shadelab/render/vertex_lanes_sse2.cpp
)
# The AVX2 and AVX-512 kernels exist on x86 only: the WebAssembly build has the portable set.
if(NOT EMSCRIPTEN)
  list(APPEND SHADELAB_SOURCES
    src/shadelab/render/vertex_lanes_avx2.cpp
    src/shadelab/render/vertex_lanes_avx512.cpp
  )
  # The vertex stage's lanes per instruction set, chosen at run time (as the tile kernels).
  set_source_files_properties(src/shadelab/render/vertex_lanes_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/shadelab/render/vertex_lanes_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
