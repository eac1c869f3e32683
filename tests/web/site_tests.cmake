# The tests of the built site (label web): the local server (scripts/serve_web.py, pytest) and
# the page in headless Chromium (browser.test.mjs, node with puppeteer-core from apps/web). The
# browser test reads build/web, which ./scripts/build_web.sh makes and scripts/setup.sh runs; it
# fails naming that command when the site, puppeteer-core or Chromium is missing.
add_test(NAME web.serve_web
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/web/test_serve_web.py)
set_tests_properties(web.serve_web PROPERTIES LABELS web TIMEOUT 120
  ENVIRONMENT "SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

find_program(SHADELAB_NODE node)
if(NOT SHADELAB_NODE)
  message(WARNING "node not found (Debian package nodejs): the browser test will fail")
  set(SHADELAB_NODE node)
endif()
add_test(NAME web.browser
  COMMAND ${SHADELAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser.test.mjs)
set_tests_properties(web.browser PROPERTIES LABELS web TIMEOUT 180 ENVIRONMENT
  "SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};SHADELAB_CLI=$<TARGET_FILE:shadelab>")

# The lecture's views in the page: every figure's sliders and caption, every exercise's score and
# its revealed solution (tests/web/lecture_page.test.mjs).
add_test(NAME web.lecture_page
  COMMAND ${SHADELAB_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/web/lecture_page.test.mjs)
set_tests_properties(web.lecture_page PROPERTIES LABELS web TIMEOUT 180 ENVIRONMENT
  "SHADELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};SHADELAB_CLI=$<TARGET_FILE:shadelab>")
