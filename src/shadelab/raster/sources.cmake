list(APPEND SHADELAB_SOURCES
  src/shadelab/raster/clipper.cpp
  src/shadelab/raster/tile_coverage_sse2.cpp
  src/shadelab/raster/tile_encode_sse2.cpp
  src/shadelab/raster/triangle_setup.cpp
)
# The AVX2 and AVX-512 kernels exist on x86 only: the WebAssembly build has the portable set.
if(NOT EMSCRIPTEN)
  list(APPEND SHADELAB_SOURCES
    src/shadelab/raster/tile_coverage_avx2.cpp
    src/shadelab/raster/tile_coverage_avx512.cpp
    src/shadelab/raster/tile_encode_avx2.cpp
  )
  # The tile kernels per instruction set, chosen at run time (as the illumination kernel).
  set_source_files_properties(src/shadelab/raster/tile_coverage_avx2.cpp
    src/shadelab/raster/tile_encode_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/shadelab/raster/tile_coverage_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl")
endif()
