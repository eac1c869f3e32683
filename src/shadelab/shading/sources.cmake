list(APPEND SHADELAB_SOURCES
  src/shadelab/shading/illumination.cpp
  src/shadelab/shading/illumination_batch_sse2.cpp
)
# The AVX2 and AVX-512 kernels exist on x86 only: the WebAssembly build has the portable set.
if(NOT EMSCRIPTEN)
  list(APPEND SHADELAB_SOURCES
    src/shadelab/shading/illumination_batch_avx2.cpp
    src/shadelab/shading/illumination_batch_avx512.cpp
  )
  # One kernel per instruction set, chosen at run time; the default build runs on any x86-64.
  set_source_files_properties(src/shadelab/shading/illumination_batch_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(src/shadelab/shading/illumination_batch_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
