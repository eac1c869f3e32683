// The four-lane illumination kernel for any x86-64 CPU (SSE2, one register per value).
#define ILLUMINATE_BATCH_LANES 4
#define ILLUMINATE_BATCH_NAME illuminateBatchSse2
#define ILLUMINATE_STREAM_NAME illuminateStreamSse2
#define ILLUMINATE_COLOURED_STREAM_NAME illuminateColouredStreamSse2
#include "shadelab/shading/illumination_batch_kernel.h"
