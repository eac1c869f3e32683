list(APPEND SHADELAB_TEST_SOURCES
  explain/explain_cli_test.cpp
  explain/pixel_explain_test.cpp
)
