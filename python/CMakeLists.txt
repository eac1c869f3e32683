# The Python package: the extension module shadelab._shadelab (pybind11, from Debian's
# pybind11-dev) and the pure-Python files of python/shadelab/, assembled as a package in
# <build>/python/shadelab so that PYTHONPATH=<build>/python imports it from the build tree (the
# tests do). setup.py installs the same files.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(SHADELAB_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/shadelab)
pybind11_add_module(shadelab_python src/module.cpp src/mesh_bindings.cpp src/errors.cpp
  src/image_bindings.cpp src/render_bindings.cpp src/scene_bindings.cpp
  src/batch_bindings.cpp src/explain_bindings.cpp)
set_target_properties(shadelab_python PROPERTIES OUTPUT_NAME _shadelab
  LIBRARY_OUTPUT_DIRECTORY ${SHADELAB_PYTHON_PACKAGE_DIR})
target_compile_options(shadelab_python PRIVATE ${SHADELAB_WARNINGS})
target_compile_definitions(shadelab_python PRIVATE SHADELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(shadelab_python PRIVATE shadelab_batch shadelab_lib)

# The pure-Python files, copied on every build (a copy of a few small files), so that an edit
# shows in the build tree's package without configuring again.
add_custom_target(shadelab_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/shadelab
          ${SHADELAB_PYTHON_PACKAGE_DIR}
  COMMENT "Copying python/shadelab to the build tree's package")
add_dependencies(shadelab_python shadelab_python_files)
