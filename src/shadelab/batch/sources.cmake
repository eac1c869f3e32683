list(APPEND SHADELAB_BATCH_SOURCES
  src/shadelab/batch/atomic_output.cpp
  src/shadelab/batch/batch_job.cpp
  src/shadelab/batch/batch_runner.cpp
  src/shadelab/batch/contact_sheet.cpp
  src/shadelab/batch/gallery_figures.cpp
  src/shadelab/batch/gallery_json.cpp
  src/shadelab/batch/jsonl_jobs.cpp
  src/shadelab/batch/mesh_cache.cpp
  src/shadelab/batch/sweep.cpp
)
