list(APPEND SHADELAB_TEST_SOURCES
  scene/exercise_file_test.cpp
  scene/framing_test.cpp
  scene/parameter_table_test.cpp
  scene/render_arguments_test.cpp
  scene/render_fragment_test.cpp
  scene/scene_file_test.cpp
)
