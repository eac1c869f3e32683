list(APPEND SHADELAB_TEST_SOURCES
  mesh/mesh_arrays_test.cpp
  mesh/mesh_check_test.cpp
  mesh/mesh_repair_corpus_test.cpp
  mesh/mesh_repair_test.cpp
  mesh/normals_test.cpp
  mesh/bad_input_test.cpp
  mesh/colours_reader_test.cpp
  mesh/obj_reader_test.cpp
  mesh/off_reader_test.cpp
  mesh/ply_reader_test.cpp
  mesh/polygon_triangulation_test.cpp
  mesh/primitives_test.cpp
  mesh/stl_reader_test.cpp
  mesh/text_encoding_test.cpp
)
