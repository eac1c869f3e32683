list(APPEND SHADELAB_TEST_SOURCES
  robustness/broken_files_test.cpp
  robustness/exit_codes_test.cpp
  robustness/nasty_geometry_test.cpp
  robustness/output_files_test.cpp
  # main()'s error handling, tested for the exit code no input can reach (1).
  ${PROJECT_SOURCE_DIR}/apps/cli/error_exit.cpp
)
if(NOT SHADELAB_VIEWER)
  list(APPEND SHADELAB_TEST_SOURCES robustness/no_viewer_test.cpp)
endif()
