# Embedding phongrast in a C++ program through its CMake package:
#   cmake -S examples/embed_cpp -B build-embed -DCMAKE_PREFIX_PATH=<phongrast's install prefix>
#   cmake --build build-embed && build-embed/embed_cpp [last-frame.ppm]
cmake_minimum_required(VERSION 3.25)
project(phongrast_embed_cpp LANGUAGES CXX)

find_package(phongrast 0.3 CONFIG REQUIRED)

add_executable(embed_cpp main.cpp)
# phongrast::phongrast brings its include directory, GLM and C++20 (its
# headers use std::span); nothing else is needed to render.
target_link_libraries(embed_cpp PRIVATE phongrast::phongrast)
