// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geodesic distances from one vertex to every vertex of a mesh, with the free function
// exact_geodesic_distances().  Prints the farthest vertex and a histogram of the distances.
//
//   single_source_distances_example [mesh] [vertex]     (default: CGAL's elephant, vertex 0)

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include <smgd_support/data.h>   // finds CGAL's meshes by name (not installed; use your own reader)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

int main(int argc, char** argv)
{
  Mesh mesh;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const vertex_descriptor source(argc > 2 ? std::stoul(argv[2]) : 0u);
  if(!mesh.is_valid(source)) {
    std::cerr << "no vertex " << std::size_t(source) << "\n";
    return EXIT_FAILURE;
  }

  // The distances go to any writable property map keyed by vertex; here one of the mesh.
  Mesh::Property_map<vertex_descriptor, double> distance =
    mesh.add_property_map<vertex_descriptor, double>("v:geodesic_distance", 0.).first;
  SMGD::exact_geodesic_distances(mesh, distance, source);

  // Unreachable vertices (other connected components) get +infinity.
  vertex_descriptor farthest = source;
  for(vertex_descriptor v : vertices(mesh))
    if(distance[v] != std::numeric_limits<double>::infinity() && distance[v] > distance[farthest]) farthest = v;
  std::cout << "farthest vertex from " << std::size_t(source) << ": " << std::size_t(farthest)
            << " at distance " << distance[farthest] << "\n";

  // A coarse histogram: how many vertices in each tenth of the largest distance.
  std::size_t bins[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for(vertex_descriptor v : vertices(mesh))
    if(distance[v] <= distance[farthest])
      ++bins[(std::min)(std::size_t(9), std::size_t(10 * distance[v] / distance[farthest]))];
  for(int i = 0; i < 10; ++i) std::cout << "  [" << i << "/10, " << i + 1 << "/10): " << bins[i] << " vertices\n";
  return EXIT_SUCCESS;
}
