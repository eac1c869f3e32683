list(APPEND SHADELAB_TEST_SOURCES
  raster/rasterizer_test.cpp
  raster/tile_coverage_test.cpp
  raster/tile_encode_test.cpp
)

# As for the illumination kernels (tests/shading/sources.cmake): the AVX2 and AVX-512 coverage
# objects must define no global symbol but their entry points.
add_test(NAME IsaKernel.Avx2CoverageObjectDefinesOnlyItsEntryPoints
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'rasterizeColourInTileAvx2' -e 'rasterizeVaryingsInTileAvx2' -e 'DW.ref.__gxx_personality_v0'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/raster/tile_coverage_avx2.cpp.o")
add_test(NAME IsaKernel.Avx512CoverageObjectDefinesOnlyItsEntryPoints
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'rasterizeColourInTileAvx512' -e 'rasterizeVaryingsInTileAvx512' -e 'DW.ref.__gxx_personality_v0'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/raster/tile_coverage_avx512.cpp.o")
add_test(NAME IsaKernel.Avx2EncodeObjectDefinesOnlyItsEntryPoint
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'encodeTileLinear8Avx2' -e 'DW.ref.__gxx_personality_v0'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/raster/tile_encode_avx2.cpp.o")
