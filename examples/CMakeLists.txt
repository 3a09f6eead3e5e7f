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

# the manual's examples, one per task (each runs on CGAL's elephant by default; see doc/examples.txt)
set(SMGD_MANUAL_EXAMPLES
    single_source_distances_example       # distances from one vertex
    multiple_sources_example              # many sources, nearest-source labels, a shortest path
    voronoi_diagram_example               # geodesic Voronoi cells to a coloured PLY
    delaunay_triangulation_example        # geodesic Delaunay triangulation, validity and repair
    isotropic_simplification_example      # simplification with a progress visitor
    polyhedron_example                    # the same on CGAL::Polyhedron_3
    intrinsic_lengths_example)            # intrinsic input: edge lengths only
foreach(example IN LISTS SMGD_MANUAL_EXAMPLES)
  smgd_add_program(${example} ${example}.cpp)
endforeach()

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
  # every manual example with its default arguments (a few seconds each), in build/examples
  set(SMGD_EXAMPLE_OUTPUT_single_source_distances_example "farthest vertex from 0: [0-9]+ at distance")
  set(SMGD_EXAMPLE_OUTPUT_multiple_sources_example "its shortest path has [0-9]+ points")
  set(SMGD_EXAMPLE_OUTPUT_voronoi_diagram_example "50 Voronoi cells written to voronoi.ply")
  set(SMGD_EXAMPLE_OUTPUT_delaunay_triangulation_example "valid: yes")
  set(SMGD_EXAMPLE_OUTPUT_isotropic_simplification_example "output: [0-9]+ vertices.*, valid,")
  set(SMGD_EXAMPLE_OUTPUT_polyhedron_example "simplified: [0-9]+ vertices, [0-9]+ faces, valid")
  set(SMGD_EXAMPLE_OUTPUT_intrinsic_lengths_example "from lengths: 0[^.0-9e].*closed mesh\\): -4")
  foreach(example IN LISTS SMGD_MANUAL_EXAMPLES)
    string(REGEX REPLACE "_example$" "" test_name "${example}")
    add_test(NAME example.${test_name} COMMAND ${example} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(example.${test_name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${SMGD_EXAMPLE_OUTPUT_${example}}"
                         TIMEOUT 120
                         LABELS "example")
  endforeach()
endif()

# geodesic Voronoi diagram and Delaunay triangulation of vertex samples from the command line
smgd_add_program(geodesic_delaunay geodesic_delaunay.cpp)
