list(APPEND SHADELAB_BATCH_SOURCES
  src/shadelab/batch/atomic_output.cpp
  src/shadelab/batch/batch_job.cpp
  src/shadelab/batch/batch_runner.cpp
  src/shadelab/batch/jsonl_jobs.cpp
  src/shadelab/batch/mesh_cache.cpp
  src/shadelab/batch/sweep.cpp
)
