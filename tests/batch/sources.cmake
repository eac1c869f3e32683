list(APPEND SHADELAB_TEST_SOURCES
  batch/sweep_test.cpp
)
