list(APPEND SHADELAB_TEST_SOURCES
  shading/illumination_batch_test.cpp
  shading/illumination_test.cpp
)
