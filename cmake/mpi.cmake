# phongrast::mpi — sort-last rendering over MPI (include/phongrast/mpi_render.h,
# src/mpi/) — and the phongrast-mpi command (src/mpi_cli/), built only where
# find_package(MPI COMPONENTS CXX) finds MPI (Debian: libopenmpi-dev
# openmpi-bin, which scripts/setup_deps.sh installs). PHONGRAST_MPI=OFF leaves
# them out even where found. The library is a client of phongrast's public
# API only. Its tests run under mpirun with 1 to 4 ranks; Open MPI needs
# --oversubscribe for more ranks than cores, and OMPI_ALLOW_RUN_AS_ROOT* when
# CI runs as root.
option(PHONGRAST_MPI "Build phongrast::mpi and phongrast-mpi when MPI is found" ON)
# Whether they were built, for tests/install/check_install.sh (which reads the cache).
set(PHONGRAST_MPI_BUILT OFF CACHE INTERNAL "phongrast::mpi built")
if(NOT PHONGRAST_MPI)
  return()
endif()
find_package(MPI COMPONENTS CXX QUIET)
if(NOT MPI_CXX_FOUND)
  message(STATUS "phongrast::mpi: MPI not found (Debian: libopenmpi-dev openmpi-bin), not built")
  return()
endif()
set(PHONGRAST_MPI_BUILT ON CACHE INTERNAL "phongrast::mpi built")
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE PHONGRAST_MPIEXEC_VERSION ERROR_QUIET)
string(REGEX MATCH "[^\n]*" PHONGRAST_MPIEXEC_VERSION "${PHONGRAST_MPIEXEC_VERSION}")
message(STATUS "phongrast::mpi: MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE}: ${PHONGRAST_MPIEXEC_VERSION}")

file(GLOB PHONGRAST_MPI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/mpi/*.cpp)
add_library(phongrast_mpi ${PHONGRAST_MPI_SOURCES})
add_library(phongrast::mpi ALIAS phongrast_mpi)
target_include_directories(phongrast_mpi PUBLIC ${PHONGRAST_PUBLIC_INCLUDES} PRIVATE ${PROJECT_SOURCE_DIR}/src)
# (phongrast_flags at build time only: a static phongrast_mpi is exported without it.)
target_link_libraries(phongrast_mpi PUBLIC phongrast MPI::MPI_CXX PRIVATE TBB::tbb $<BUILD_INTERFACE:phongrast_flags>)
set_target_properties(phongrast_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                      EXPORT_NAME mpi VERSION ${PROJECT_VERSION}
                      # libphongrast beside it: a program that calls only
                      # phongrast::mpi may link libphongrast as-needed away.
                      INSTALL_RPATH "$ORIGIN"
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# phongrast-mpi, an executable of its own rather than `phongrast render
# --mpi`: the everyday command then neither links libmpi nor needs mpirun,
# and the options it shares with render are parsed by the same code.
file(GLOB PHONGRAST_MPI_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/mpi_cli/*.cpp)
add_executable(phongrast_mpi_cli ${PHONGRAST_MPI_CLI_SOURCES} ${PROJECT_SOURCE_DIR}/src/cli/arguments.cpp
               ${PROJECT_SOURCE_DIR}/src/cli/render_outputs.cpp ${PROJECT_SOURCE_DIR}/src/cli/frame_pattern.cpp)
set_target_properties(phongrast_mpi_cli PROPERTIES OUTPUT_NAME phongrast-mpi)
target_include_directories(phongrast_mpi_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(phongrast_mpi_cli PRIVATE phongrast_mpi phongrast_io phongrast_flags)
set_target_properties(phongrast_mpi_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Installed beside the rest (cmake/install.cmake), in an export set of its
# own: the package's mpi component (find_package(phongrast COMPONENTS mpi))
# loads it after find_dependency(MPI), so an embedder without MPI can still
# use the package. mpi_render.h is installed only here: it includes <mpi.h>.
if(PHONGRAST_INSTALL)
  install(TARGETS phongrast_mpi EXPORT phongrastMpiTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS phongrast_mpi_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/include/phongrast/mpi_render.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/phongrast)
  # (No build-tree export: there phongrast_flags, a build-only link, would
  # have to be exported too.)
  install(EXPORT phongrastMpiTargets NAMESPACE phongrast:: DESTINATION ${PHONGRAST_CMAKE_DIR})
endif()

# mpirun as CMake found it, with --oversubscribe for Open MPI (tests start
# more ranks than a CI machine has cores).
set(PHONGRAST_MPIEXEC ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
if(PHONGRAST_MPIEXEC_VERSION MATCHES "Open MPI|OpenRTE")
  list(APPEND PHONGRAST_MPIEXEC --oversubscribe)
  # The exactness cases that merge on several threads need the ranks unbound
  # (Open MPI binds each to one core when there are few).
  set(PHONGRAST_MPIEXEC_UNBOUND --bind-to none)
endif()
set(PHONGRAST_MPI_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

if(PHONGRAST_TESTS)
  add_executable(phongrast_mpi_check ${PROJECT_SOURCE_DIR}/tests/mpi/check_exactness.cpp)
  target_link_libraries(phongrast_mpi_check PRIVATE phongrast_mpi phongrast_flags)
  foreach(ranks 1 2 3 4)
    add_test(NAME Mpi.SameBytesAsOneProcess.np${ranks}
             COMMAND ${PHONGRAST_MPIEXEC} ${PHONGRAST_MPIEXEC_UNBOUND} ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:phongrast_mpi_check>
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(Mpi.SameBytesAsOneProcess.np${ranks} PROPERTIES TIMEOUT 300
                         ENVIRONMENT "${PHONGRAST_MPI_TEST_ENV}")
  endforeach()
  # Image files hold the time they were written: the CLI test compares
  # their pixels (same_pixels), and PNGs as bytes too.
  add_executable(phongrast_same_pixels ${PROJECT_SOURCE_DIR}/tests/mpi/same_pixels.cpp)
  target_link_libraries(phongrast_same_pixels PRIVATE PkgConfig::PHONGRAST_OIIO)
  add_test(NAME Mpi.CommandLine
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/check_mpi_cli.sh $<TARGET_FILE:phongrast_mpi_cli>
                   $<TARGET_FILE:phongrast_cli> $<TARGET_FILE:phongrast_same_pixels> ${PROJECT_SOURCE_DIR}
                   ${PHONGRAST_MPIEXEC})
  set_tests_properties(Mpi.CommandLine PROPERTIES TIMEOUT 300 ENVIRONMENT "${PHONGRAST_MPI_TEST_ENV}")
endif()

if(PHONGRAST_BENCH)
  add_executable(phongrast_bench_mpi ${PROJECT_SOURCE_DIR}/bench/mpi/composite_timing.cpp)
  target_link_libraries(phongrast_bench_mpi PRIVATE phongrast_mpi phongrast_flags)
endif()
