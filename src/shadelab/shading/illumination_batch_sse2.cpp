// The eight-lane illumination kernel for any x86-64 CPU (SSE2, two registers per lane group).
#define ILLUMINATE_BATCH_LANES 8
#define ILLUMINATE_BATCH_NAME illuminateBatchSse2
#include "shadelab/shading/illumination_batch_kernel.h"
