list(APPEND SHADELAB_TEST_SOURCES
  cli/cli_test.cpp
  cli/colours_cli_test.cpp
  cli/mesh_repair_cli_test.cpp
  # The CLI's help text is not in shadelab_lib (it is the app's), so the tests compile it too.
  ${PROJECT_SOURCE_DIR}/apps/cli/render_options.cpp
  cli/output_images_test.cpp
  cli/parameter_walk_test.cpp
  cli/render_options_test.cpp
)
