list(APPEND SHADELAB_SOURCES
  src/shadelab/render/renderer.cpp
)
