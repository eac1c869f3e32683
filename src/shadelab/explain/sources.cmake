list(APPEND SHADELAB_SOURCES
  src/shadelab/explain/pixel_explain.cpp
  src/shadelab/explain/explain_format.cpp
)
