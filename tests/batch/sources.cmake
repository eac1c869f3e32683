list(APPEND SHADELAB_TEST_SOURCES
  batch/sweep_cli_test.cpp
  batch/sweep_test.cpp
)
