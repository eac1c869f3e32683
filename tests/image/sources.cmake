list(APPEND SHADELAB_TEST_SOURCES
  image/image_file_test.cpp
  image/image_score_test.cpp
  image/png_io_test.cpp
)
