list(APPEND SHADELAB_SOURCES
  src/shadelab/shading/illumination.cpp
)
