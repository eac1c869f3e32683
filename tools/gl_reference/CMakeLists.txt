# The OpenGL reference renderer (Mesa's llvmpipe through EGL), shared by the Mesa reference tests
# and the llvmpipe benchmark. libglvnd's libOpenGL exports every GL entry point, so it calls them
# directly with no loader.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_library(shadelab_gl_reference STATIC gl_reference.cpp)
target_compile_options(shadelab_gl_reference PRIVATE ${SHADELAB_WARNINGS})
# Included as "gl_reference/gl_reference.h", as the apps' headers are as "cli/...".
target_include_directories(shadelab_gl_reference PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(shadelab_gl_reference PUBLIC shadelab_lib PRIVATE OpenGL::OpenGL OpenGL::EGL)
