# Writes OUTPUT, a C++ header holding each shader NAME of NAMES (comma-separated) from
# SHADER_DIR/NAME.glsl as a raw string literal kNameGlsl (lighting -> kLightingGlsl), so that
# the programs carry their GLSL and never read the source tree at run time. Run at build time by
# tools/gl_reference/CMakeLists.txt:
#   cmake -DSHADER_DIR=DIR -DNAMES=a,b -DOUTPUT=FILE -P embed_glsl.cmake
foreach(required SHADER_DIR NAMES OUTPUT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "embed_glsl.cmake: -D${required}=... is missing")
  endif()
endforeach()

set(header "// Generated from tools/gl_reference/shaders/ by embed_glsl.cmake: edit the .glsl ")
string(APPEND header "files.\n")
string(APPEND header "#pragma once\n\nnamespace shadelab::detail {\n")
string(REPLACE "," ";" names "${NAMES}")
foreach(name ${names})
  set(path "${SHADER_DIR}/${name}.glsl")
  file(READ "${path}" glsl)
  # The literal ends at the first )glsl" (the delimiter), so the text must not hold one.
  string(FIND "${glsl}" ")glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${path} holds )glsl\", the end of the raw string it is embedded in")
  endif()
  string(SUBSTRING "${name}" 0 1 first)
  string(TOUPPER "${first}" first)
  string(SUBSTRING "${name}" 1 -1 rest)
  # The literal starts with a line break, so that the shader's first line stays a line of its
  # own after whatever text is put before it.
  string(APPEND header "\n// ${name}.glsl\n"
    "inline constexpr const char* k${first}${rest}Glsl = R\"glsl(\n${glsl})glsl\";\n")
endforeach()
string(APPEND header "\n}  // namespace shadelab::detail\n")

# Rewritten only when it changes, so that an unchanged shader rebuilds nothing.
file(WRITE "${OUTPUT}.tmp" "${header}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
