# phongrast::mpi — sort-last rendering over MPI (include/phongrast/mpi_render.h,
# src/mpi/) — and the phongrast-mpi command (src/mpi_cli/), built only where
# find_package(MPI COMPONENTS CXX) finds MPI (Debian: libopenmpi-dev
# openmpi-bin, which scripts/setup_deps.sh installs). PHONGRAST_MPI=OFF leaves
# them out even where found. The library is a client of phongrast's public
# API only. Its tests run under mpirun with 1 to 4 ranks; Open MPI needs
# --oversubscribe for more ranks than cores, and OMPI_ALLOW_RUN_AS_ROOT* when
# CI runs as root.
option(PHONGRAST_MPI "Build phongrast::mpi and phongrast-mpi when MPI is found" ON)
if(NOT PHONGRAST_MPI)
  return()
endif()
find_package(MPI COMPONENTS CXX QUIET)
if(NOT MPI_CXX_FOUND)
  message(STATUS "phongrast::mpi: MPI not found (Debian: libopenmpi-dev openmpi-bin), not built")
  return()
endif()
execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE PHONGRAST_MPIEXEC_VERSION ERROR_QUIET)
string(REGEX MATCH "[^\n]*" PHONGRAST_MPIEXEC_VERSION "${PHONGRAST_MPIEXEC_VERSION}")
message(STATUS "phongrast::mpi: MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE}: ${PHONGRAST_MPIEXEC_VERSION}")

file(GLOB PHONGRAST_MPI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/mpi/*.cpp)
add_library(phongrast_mpi ${PHONGRAST_MPI_SOURCES})
add_library(phongrast::mpi ALIAS phongrast_mpi)
target_include_directories(phongrast_mpi PUBLIC ${PHONGRAST_PUBLIC_INCLUDES} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(phongrast_mpi PUBLIC phongrast MPI::MPI_CXX PRIVATE phongrast_flags)
set_target_properties(phongrast_mpi PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                      EXPORT_NAME mpi VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# mpirun as CMake found it, with --oversubscribe for Open MPI (tests start
# more ranks than a CI machine has cores).
set(PHONGRAST_MPIEXEC ${MPIEXEC_EXECUTABLE} ${MPIEXEC_PREFLAGS})
if(PHONGRAST_MPIEXEC_VERSION MATCHES "Open MPI|OpenRTE")
  list(APPEND PHONGRAST_MPIEXEC --oversubscribe)
endif()
set(PHONGRAST_MPI_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1)

if(PHONGRAST_TESTS)
  add_executable(phongrast_mpi_check ${PROJECT_SOURCE_DIR}/tests/mpi/check_exactness.cpp)
  target_link_libraries(phongrast_mpi_check PRIVATE phongrast_mpi phongrast_flags)
  foreach(ranks 1 2 3 4)
    add_test(NAME Mpi.SameBytesAsOneProcess.np${ranks}
             COMMAND ${PHONGRAST_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:phongrast_mpi_check>
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(Mpi.SameBytesAsOneProcess.np${ranks} PROPERTIES TIMEOUT 300
                         ENVIRONMENT "${PHONGRAST_MPI_TEST_ENV}")
  endforeach()
endif()
