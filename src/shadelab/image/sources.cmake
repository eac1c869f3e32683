list(APPEND SHADELAB_SOURCES
  src/shadelab/image/data_image_file.cpp
  src/shadelab/image/image_compare.cpp
  src/shadelab/image/image_file.cpp
  src/shadelab/image/image_score.cpp
  src/shadelab/image/png_io.cpp
)
