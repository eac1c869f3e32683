list(APPEND SHADELAB_SOURCES
  src/shadelab/scene/camera.cpp
  src/shadelab/scene/demo_scene.cpp
  src/shadelab/scene/scene_file.cpp
  src/shadelab/scene/scene_schema.cpp
)
