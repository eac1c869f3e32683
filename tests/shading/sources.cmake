list(APPEND SHADELAB_TEST_SOURCES
  shading/illumination_test.cpp
)
