# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Example programs (build/bin/<name>), each with smgd_add_program(<name> <source>...).
# `cmake --build build --target demo` runs the most complete program of the project on
# CGAL's bunny00; point it at a newer program when one exists.

smgd_add_program(mesh_info mesh_info.cpp)

# exact geodesic distances and nearest sources from the command line
smgd_add_program(geodesic_distances geodesic_distances.cpp)

# the API of the exact geodesics, for the user manual
smgd_add_program(exact_geodesic_distances_example exact_geodesic_distances_example.cpp)

# isotropic simplification by evolving the geodesic Delaunay triangulation, from the command line
smgd_add_program(isotropic_simplification isotropic_simplification.cpp)

# --- add further examples here ------------------------------------------------------------------

set(SMGD_DEMO_MESH "${SMGD_DATA_DIR}/meshes/bunny00.off")
add_custom_target(demo
                  COMMAND mesh_info "${SMGD_DEMO_MESH}"
                  COMMAND isotropic_simplification "${SMGD_DEMO_MESH}" "${CMAKE_BINARY_DIR}/bunny00_2000.off"
                          --vertices 2000 --seed 1
                  COMMAND mesh_info "${CMAKE_BINARY_DIR}/bunny00_2000.off"
                  DEPENDS mesh_info isotropic_simplification
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
                  COMMENT "demo: simplify ${SMGD_DEMO_MESH} to 2000 vertices by evolving its geodesic Delaunay triangulation"
                  USES_TERMINAL
                  VERBATIM)

if(SMGD_BUILD_TESTS)
  add_test(NAME example.exact_geodesic_distances COMMAND exact_geodesic_distances_example elephant)
  set_tests_properties(example.exact_geodesic_distances PROPERTIES
                       PASS_REGULAR_EXPRESSION "path from vertex 0: [0-9]+ points"
                       LABELS "example")
  add_test(NAME example.mesh_info COMMAND mesh_info bunny00)
  set_tests_properties(example.mesh_info PROPERTIES
                       PASS_REGULAR_EXPRESSION "genus +0.*Gauss-Bonnet"
                       LABELS "example")
endif()

# geodesic Voronoi diagram and Delaunay triangulation of vertex samples from the command line
smgd_add_program(geodesic_delaunay geodesic_delaunay.cpp)
