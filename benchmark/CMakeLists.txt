# Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Benchmarks: built by default (so they keep compiling), never run by ctest.  Run them by hand:
#   build/bin/benchmark_vertex_angle_sums [mesh...]
# Each includes "benchmark_harness.h" (median time, peak RSS, comparison table).

function(smgd_add_benchmark name)
  smgd_add_program(${name} ${ARGN})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
endfunction()

smgd_add_benchmark(benchmark_vertex_angle_sums benchmark_vertex_angle_sums.cpp)

# exact geodesic distances against CGAL's Surface_mesh_shortest_path
smgd_add_benchmark(benchmark_exact_geodesic benchmark_exact_geodesic.cpp)

# --- add further benchmarks here ----------------------------------------------------------------

# geodesic Voronoi labelling + Delaunay dual + validity, 600 to 10,000 samples
smgd_add_benchmark(benchmark_geodesic_Delaunay benchmark_geodesic_Delaunay.cpp)

# isotropic simplification: the paper's Table I, and quality against CGAL's remeshing/simplification
smgd_add_benchmark(benchmark_isotropic_simplification benchmark_isotropic_simplification.cpp)
