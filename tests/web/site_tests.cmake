# The tests of the web site (label web): the local server (scripts/serve_web.py, pytest).
add_test(NAME web.serve_web
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/web/test_serve_web.py)
set_tests_properties(web.serve_web PROPERTIES LABELS web TIMEOUT 120
  ENVIRONMENT "SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

