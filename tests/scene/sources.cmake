list(APPEND SHADELAB_TEST_SOURCES
  scene/scene_file_test.cpp
)
