list(APPEND SHADELAB_SOURCES
  src/shadelab/scene/camera.cpp
  src/shadelab/scene/crease_default.cpp
  src/shadelab/scene/demo_scene.cpp
  src/shadelab/scene/exercise_file.cpp
  src/shadelab/scene/framing.cpp
  src/shadelab/scene/light_settings.cpp
  src/shadelab/scene/output_guard.cpp
  src/shadelab/scene/parameter_docs.cpp
  src/shadelab/scene/parameter_table.cpp
  src/shadelab/scene/parameter_value.cpp
  src/shadelab/scene/render_arguments.cpp
  src/shadelab/scene/render_fragment.cpp
  src/shadelab/scene/scene_prescan.cpp
  src/shadelab/scene/scene_reader.cpp
  src/shadelab/scene/scene_schema.cpp
  src/shadelab/scene/scene_writer.cpp
)
