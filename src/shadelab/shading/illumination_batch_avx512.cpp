// The illumination kernel for CPUs with AVX-512 (this file is compiled with -mavx512f and
// without FMA, so that it rounds exactly like the scalar path): one 16-lane register per value.
#define ILLUMINATE_BATCH_LANES 16
#define ILLUMINATE_BATCH_NAME illuminateBatchAvx512
#define ILLUMINATE_STREAM_NAME illuminateStreamAvx512
#define ILLUMINATE_COLOURED_STREAM_NAME illuminateColouredStreamAvx512
#include "shadelab/shading/illumination_batch_kernel.h"
