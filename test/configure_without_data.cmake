# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# cmake -DSOURCE_DIR=<package source> -DWORK_DIR=<scratch dir> -DGENERATOR=<g> -DCXX_COMPILER=<c> -P <this>
#
# Configures the whole project with a data tarball that does not exist: configuring must still
# succeed, and say which Debian package provides the data.

file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
                        -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
                        -DSMGD_DATA_TARBALL=${WORK_DIR}/no/such/data.tar.gz
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "configuring without the data set failed:\n${output}")
endif()
if(NOT output MATCHES "libcgal-demo")
  message(FATAL_ERROR "configuring without the data set did not name libcgal-demo:\n${output}")
endif()
if(EXISTS "${WORK_DIR}/data/meshes")
  message(FATAL_ERROR "${WORK_DIR}/data/meshes exists although there was no tarball")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "configuring without the data set succeeds and names libcgal-demo")
