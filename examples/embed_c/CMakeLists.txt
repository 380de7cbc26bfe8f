# Embedding phongrast in a C program through its CMake package:
#   cmake -S examples/embed_c -B build-embed-c -DCMAKE_PREFIX_PATH=<phongrast's install prefix>
#   cmake --build build-embed-c && build-embed-c/embed_c [last-frame.ppm]
# or through pkg-config (PKG_CONFIG_PATH=<prefix>/lib/pkgconfig):
#   cc -std=c11 main.c $(pkg-config --cflags --libs phongrast) -lm -Wl,-rpath,<prefix>/lib
cmake_minimum_required(VERSION 3.25)
project(phongrast_embed_c LANGUAGES C)

find_package(phongrast 0.3 CONFIG REQUIRED)

add_executable(embed_c main.c)
set_target_properties(embed_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
# The C API is part of phongrast::phongrast (phongrast::pick adds the picker).
target_link_libraries(embed_c PRIVATE phongrast::phongrast m)
