# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# `cmake --build build --target doc` builds build/doc/html with doxygen; any doxygen warning
# makes it fail (WARN_AS_ERROR = FAIL_ON_WARNINGS).  The test `doc.html` does the same.

find_package(Doxygen QUIET)

if(DOXYGEN_FOUND)
  set(SMGD_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(doc
                    COMMAND "${DOXYGEN_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
                    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
                    COMMENT "Building the HTML documentation in ${CMAKE_CURRENT_BINARY_DIR}/html"
                    VERBATIM)
  if(SMGD_BUILD_TESTS)
    add_test(NAME doc.html
             COMMAND "${DOXYGEN_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
             WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(doc.html PROPERTIES FAIL_REGULAR_EXPRESSION "warning|error" LABELS "doc")
  endif()
else()
  add_custom_target(doc
                    COMMAND "${CMAKE_COMMAND}" -E echo "doc: doxygen was not found; install it with: apt-get install doxygen"
                    COMMAND "${CMAKE_COMMAND}" -E false
                    VERBATIM)
  message(STATUS "doxygen not found: the doc target only prints how to install it")
endif()
