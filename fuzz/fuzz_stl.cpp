// libFuzzer target: the STL reader on arbitrary bytes (fuzz_support.h says what is checked).
#include "fuzz_support.h"
#include "shadelab/mesh/stl_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return shadelab::fuzz::fuzzMeshReader(shadelab::readStl, data, size, "fuzz.stl");
}
