// libFuzzer target: the OBJ reader on arbitrary bytes (fuzz_support.h says what is checked).
#include "fuzz_support.h"
#include "shadelab/mesh/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return shadelab::fuzz::fuzzMeshReader(shadelab::readObj, data, size, "fuzz.obj");
}
