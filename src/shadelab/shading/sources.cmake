list(APPEND SHADELAB_SOURCES
  src/shadelab/shading/illumination.cpp
  src/shadelab/shading/illumination_batch_avx2.cpp
  src/shadelab/shading/illumination_batch_avx512.cpp
  src/shadelab/shading/illumination_batch_sse2.cpp
)
# One kernel per instruction set, chosen at run time; the default build runs on any x86-64.
set_source_files_properties(src/shadelab/shading/illumination_batch_avx2.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx2")
set_source_files_properties(src/shadelab/shading/illumination_batch_avx512.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx512f")
