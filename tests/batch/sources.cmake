list(APPEND SHADELAB_TEST_SOURCES
  batch/batch_cli_test.cpp
  batch/batch_runner_test.cpp
  batch/gallery_json_test.cpp
  batch/jsonl_jobs_test.cpp
  batch/mesh_cache_test.cpp
  batch/sweep_cli_test.cpp
  batch/sweep_test.cpp
)
