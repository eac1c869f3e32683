list(APPEND SHADELAB_TEST_SOURCES
  shading/illumination_batch_test.cpp
  shading/illumination_test.cpp
)

# The AVX2 and AVX-512 kernels' object files must define no global symbol but their entry
# points: an inline function emitted there, built for that instruction set, could be picked by
# the linker for every caller (see illumination_batch_kernel.h). The personality routine's
# reference, which sanitized builds emit, is data, not code.
foreach(isa Avx2 Avx512)
  string(TOLOWER ${isa} file_isa)
  add_test(NAME IsaKernel.${isa}ObjectDefinesOnlyItsEntryPoint
    COMMAND sh -c "! nm -C --defined-only \"$0\" | grep -E ' [TWVU] ' | grep -v -e 'illuminateBatch${isa}' -e 'illuminateStream${isa}' -e 'illuminateColouredStream${isa}' -e 'DW.ref.__gxx_personality_v0'"
            "${PROJECT_BINARY_DIR}/CMakeFiles/shadelab_lib.dir/src/shadelab/shading/illumination_batch_${file_isa}.cpp.o")
endforeach()
