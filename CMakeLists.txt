cmake_minimum_required(VERSION 3.25)
project(phongrast VERSION 0.3.0 DESCRIPTION "A CPU rasterizer that makes per-pixel Phong lighting fast"
        LANGUAGES C CXX)

# phongrast: a CPU rasterizer for per-pixel Phong lighting.
#
# Libraries an application links (namespaced, as find_package(phongrast) and
# add_subdirectory give them):
#   phongrast::phongrast  the renderer: scenes, loaders, Renderer, C API (TBB, tinygltf)
#   phongrast::io         image files (writeColorImage, ...): PNG through libpng, the
#                         other formats through OpenImageIO, loaded on first use
#   phongrast::pick       picking through Embree 3 (Picker, the C API's picker)
# Static by default; -DBUILD_SHARED_LIBS=ON builds shared libraries with a
# soname, exporting only what the public headers mark PHONGRAST_API.
#
# Other targets: phongrast_cli (the `phongrast` command), phongrast_tests
# (GoogleTest, run by ctest), phongrast_bench (Google Benchmark),
# phongrast_bench_llvmpipe (against Mesa's llvmpipe, where OSMesa is found).
# Tests and benchmarks link phongrast_internal, the same objects as a static
# library with the private headers on its include path.
#
# Switches:
#   PHONGRAST_SANITIZE  build everything with AddressSanitizer and UBSan, and
#                       with the hot paths' checks (PHONGRAST_DCHECK).
#   PHONGRAST_DCHECK    the hot paths' checks of indices, slot counts and tile
#                       bounds (src/debug/dcheck.h) in any build type; a Debug
#                       build has them anyway. A failing check prints its
#                       file, line, expression and values, and aborts.
#   PHONGRAST_TESTS     build the tests (default: ON at top level, OFF as a subproject).
#   PHONGRAST_BENCH     build the benchmarks (likewise).
#   PHONGRAST_INSTALL   install rules and the package files (default ON).
#
# Instruction sets: the library itself is built for baseline x86-64. Kernel
# sources named *.sse4.cpp, *.avx2.cpp and *.avx512.cpp are compiled with that
# instruction set's flags only and chosen at run time from CPUID (simd/), so
# one binary runs on any x86-64.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
# A parent project's build type is its own business.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHONGRAST_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PHONGRAST_DCHECK "Checks of the hot paths' indices and bounds in any build type" OFF)
option(PHONGRAST_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(PHONGRAST_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(PHONGRAST_INSTALL "Generate the install rules and package files" ON)

include(GNUInstallDirs)

find_package(PkgConfig REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
# Debian 12's OpenImageIO CMake config names paths that do not exist
# (/usr/include/opencv4, Imath Python files); its pkg-config file is clean.
# The prefix is ours, so that a parent project's own OIIO_* is left alone.
pkg_check_modules(PHONGRAST_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)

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
# The sanitizer build is RelWithDebInfo (NDEBUG set): the checks are turned on
# explicitly, as a SIMD gather or store through a bad index escapes ASan.
if(PHONGRAST_SANITIZE OR PHONGRAST_DCHECK)
  target_compile_definitions(phongrast_flags INTERFACE PHONGRAST_DCHECKS=1)
endif()

# Each ISA's kernels are one translation unit that inlines a few thousand
# lines of templates into every pass. At GCC's default unit growth (40%) its
# inliner leaves some small vector helpers out of line, which ones shifting
# as the unit grows (a vvec3 then goes through memory): an unrelated edit
# once made set-up 15% slower. A larger budget inlines them: Gouraud frames
# 2-7% faster, the others unchanged (README, Performance: session 14).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(PHONGRAST_KERNEL_INLINING --param=inline-unit-growth=100)
endif()
set(PHONGRAST_ISA_FLAGS_sse4 ${PHONGRAST_KERNEL_INLINING} -msse4.1)
set(PHONGRAST_ISA_FLAGS_avx2 ${PHONGRAST_KERNEL_INLINING} -mavx2 -mfma -mbmi -mbmi2 -mlzcnt -mf16c)
set(PHONGRAST_ISA_FLAGS_avx512 ${PHONGRAST_KERNEL_INLINING} -mavx512f -mavx512bw -mavx512dq -mavx512vl -mavx2 -mfma -mbmi -mbmi2
    -mlzcnt -mf16c)

configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/phongrast/version.h @ONLY)

file(GLOB_RECURSE PHONGRAST_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/simd/*.cpp)
list(FILTER PHONGRAST_SOURCES EXCLUDE REGEX "/src/(cli|viewer)/")
list(FILTER PHONGRAST_SOURCES EXCLUDE REGEX "/src/mpi(_cli)?/") # cmake/mpi.cmake
foreach(isa sse4 avx2 avx512)
  set(isa_sources ${PHONGRAST_SOURCES})
  list(FILTER isa_sources INCLUDE REGEX "\\.${isa}\\.cpp$")
  set_source_files_properties(${isa_sources} PROPERTIES COMPILE_OPTIONS "${PHONGRAST_ISA_FLAGS_${isa}}")
endforeach()
# By role: image files (OpenImageIO) and picking (Embree) are libraries of
# their own, so that a program that only renders links neither.
set(PHONGRAST_IO_SOURCES ${PHONGRAST_SOURCES})
list(FILTER PHONGRAST_IO_SOURCES INCLUDE REGEX "/src/io/")
# OpenImageIO's writer and the two ways of reaching it (src/io/oiio_file_writer.h):
# a module opened on first use in a shared build, linked in otherwise.
list(FILTER PHONGRAST_IO_SOURCES EXCLUDE REGEX "/src/io/oiio_")
set(PHONGRAST_PICK_SOURCES ${PHONGRAST_SOURCES})
list(FILTER PHONGRAST_PICK_SOURCES INCLUDE REGEX "/src/pick/")
list(FILTER PHONGRAST_SOURCES EXCLUDE REGEX "/src/(io|pick)/")

set(PHONGRAST_PUBLIC_INCLUDES $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                              $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# Each role's objects are compiled once, with hidden symbols (and as
# position-independent code for a shared build), and then linked both into the
# public library and into phongrast_internal.
function(phongrast_objects name)
  # BUILD_SHARED_LIBS may be unset (a static build, or a parent project that
  # never mentions it): an empty value would drop the property's argument.
  set(pic OFF)
  if(BUILD_SHARED_LIBS)
    set(pic ON)
  endif()
  add_library(${name} OBJECT ${ARGN})
  target_include_directories(${name} PUBLIC ${PHONGRAST_PUBLIC_INCLUDES}
                             PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE phongrast_flags)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden C_VISIBILITY_PRESET hidden
                        VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ${pic})
endfunction()

phongrast_objects(phongrast_core_objects ${PHONGRAST_SOURCES})
target_link_libraries(phongrast_core_objects PUBLIC glm::glm PRIVATE TBB::tbb nlohmann_json::nlohmann_json
                      TinyGLTF::TinyGLTF)
phongrast_objects(phongrast_io_objects ${PHONGRAST_IO_SOURCES})
target_link_libraries(phongrast_io_objects PUBLIC glm::glm PRIVATE PNG::PNG)
phongrast_objects(phongrast_oiio_linked_objects ${PROJECT_SOURCE_DIR}/src/io/oiio_file_writer.cpp
                  ${PROJECT_SOURCE_DIR}/src/io/oiio_module_linked.cpp)
target_link_libraries(phongrast_oiio_linked_objects PRIVATE PkgConfig::PHONGRAST_OIIO)
if(BUILD_SHARED_LIBS)
  phongrast_objects(phongrast_oiio_loader_objects ${PROJECT_SOURCE_DIR}/src/io/oiio_module_loader.cpp)
  # The module: phongrast_modules/phongrast_oiio.so beside libphongrast_io, in the
  # build tree as in an installed prefix (the loader looks there).
  add_library(phongrast_oiio MODULE ${PROJECT_SOURCE_DIR}/src/io/oiio_file_writer.cpp)
  target_include_directories(phongrast_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(phongrast_oiio PRIVATE phongrast_flags PkgConfig::PHONGRAST_OIIO)
  set_target_properties(phongrast_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/phongrast_modules)
  set(PHONGRAST_OIIO_ACCESS $<TARGET_OBJECTS:phongrast_oiio_loader_objects>)
else()
  set(PHONGRAST_OIIO_ACCESS $<TARGET_OBJECTS:phongrast_oiio_linked_objects>)
endif()
phongrast_objects(phongrast_pick_objects ${PHONGRAST_PICK_SOURCES})
target_link_libraries(phongrast_pick_objects PUBLIC glm::glm PRIVATE TBB::tbb embree)

# The public libraries. Header-only dependencies stay out of the installed
# interface ($<BUILD_INTERFACE:...>); a static library's compiled ones are
# listed there as link-only, and the package config finds them.
add_library(phongrast $<TARGET_OBJECTS:phongrast_core_objects>)
add_library(phongrast::phongrast ALIAS phongrast)
target_include_directories(phongrast PUBLIC ${PHONGRAST_PUBLIC_INCLUDES})
target_link_libraries(phongrast PUBLIC glm::glm PRIVATE TBB::tbb TinyGLTF::TinyGLTF)
# The C++ headers use C++20 (std::span): an embedder's C++ gets it with the
# target (C sources are unaffected).
target_compile_features(phongrast PUBLIC cxx_std_20)

add_library(phongrast_io $<TARGET_OBJECTS:phongrast_io_objects> ${PHONGRAST_OIIO_ACCESS})
add_library(phongrast::io ALIAS phongrast_io)
target_link_libraries(phongrast_io PUBLIC phongrast PRIVATE PNG::PNG)
if(BUILD_SHARED_LIBS)
  target_link_libraries(phongrast_io PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(phongrast_io phongrast_oiio) # it is opened at run time
else()
  target_link_libraries(phongrast_io PRIVATE PkgConfig::PHONGRAST_OIIO)
endif()

add_library(phongrast_pick $<TARGET_OBJECTS:phongrast_pick_objects>)
add_library(phongrast::pick ALIAS phongrast_pick)
target_link_libraries(phongrast_pick PUBLIC phongrast PRIVATE TBB::tbb embree)

# Before 1.0 every minor version may change the ABI, so the soname carries
# MAJOR.MINOR (libphongrast.so.0.3); from 1.0 on it would be MAJOR alone.
foreach(lib phongrast phongrast_io phongrast_pick)
  set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endforeach()
set_target_properties(phongrast_io PROPERTIES EXPORT_NAME io)
set_target_properties(phongrast_pick PROPERTIES EXPORT_NAME pick)

# The same objects for our own tests and benchmarks, which reach the internals.
# The benchmarks take phongrast_internal alone: OpenImageIO drags in dozens of
# shared libraries (one of them, libhwy, executes rdtscp at load time, which
# valgrind cannot run), and a benchmark needs none of them.
add_library(phongrast_internal STATIC $<TARGET_OBJECTS:phongrast_core_objects> $<TARGET_OBJECTS:phongrast_pick_objects>)
target_include_directories(phongrast_internal PUBLIC ${PHONGRAST_PUBLIC_INCLUDES} ${PROJECT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR})
target_link_libraries(phongrast_internal PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
                      embree)
add_library(phongrast_internal_io STATIC $<TARGET_OBJECTS:phongrast_io_objects>
            $<TARGET_OBJECTS:phongrast_oiio_linked_objects>)
target_link_libraries(phongrast_internal_io PUBLIC phongrast_internal PkgConfig::PHONGRAST_OIIO PNG::PNG)

# The command line is a client of the public libraries only.
file(GLOB PHONGRAST_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(phongrast_cli ${PHONGRAST_CLI_SOURCES})
set_target_properties(phongrast_cli PROPERTIES OUTPUT_NAME phongrast)
target_include_directories(phongrast_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(phongrast_cli PRIVATE phongrast phongrast_io phongrast_pick phongrast_flags
                      nlohmann_json::nlohmann_json)
if(BUILD_SHARED_LIBS)
  set_target_properties(phongrast_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# `phongrast view` (src/viewer/): the window-free parts (orbit camera, event
# script, key table, session) always, and the SDL2 window when SDL2 is found
# (Debian: libsdl2-dev); without it, no_viewer.cpp makes `view` say that this
# build has no viewer. PHONGRAST_VIEWER=OFF leaves SDL2 out even where found.
option(PHONGRAST_VIEWER "Build the SDL2 window of `phongrast view` when SDL2 is found" ON)
set(PHONGRAST_SDL2_TARGET "")
if(PHONGRAST_VIEWER)
  find_package(SDL2 CONFIG QUIET)
  if(TARGET SDL2::SDL2)
    set(PHONGRAST_SDL2_TARGET SDL2::SDL2)
  else()
    pkg_check_modules(PHONGRAST_SDL2 QUIET IMPORTED_TARGET sdl2)
    if(PHONGRAST_SDL2_FOUND)
      set(PHONGRAST_SDL2_TARGET PkgConfig::PHONGRAST_SDL2)
    endif()
  endif()
endif()
file(GLOB PHONGRAST_VIEWER_LOGIC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/viewer/*.cpp)
list(FILTER PHONGRAST_VIEWER_LOGIC_SOURCES EXCLUDE REGEX "/src/viewer/(sdl_[^/]*|command_view|no_viewer)\\.cpp$")
target_sources(phongrast_cli PRIVATE ${PHONGRAST_VIEWER_LOGIC_SOURCES})
if(PHONGRAST_SDL2_TARGET)
  file(GLOB PHONGRAST_VIEWER_SDL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/viewer/sdl_*.cpp)
  target_sources(phongrast_cli PRIVATE ${PHONGRAST_VIEWER_SDL_SOURCES} ${PROJECT_SOURCE_DIR}/src/viewer/command_view.cpp)
  target_link_libraries(phongrast_cli PRIVATE ${PHONGRAST_SDL2_TARGET})
  message(STATUS "phongrast view: with the SDL2 window")
else()
  target_sources(phongrast_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/viewer/no_viewer.cpp)
  message(STATUS "phongrast view: SDL2 not found (or PHONGRAST_VIEWER=OFF), the command will say this build has no viewer")
endif()

if(PHONGRAST_INSTALL)
  include(cmake/install.cmake)
endif()

if(PHONGRAST_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB PHONGRAST_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  add_executable(phongrast_tests ${PHONGRAST_TEST_SOURCES})
  target_link_libraries(phongrast_tests PRIVATE phongrast_internal_io phongrast_flags GTest::gtest_main)
  # The viewer's window-free parts are tested without a window.
  target_sources(phongrast_tests PRIVATE ${PHONGRAST_VIEWER_LOGIC_SOURCES} ${PROJECT_SOURCE_DIR}/src/cli/camera_orbit.cpp
                 ${PROJECT_SOURCE_DIR}/src/cli/load_report.cpp)
  target_compile_definitions(phongrast_tests PRIVATE
    PHONGRAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PHONGRAST_CLI_PATH="$<TARGET_FILE:phongrast_cli>"
    PHONGRAST_CLI_HAS_VIEWER=$<BOOL:${PHONGRAST_SDL2_TARGET}>
    PHONGRAST_SHARED_BUILD=$<BOOL:${BUILD_SHARED_LIBS}>
    PHONGRAST_IO_LIBRARY="$<TARGET_FILE:phongrast_io>"
    PHONGRAST_SOVERSION="${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
  add_dependencies(phongrast_tests phongrast_cli)
  # A GTEST_SKIP (e.g. an instruction set this CPU lacks) shows as skipped in
  # ctest, never as a silent pass.
  gtest_discover_tests(phongrast_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  # The C API's header through a C compiler (warnings are errors: they would
  # be every C embedder's), linked as a C program links the libraries.
  add_executable(phongrast_c_api_c ${PROJECT_SOURCE_DIR}/tests/c/c_api_compiles.c)
  set_target_properties(phongrast_c_api_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(phongrast_c_api_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(phongrast_c_api_c PRIVATE phongrast phongrast_pick)
  add_test(NAME CApi.CompilesAsC11AndRuns COMMAND phongrast_c_api_c)
  # The install as an embedder meets it: the tree, both examples/ built
  # against the package with CMake (and embed_c with pkg-config), a parent
  # project taking phongrast by add_subdirectory. A minute or so of compiling.
  if(PHONGRAST_INSTALL)
    add_test(NAME Install.ExamplesBuildAgainstThePackage
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/check_install.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(Install.ExamplesBuildAgainstThePackage PROPERTIES TIMEOUT 900)
  endif()
  # The kernels keep their prefetches (tests/codegen/check_prefetches.sh).
  add_test(NAME Codegen.KernelsKeepTheirPrefetches
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/codegen/check_prefetches.sh
                   $<TARGET_OBJECTS:phongrast_core_objects>)
  set_tests_properties(Codegen.KernelsKeepTheirPrefetches PROPERTIES SKIP_RETURN_CODE 77)
  # scripts/plot_bench.py on checked-in benchmark output; skipped (77)
  # without Debian's matplotlib.
  add_test(NAME Plots.ChartsFromBenchmarkJson COMMAND bash ${PROJECT_SOURCE_DIR}/tests/plots/check_plots.sh)
  set_tests_properties(Plots.ChartsFromBenchmarkJson PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

if(PHONGRAST_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB PHONGRAST_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  list(FILTER PHONGRAST_BENCH_SOURCES EXCLUDE REGEX "/bench/osmesa_")
  if(PHONGRAST_BENCH_SOURCES)
    add_executable(phongrast_bench ${PHONGRAST_BENCH_SOURCES})
    # main() comes from benchmark_main: no bench file defines one.
    target_link_libraries(phongrast_bench PRIVATE phongrast_internal phongrast_flags benchmark::benchmark
                          benchmark::benchmark_main)
  endif()
  # Mesa llvmpipe comparison, only where Debian's OSMesa is installed.
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  file(GLOB PHONGRAST_OSMESA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/osmesa_*.cpp)
  if(OSMESA_FOUND AND PHONGRAST_OSMESA_SOURCES)
    add_executable(phongrast_bench_llvmpipe ${PHONGRAST_OSMESA_SOURCES})
    target_link_libraries(phongrast_bench_llvmpipe PRIVATE phongrast_internal_io phongrast_flags PkgConfig::OSMESA)
  endif()
endif()

# phongrast::mpi and phongrast-mpi, where MPI is found.
include(cmake/mpi.cmake)

# ---- clang and the fuzz harnesses --------------------------------------------
# clang does not know GCC's -Wmaybe-uninitialized, which two AVX-512 files
# silence by pragma (GCC bug 105593); it would warn about the pragma.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(phongrast_flags INTERFACE -Wno-unknown-warning-option)
endif()
# PHONGRAST_FUZZ: the libFuzzer harnesses of tests/fuzz/ (README there;
# scripts/fuzz.sh builds them in build-fuzz/ and runs them). libFuzzer is
# clang's. The library's sources are compiled into phongrast_fuzz_lib again,
# with the harnesses' sanitizers and coverage, so that findings inside the
# library are seen and guided towards.
option(PHONGRAST_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(PHONGRAST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHONGRAST_FUZZ needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14")
  endif()
  set(PHONGRAST_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_library(phongrast_fuzz_lib STATIC ${PHONGRAST_SOURCES})
  target_compile_options(phongrast_fuzz_lib PRIVATE ${PHONGRAST_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
  # The hot paths' checks too: a finding the sanitizers cannot see (a gather
  # through a bad index) aborts with the check's message.
  target_compile_definitions(phongrast_fuzz_lib PUBLIC PHONGRAST_DCHECKS=1)
  target_include_directories(phongrast_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
                             ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(phongrast_fuzz_lib PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
                        phongrast_flags)
  file(GLOB PHONGRAST_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
  foreach(source ${PHONGRAST_FUZZ_SOURCES})
    get_filename_component(target ${source} NAME_WE)
    add_executable(${target} ${source})
    target_compile_options(${target} PRIVATE ${PHONGRAST_FUZZ_FLAGS} -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE phongrast_fuzz_lib)
  endforeach()
endif()
