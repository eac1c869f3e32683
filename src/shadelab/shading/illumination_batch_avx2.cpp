// The illumination kernel for CPUs with AVX2 (this file is compiled with -mavx2 and
// without FMA, so that it rounds exactly like the scalar path).
#define ILLUMINATE_BATCH_LANES 8
#define ILLUMINATE_BATCH_NAME illuminateBatchAvx2
#define ILLUMINATE_STREAM_NAME illuminateStreamAvx2
#define ILLUMINATE_COLOURED_STREAM_NAME illuminateColouredStreamAvx2
#include "shadelab/shading/illumination_batch_kernel.h"
