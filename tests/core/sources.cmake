list(APPEND SHADELAB_TEST_SOURCES
  core/text_parse_test.cpp
)
