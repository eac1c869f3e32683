# The OpenGL reference renderer (Mesa's llvmpipe through EGL), shared by the Mesa reference tests
# and the llvmpipe benchmark. libglvnd's libOpenGL exports every GL entry point, so it calls them
# directly with no loader.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

# The GLSL of shaders/, embedded as raw string literals in a generated header at build time, so
# that the programs never read the source tree at run time.
set(SHADELAB_GLSL_NAMES lighting vertex fragment)
set(SHADELAB_GLSL_FILES "")
foreach(name ${SHADELAB_GLSL_NAMES})
  list(APPEND SHADELAB_GLSL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${name}.glsl)
endforeach()
list(JOIN SHADELAB_GLSL_NAMES "," SHADELAB_GLSL_NAME_LIST)
set(SHADELAB_GLSL_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/gl_reference/glsl_sources.h)
add_custom_command(OUTPUT ${SHADELAB_GLSL_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
    -DNAMES=${SHADELAB_GLSL_NAME_LIST} -DOUTPUT=${SHADELAB_GLSL_HEADER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
  DEPENDS ${SHADELAB_GLSL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_glsl.cmake
  COMMENT "Embedding the reference renderer's GLSL"
  VERBATIM)

add_library(shadelab_gl_reference STATIC gl_context.cpp gl_program.cpp gl_reference.cpp
  ${SHADELAB_GLSL_HEADER})
target_compile_options(shadelab_gl_reference PRIVATE ${SHADELAB_WARNINGS})
# Included as "gl_reference/gl_reference.h", as the apps' headers are as "cli/...".
target_include_directories(shadelab_gl_reference PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_include_directories(shadelab_gl_reference PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadelab_gl_reference PUBLIC shadelab_lib PRIVATE OpenGL::OpenGL OpenGL::EGL)
