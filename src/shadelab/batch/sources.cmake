list(APPEND SHADELAB_BATCH_SOURCES
  src/shadelab/batch/batch_job.cpp
  src/shadelab/batch/jsonl_jobs.cpp
  src/shadelab/batch/sweep.cpp
)
