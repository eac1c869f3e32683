// Which of the vector kernels (built once per instruction set, chosen at run time) this process
// runs: the one place that reads the CPU's features and SHADELAB_ISA for them.
#pragma once

#include <string_view>

namespace shadelab {

// SHADELAB_ISA, or "" where it is not set: "sse2" forces the portable kernels, "avx2" the AVX2
// ones, to compare them on one machine; any other value (such as "avx512") changes nothing.
std::string_view forcedIsa();

// Whether the AVX2 kernels run: the CPU has AVX2 and SHADELAB_ISA is not "sse2".
bool useAvx2Kernels();

// Whether the CPU has what the AVX-512 tile coverage needs: AVX-512 F, BW, DQ and VL (whatever
// SHADELAB_ISA says; the tests and the kernel benchmark run every variant the CPU can).
bool cpuHasAvx512Coverage();

// Whether the AVX-512 tile coverage runs (raster/tile_coverage.h): the CPU has AVX-512 F, BW, DQ
// and VL, and SHADELAB_ISA is neither "sse2" nor "avx2". It is the default where it exists, as
// it was the faster on the benchmarks' machine (bench/README.md).
bool useAvx512CoverageKernels();

// Whether the AVX-512 lighting and vertex stage run (shading/illumination_batch.cpp,
// render/vertex_lanes.h): the CPU has AVX-512 F and SHADELAB_ISA is neither "sse2" nor "avx2".
// The default where it exists, for the same reason.
bool useAvx512Kernels();

}  // namespace shadelab
