# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Extracts CGAL's data set (Debian package libcgal-demo) into ${CMAKE_BINARY_DIR}/data at
# configure time, so that e.g. ${CMAKE_BINARY_DIR}/data/meshes/bunny00.off exists.  The meshes
# are never committed.  A missing tarball is not an error: configuring succeeds with a warning,
# and the programs that need a mesh fail with a message naming the package.
#
# Sets SMGD_DATA_DIR (the directory) and SMGD_DATA_FOUND (ON when the meshes are there).

set(SMGD_DATA_TARBALL "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set, installed by the Debian package libcgal-demo")
set(SMGD_DATA_DIR "${CMAKE_BINARY_DIR}/data")
set(SMGD_DATA_FOUND OFF)

set(_smgd_stamp "${SMGD_DATA_DIR}/.extracted-from")
if(EXISTS "${SMGD_DATA_TARBALL}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${SMGD_DATA_TARBALL}")
  file(TIMESTAMP "${SMGD_DATA_TARBALL}" _smgd_time UTC)
  file(SIZE "${SMGD_DATA_TARBALL}" _smgd_size)
  set(_smgd_wanted "${SMGD_DATA_TARBALL} ${_smgd_time} ${_smgd_size}")
  set(_smgd_have "")
  if(EXISTS "${_smgd_stamp}")
    file(READ "${_smgd_stamp}" _smgd_have)
  endif()
  if(NOT _smgd_have STREQUAL _smgd_wanted OR NOT EXISTS "${SMGD_DATA_DIR}/meshes")
    message(STATUS "Extracting CGAL's data set ${SMGD_DATA_TARBALL} into ${SMGD_DATA_DIR}")
    file(REMOVE_RECURSE "${SMGD_DATA_DIR}")
    # the tarball's entries all start with data/
    file(ARCHIVE_EXTRACT INPUT "${SMGD_DATA_TARBALL}" DESTINATION "${CMAKE_BINARY_DIR}")
    if(EXISTS "${SMGD_DATA_DIR}/meshes")
      file(WRITE "${_smgd_stamp}" "${_smgd_wanted}")
    endif()
  endif()
  if(EXISTS "${SMGD_DATA_DIR}/meshes")
    set(SMGD_DATA_FOUND ON)
    message(STATUS "CGAL's data set: ${SMGD_DATA_DIR}")
  else()
    message(WARNING "${SMGD_DATA_TARBALL} did not contain data/meshes: CGAL's meshes are missing "
                    "from ${SMGD_DATA_DIR}. Reinstall the Debian package libcgal-demo "
                    "(apt-get install --reinstall libcgal-demo) and re-run cmake.")
  endif()
else()
  message(WARNING "CGAL's data set was not found at ${SMGD_DATA_TARBALL}, so ${SMGD_DATA_DIR} "
                  "has no meshes: the tests, the benchmarks and the demo target need them. "
                  "Install the Debian package libcgal-demo (bash scripts/install_dependencies.sh, "
                  "or as root: apt-get install libcgal-demo) and re-run cmake.")
endif()
unset(_smgd_stamp)
unset(_smgd_time)
unset(_smgd_size)
unset(_smgd_wanted)
unset(_smgd_have)
