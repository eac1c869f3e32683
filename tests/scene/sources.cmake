list(APPEND SHADELAB_TEST_SOURCES
  scene/parameter_table_test.cpp
  scene/scene_file_test.cpp
)
