list(APPEND SHADELAB_SOURCES
  src/shadelab/core/cpu_features.cpp
  src/shadelab/core/error.cpp
  src/shadelab/core/output_file.cpp
  src/shadelab/core/parallel.cpp
  src/shadelab/core/text_encoding.cpp
  src/shadelab/core/text_parse.cpp
  src/shadelab/core/vec_math.cpp
)
