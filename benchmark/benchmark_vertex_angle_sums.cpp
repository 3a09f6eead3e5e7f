// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

// benchmark_vertex_angle_sums [mesh...]
//
// Our `vertex_angle_sums()` against the straightforward CGAL equivalent: a loop over the
// halfedges summing `CGAL::approximate_angle()` (the kernel's Compute_approximate_angle_3, in
// degrees), on the same Surface_mesh, in the same process.  The harness's first real use; the
// geodesic benchmarks follow the same pattern.  SMGD_BENCHMARK_REPEATS sets the repeats
// (default 5).  A mesh that cannot be found is skipped with a message.
//
// The two agree to ~1e-14 except at corners of (nearly) degenerate triangles, where the
// reference's acos of a normalised dot product and our atan2(|u x v|, u.v) differ; the last
// leading column counts the vertices where they differ by more than 1e-9 (dragon_vrip has some).

#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>

#include "benchmark_harness.h"

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;
typedef Mesh::Vertex_index                                  vertex_descriptor;

int main(int argc, char** argv)
{
  std::vector<std::string> names(argv + 1, argv + argc);
  if(names.empty())
    names = {"bunny00", "elephant", "refined_elephant", "armadillo", "lucy", "dragon_vrip"};
  const std::size_t repeats = smgd_bench::repeats_from_environment(5);

  smgd_bench::Comparison_table table("vertex angle sums on Surface_mesh", {"vertices", "max |diff|", "> 1e-9"},
                                     "ours", "CGAL loop");
  for(const std::string& name : names)
  {
    Mesh mesh;
    try
    {
      smgd_support::read_mesh(name, mesh);
    }
    catch(const smgd_support::Missing_data_error& e)
    {
      std::cerr << "benchmark_vertex_angle_sums: skipping " << name << ": " << e.what() << "\n";
      table.add_skipped(name, "mesh not found (details above)");
      continue;
    }
    catch(const smgd_support::Mesh_read_error& e)
    {
      std::cerr << "benchmark_vertex_angle_sums: skipping " << name << ": " << e.what() << "\n";
      table.add_skipped(name, "mesh not readable as a triangle mesh (details above)");
      continue;
    }

    auto ours_map = mesh.add_property_map<vertex_descriptor, double>("v:ours", 0.).first;
    auto reference_map = mesh.add_property_map<vertex_descriptor, double>("v:reference", 0.).first;

    const smgd_bench::Measurement ours = smgd_bench::measure(
      [&] { CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums(mesh, ours_map); }, repeats);

    const smgd_bench::Measurement reference = smgd_bench::measure(
      [&] {
        for(vertex_descriptor v : vertices(mesh))
          reference_map[v] = 0.;
        for(auto h : halfedges(mesh))
        {
          if(is_border(h, mesh))
            continue;
          reference_map[target(h, mesh)] +=
            CGAL::approximate_angle(mesh.point(source(h, mesh)), mesh.point(target(h, mesh)),
                                    mesh.point(target(next(h, mesh), mesh))) * (CGAL_PI / 180.);
        }
        smgd_bench::do_not_optimize(reference_map);
      },
      repeats);

    double max_difference = 0.;
    std::size_t differing = 0;
    for(vertex_descriptor v : vertices(mesh))
    {
      const double difference = std::abs(ours_map[v] - reference_map[v]);
      max_difference = std::max(max_difference, difference);
      differing += (difference > 1e-9) ? 1 : 0;
    }
    std::ostringstream difference;
    difference << max_difference;
    table.add_row(name, {std::to_string(num_vertices(mesh)), difference.str(), std::to_string(differing)},
                  ours, reference);
  }
  table.print(std::cout);
  return EXIT_SUCCESS;
}
