list(APPEND SHADELAB_TEST_SOURCES
  core/parallel_test.cpp
  core/portable_chars_test.cpp
  core/text_parse_test.cpp
)
