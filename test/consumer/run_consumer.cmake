# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# cmake -DMODE=package|subdirectory -DSOURCE_DIR=<package source> -DBINARY_DIR=<package build>
#       -DWORK_DIR=<scratch dir> -DGENERATOR=<generator> -DCXX_COMPILER=<compiler> -P <this>
#
# package:      installs the package from BINARY_DIR into WORK_DIR/install, then configures,
#               builds and runs test/consumer against it with find_package().
# subdirectory: configures, builds and runs test/consumer with add_subdirectory(SOURCE_DIR).

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${result}): ${command}\n${output}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/install")
set(build "${WORK_DIR}/build")

set(configure_args -S "${SOURCE_DIR}/test/consumer" -B "${build}" -G "${GENERATOR}"
                   -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
                   -DSMGD_CONSUMER_MODE=${MODE})
if(MODE STREQUAL "package")
  run("${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${prefix}")
  foreach(file include/CGAL/Surface_mesh_geodesic_Delaunay.h
               include/CGAL/Surface_mesh_geodesic_Delaunay/parameters.h
               share/cmake/CGAL_Surface_mesh_geodesic_Delaunay/CGAL_Surface_mesh_geodesic_DelaunayConfig.cmake)
    if(NOT EXISTS "${prefix}/${file}")
      message(FATAL_ERROR "the install did not create ${prefix}/${file}")
    endif()
  endforeach()
  if(EXISTS "${prefix}/include/smgd_support")
    message(FATAL_ERROR "the test helpers must not be installed")
  endif()
  list(APPEND configure_args -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
elseif(MODE STREQUAL "subdirectory")
  list(APPEND configure_args -DSMGD_SOURCE_DIR=${SOURCE_DIR})
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()

run("${CMAKE_COMMAND}" ${configure_args})
if(MODE STREQUAL "package")
  # the package must come from the install, not from the source or build tree
  string(FIND "${output}" "package config in ${prefix}/" position)
  if(position EQUAL -1)
    message(FATAL_ERROR "the consumer did not use the installed package config:\n${output}")
  endif()
else()
  # as a subproject, the package defines no tests, examples or benchmarks of its own
  if(EXISTS "${build}/smgd/test" OR EXISTS "${build}/smgd/examples")
    message(FATAL_ERROR "add_subdirectory() configured the package's own programs")
  endif()
endif()
run("${CMAKE_COMMAND}" --build "${build}")

find_program(consumer smgd_consumer PATHS "${build}" "${build}/bin" NO_DEFAULT_PATH)
if(NOT consumer)
  message(FATAL_ERROR "no smgd_consumer executable in ${build}")
endif()
run("${consumer}")
message(STATUS "${MODE}: ${output}")
if(NOT output MATCHES "total curvature / pi = 4")
  message(FATAL_ERROR "unexpected consumer output: ${output}")
endif()
