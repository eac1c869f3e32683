list(APPEND SHADELAB_SOURCES
  src/shadelab/raster/clipper.cpp
  src/shadelab/raster/triangle_setup.cpp
)
