list(APPEND SHADELAB_TEST_SOURCES
  scene/framing_test.cpp
  scene/parameter_table_test.cpp
  scene/render_arguments_test.cpp
  scene/scene_file_test.cpp
)
