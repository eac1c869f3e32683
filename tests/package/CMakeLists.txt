# The installed package as a user meets it (package_test.sh): installed into a temporary prefix,
# examples/cpp built against it with find_package and run, and a program built with pkg-config.
find_program(SHADELAB_PKG_CONFIG NAMES pkg-config pkgconf REQUIRED)
add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} $<TARGET_FILE:shadelab>)
# The example's build uses this build's generator, compiler and sanitizers.
set_tests_properties(package PROPERTIES LABELS package TIMEOUT 600 ENVIRONMENT
  "CMAKE=${CMAKE_COMMAND};GENERATOR=${CMAKE_GENERATOR};MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM};CXX=${CMAKE_CXX_COMPILER};CXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER};PKG_CONFIG=${SHADELAB_PKG_CONFIG};SANITIZE=${SHADELAB_SANITIZE}")
