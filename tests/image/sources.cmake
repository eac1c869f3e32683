list(APPEND SHADELAB_TEST_SOURCES
  image/png_io_test.cpp
)
