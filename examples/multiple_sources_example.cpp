// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Many sources at once: one exact propagation gives every vertex its distance to the nearest
// source and the index of that source (a label); then the class Exact_geodesic_distances_3
// traces the shortest path from a vertex back to its nearest source.
//
//   multiple_sources_example [mesh] [number of sources]     (default: CGAL's elephant, 20)

#include <CGAL/Surface_mesh_geodesic_Delaunay/Exact_geodesic_distances_3.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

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
  const std::size_t n = argc > 2 ? std::stoul(argv[2]) : 20;
  if(n == 0 || n > num_vertices(mesh)) {
    std::cerr << "the number of sources must be between 1 and " << num_vertices(mesh) << "\n";
    return EXIT_FAILURE;
  }

  // Sources: every k-th vertex.  A source is identified by its position in this range.
  std::vector<vertex_descriptor> sources;
  for(std::size_t i = 0; i < n; ++i) sources.push_back(vertex_descriptor(i * (num_vertices(mesh) / n)));

  // One call: distances, and per vertex the index of its nearest source (named parameter
  // nearest_source_map).  std::vector indexed by vertex index serves as property map.
  std::vector<double> distance(num_vertices(mesh));
  std::vector<std::size_t> label(num_vertices(mesh));
  SMGD::exact_geodesic_distances(mesh, CGAL::make_property_map(distance), sources,
                                 SMGD::parameters::nearest_source_map(CGAL::make_property_map(label)));

  std::vector<std::size_t> cell_size(n, 0);
  for(vertex_descriptor v : vertices(mesh)) ++cell_size[label[v]];
  std::cout << "vertices nearest to each source:";
  for(std::size_t s = 0; s < n; ++s) std::cout << " " << cell_size[s];
  std::cout << "\n";

  // The class keeps the propagation for queries: the shortest path from the vertex farthest
  // from all sources back to its nearest source, as 3D points (a polyline on the surface).
  SMGD::Exact_geodesic_distances_3<Mesh> geodesics(mesh);
  geodesics.add_sources(sources);
  vertex_descriptor far = sources.front();
  for(vertex_descriptor v : vertices(mesh))
    if(geodesics.distance(v) > geodesics.distance(far)) far = v;
  std::vector<K::Point_3> path;
  geodesics.shortest_path_points(far, std::back_inserter(path));
  double length = 0;
  for(std::size_t i = 1; i < path.size(); ++i) length += std::sqrt(CGAL::squared_distance(path[i - 1], path[i]));
  std::cout << "vertex " << std::size_t(far) << " is farthest from the sources: distance "
            << geodesics.distance(far) << " to source " << geodesics.nearest_source(far) << "\n"
            << "its shortest path has " << path.size() << " points and length " << length << "\n";
  return EXIT_SUCCESS;
}
