# Shadelab's C++ library from an installed copy (docs/cpp-library.md). Build with
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=$HOME/.local && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(shadelab_example LANGUAGES CXX)

find_package(Shadelab 0.1 REQUIRED)

add_executable(render_demo main.cpp)
# The target brings the headers, C++20 and the libraries libshadelab.a needs.
target_link_libraries(render_demo PRIVATE Shadelab::shadelab)
