list(APPEND SHADELAB_TEST_SOURCES
  shading/illumination_batch_test.cpp
  shading/illumination_test.cpp
)

# The AVX2 kernel's object file must define no global symbol but its entry point: an inline
# function emitted there, built for AVX2, could be picked by the linker for every caller
# (see illumination_batch_kernel.h).
add_test(NAME IsaKernel.Avx2ObjectDefinesOnlyItsEntryPoint
  COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v 'illuminateBatchAvx2'"
          "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/shading/illumination_batch_avx2.cpp.o")
