list(APPEND SHADELAB_SOURCES
  src/shadelab/mesh/mesh_check.cpp
  src/shadelab/mesh/mesh_contents.cpp
  src/shadelab/mesh/mesh_loader.cpp
  src/shadelab/mesh/mesh_repair.cpp
  src/shadelab/mesh/mesh_repair_steps.cpp
  src/shadelab/mesh/mesh_writer.cpp
  src/shadelab/mesh/mtl_reader.cpp
  src/shadelab/mesh/normals.cpp
  src/shadelab/mesh/obj_reader.cpp
  src/shadelab/mesh/off_reader.cpp
  src/shadelab/mesh/ply_reader.cpp
  src/shadelab/mesh/polygon_triangulation.cpp
  src/shadelab/mesh/primitives.cpp
  src/shadelab/mesh/reader_support.cpp
  src/shadelab/mesh/stl_reader.cpp
  src/shadelab/mesh/triangle_mesh.cpp
)
