list(APPEND SHADELAB_TEST_SOURCES
  viewer/light_drag_test.cpp
  viewer/orbit_camera_test.cpp
  viewer/overlay_drawing_test.cpp
  viewer/render_worker_test.cpp
  viewer/viewer_exercise_test.cpp
  viewer/viewer_explain_test.cpp
  viewer/viewer_script_test.cpp
  viewer/viewer_state_test.cpp
)
# The real window under Xvfb, only where the viewer's window is built.
if(SHADELAB_VIEWER)
  list(APPEND SHADELAB_TEST_SOURCES viewer/viewer_window_test.cpp
    viewer/viewer_window_exercise_test.cpp viewer/viewer_window_explain_test.cpp)
endif()
