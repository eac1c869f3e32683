list(APPEND SHADELAB_VIEWER_SOURCES
  src/shadelab/viewer/light_drag.cpp
  src/shadelab/viewer/orbit_camera.cpp
  src/shadelab/viewer/overlay_drawing.cpp
  src/shadelab/viewer/render_worker.cpp
  src/shadelab/viewer/viewer_exercise.cpp
  src/shadelab/viewer/viewer_script.cpp
  src/shadelab/viewer/viewer_state.cpp
)
