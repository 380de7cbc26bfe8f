# Install rules: the libraries, the public headers, the command line, a CMake
# package (find_package(phongrast CONFIG)) and pkg-config files.
#
#   cmake --install build --prefix P
#   find_package(phongrast CONFIG REQUIRED)   # with CMAKE_PREFIX_PATH=P
#   target_link_libraries(app PRIVATE phongrast::phongrast)   # + phongrast::io, phongrast::pick
#   find_package(phongrast CONFIG REQUIRED COMPONENTS mpi)    # phongrast::mpi, where MPI was built
#   pkg-config --cflags --libs phongrast       # phongrast-io, phongrast-pick likewise
include(CMakePackageConfigHelpers)

set(PHONGRAST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/phongrast)

install(TARGETS phongrast phongrast_io phongrast_pick EXPORT phongrastTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS phongrast_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# OpenImageIO's writer, opened by libphongrast_io from phongrast_modules/ beside it.
if(TARGET phongrast_oiio)
  install(TARGETS phongrast_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/phongrast_modules)
endif()
# mpi_render.h is phongrast::mpi's, installed with it (cmake/mpi.cmake) where MPI is built.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/phongrast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN "mpi_render.h" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/phongrast/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/phongrast)

install(EXPORT phongrastTargets NAMESPACE phongrast:: DESTINATION ${PHONGRAST_CMAKE_DIR})
# The same targets from the build tree, without installing.
export(EXPORT phongrastTargets NAMESPACE phongrast:: FILE ${PROJECT_BINARY_DIR}/phongrastTargets.cmake)

set(PHONGRAST_STATIC_DEPENDENCIES OFF)
if(NOT BUILD_SHARED_LIBS)
  set(PHONGRAST_STATIC_DEPENDENCIES ON)
endif()
# What the C++ compiler driver links beyond the C driver's (stdc++ and m with
# GCC): a C program linking the static libraries needs it named, as the
# package config does for it (pkg-config's Libs.private likewise).
set(PHONGRAST_CXX_RUNTIME ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
if(PHONGRAST_CXX_RUNTIME AND CMAKE_C_IMPLICIT_LINK_LIBRARIES)
  list(REMOVE_ITEM PHONGRAST_CXX_RUNTIME ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/phongrastConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/phongrastConfig.cmake INSTALL_DESTINATION ${PHONGRAST_CMAKE_DIR})
# Before 1.0 a minor version may break the API: only the same MAJOR.MINOR is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/phongrastConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/phongrastConfig.cmake ${PROJECT_BINARY_DIR}/phongrastConfigVersion.cmake
        DESTINATION ${PHONGRAST_CMAKE_DIR})

# pkg-config: one file per library. A static library's own dependencies are
# its Requires.private / Libs.private (pkg-config --static). Each file finds
# its prefix from where it lies (${pcfiledir}, as the CMake package does from
# its own directory), so that `cmake --install --prefix P` and a moved tree
# give files naming P rather than the prefix configured at build time.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(PHONGRAST_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH phongrast_pc_up "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
  string(REGEX REPLACE "/$" "" phongrast_pc_up "${phongrast_pc_up}")
  set(PHONGRAST_PC_PREFIX "\${pcfiledir}/${phongrast_pc_up}")
endif()
set(PHONGRAST_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
set(PHONGRAST_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
foreach(pc phongrast phongrast-io phongrast-pick)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
