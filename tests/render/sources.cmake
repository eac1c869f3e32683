list(APPEND SHADELAB_TEST_SOURCES
  render/golden_test.cpp
  render/renderer_test.cpp
  render/tiled_pipeline_test.cpp
)
