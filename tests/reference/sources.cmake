list(APPEND SHADELAB_TEST_SOURCES
  reference/gl_reference_test.cpp
)
