list(APPEND SHADELAB_TEST_SOURCES
  web/link_parity_test.cpp
  web/web_session_test.cpp
  # The web module's session is the page's (apps/web/module/), compiled natively here as well.
  ${PROJECT_SOURCE_DIR}/apps/web/module/web_session.cpp
)
