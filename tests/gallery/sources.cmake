list(APPEND SHADELAB_TEST_SOURCES
  gallery/artifacts_test.cpp
  gallery/contact_sheet_test.cpp
  gallery/figures_test.cpp
  gallery/font_test.cpp
  gallery/identity_test.cpp
)
