# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# `cmake --build build --target figures` draws the README's and the manual's figures into
# doc/fig of the source tree (make_figures, not built by default; needs zlib and CGAL's data).

find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  smgd_add_program(make_figures make_figures.cpp)
  set_target_properties(make_figures PROPERTIES EXCLUDE_FROM_ALL TRUE)
  target_link_libraries(make_figures PRIVATE ZLIB::ZLIB)
  target_include_directories(make_figures PRIVATE "${PROJECT_SOURCE_DIR}/benchmark")   # mesh_quality.h
  add_custom_target(figures
                    COMMAND make_figures "${PROJECT_SOURCE_DIR}/doc/fig"
                    DEPENDS make_figures
                    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
                    COMMENT "figures: drawing doc/fig/*.png from CGAL's meshes"
                    USES_TERMINAL
                    VERBATIM)
else()
  add_custom_target(figures
                    COMMAND "${CMAKE_COMMAND}" -E echo "figures: zlib was not found; install it with: apt-get install zlib1g-dev"
                    COMMAND "${CMAKE_COMMAND}" -E false
                    VERBATIM)
endif()
