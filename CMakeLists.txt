cmake_minimum_required(VERSION 3.25)
project(phongrast VERSION 0.1.0 LANGUAGES CXX)

# phongrast: a CPU rasterizer for per-pixel Phong lighting.
#
# Targets: phongrast::phongrast (library), phongrast (command line),
# phongrast_tests (GoogleTest, run by ctest), phongrast_bench (Google Benchmark).
#
# Switches:
#   PHONGRAST_SANITIZE  build everything with AddressSanitizer and UBSan.
#   PHONGRAST_BENCH     build the benchmarks (default ON).
#   PHONGRAST_TESTS     build the tests (default ON).
#
# Instruction sets: the library itself is built for baseline x86-64. Kernel
# sources named *.sse4.cpp, *.avx2.cpp and *.avx512.cpp are compiled with that
# instruction set's flags only and chosen at run time from CPUID (simd/), so
# one binary runs on any x86-64.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHONGRAST_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PHONGRAST_BENCH "Build the benchmarks" ON)
option(PHONGRAST_TESTS "Build the tests" ON)

find_package(PkgConfig REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
# Debian 12's OpenImageIO CMake config names paths that do not exist
# (/usr/include/opencv4, Imath Python files); its pkg-config file is clean.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Warnings and floating-point rules for all our code. -ffp-contract=off: GCC
# would otherwise fuse a*b+c into an FMA where the ISA has one, and depth must
# be bit-identical between the reference and every kernel.
add_library(phongrast_flags INTERFACE)
target_compile_options(phongrast_flags INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers
                       -ffp-contract=off -fno-math-errno)
if(PHONGRAST_SANITIZE)
  target_compile_options(phongrast_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(phongrast_flags INTERFACE -fsanitize=address,undefined)
endif()

set(PHONGRAST_ISA_FLAGS_sse4 -msse4.1)
set(PHONGRAST_ISA_FLAGS_avx2 -mavx2 -mfma -mbmi -mbmi2 -mlzcnt -mf16c)
set(PHONGRAST_ISA_FLAGS_avx512 -mavx512f -mavx512bw -mavx512dq -mavx512vl -mavx2 -mfma -mbmi -mbmi2 -mlzcnt -mf16c)

file(GLOB_RECURSE PHONGRAST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/simd/*.cpp)
list(FILTER PHONGRAST_SOURCES EXCLUDE REGEX "/src/cli/")
foreach(isa sse4 avx2 avx512)
  set(isa_sources ${PHONGRAST_SOURCES})
  list(FILTER isa_sources INCLUDE REGEX "\\.${isa}\\.cpp$")
  set_source_files_properties(${isa_sources} PROPERTIES COMPILE_OPTIONS "${PHONGRAST_ISA_FLAGS_${isa}}")
endforeach()

# phongrast_core: everything but image files. phongrast (= phongrast::phongrast)
# adds image I/O through OpenImageIO. The benchmarks link only the core: OIIO
# drags in dozens of shared libraries (one of them, libhwy, executes rdtscp at
# load time, which valgrind cannot run), and a benchmark needs none of them.
set(PHONGRAST_IO_SOURCES ${PHONGRAST_SOURCES})
list(FILTER PHONGRAST_IO_SOURCES INCLUDE REGEX "/src/io/")
list(FILTER PHONGRAST_SOURCES EXCLUDE REGEX "/src/io/")

add_library(phongrast_core STATIC ${PHONGRAST_SOURCES})
target_include_directories(phongrast_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                 $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(phongrast_core PUBLIC glm::glm TBB::tbb PRIVATE phongrast_flags embree
                      nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
target_compile_definitions(phongrast_core PUBLIC GLM_FORCE_XYZW_ONLY)

add_library(phongrast STATIC ${PHONGRAST_IO_SOURCES})
add_library(phongrast::phongrast ALIAS phongrast)
target_link_libraries(phongrast PUBLIC phongrast_core PRIVATE phongrast_flags PkgConfig::OIIO)

file(GLOB PHONGRAST_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(phongrast_cli ${PHONGRAST_CLI_SOURCES})
set_target_properties(phongrast_cli PROPERTIES OUTPUT_NAME phongrast)
target_link_libraries(phongrast_cli PRIVATE phongrast phongrast_flags nlohmann_json::nlohmann_json)

if(PHONGRAST_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB PHONGRAST_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  add_executable(phongrast_tests ${PHONGRAST_TEST_SOURCES})
  target_link_libraries(phongrast_tests PRIVATE phongrast phongrast_flags GTest::gtest_main
                        nlohmann_json::nlohmann_json embree PkgConfig::OIIO)
  target_compile_definitions(phongrast_tests PRIVATE
    PHONGRAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PHONGRAST_CLI_PATH="$<TARGET_FILE:phongrast_cli>")
  add_dependencies(phongrast_tests phongrast_cli)
  # A GTEST_SKIP (e.g. an instruction set this CPU lacks) shows as skipped in
  # ctest, never as a silent pass.
  gtest_discover_tests(phongrast_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()

if(PHONGRAST_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB PHONGRAST_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  list(FILTER PHONGRAST_BENCH_SOURCES EXCLUDE REGEX "/bench/osmesa_")
  if(PHONGRAST_BENCH_SOURCES)
    add_executable(phongrast_bench ${PHONGRAST_BENCH_SOURCES})
    # main() comes from benchmark_main: no bench file defines one.
    target_link_libraries(phongrast_bench PRIVATE phongrast_core phongrast_flags benchmark::benchmark benchmark::benchmark_main)
  endif()
  # Mesa llvmpipe comparison, only where Debian's OSMesa is installed.
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  file(GLOB PHONGRAST_OSMESA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/osmesa_*.cpp)
  if(OSMESA_FOUND AND PHONGRAST_OSMESA_SOURCES)
    add_executable(phongrast_bench_llvmpipe ${PHONGRAST_OSMESA_SOURCES})
    target_link_libraries(phongrast_bench_llvmpipe PRIVATE phongrast phongrast_flags PkgConfig::OSMESA
                          nlohmann_json::nlohmann_json)
  endif()
endif()
