list(APPEND SHADELAB_TEST_SOURCES
  raster/rasterizer_test.cpp
  raster/tile_coverage_test.cpp
)
