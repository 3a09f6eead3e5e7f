// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geodesic distances: from one vertex with the free function, then from
// several sources (a vertex and a point inside a face) with the class, with
// nearest-source labels, a point query and a traced shortest path.
//
//   exact_geodesic_distances_example [mesh]     (default: CGAL's elephant)

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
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

  // 1. Distances from one vertex, into a property map of the mesh.
  auto distance = mesh.add_property_map<vertex_descriptor, double>("v:distance", 0.).first;
  const vertex_descriptor source = *vertices(mesh).begin();
  SMGD::exact_geodesic_distances(mesh, distance, source);
  double farthest = 0;
  for(vertex_descriptor v : vertices(mesh)) farthest = std::max(farthest, distance[v]);
  std::cout << "farthest vertex from vertex 0: " << farthest << "\n";

  // 2. Several sources: a vertex and a point inside a face (barycentric weights
  //    of source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f))))
  SMGD::Exact_geodesic_distances_3<Mesh> geodesics(mesh);
  geodesics.add_source(vertex_descriptor(100));
  const Mesh::Face_index f(500);
  geodesics.add_source(SMGD::Exact_geodesic_distances_3<Mesh>::Face_location(f, {{0.2, 0.3, 0.5}}));

  std::size_t nearer_to_face_point = 0;
  for(vertex_descriptor v : vertices(mesh))
    nearer_to_face_point += geodesics.nearest_source(v) == 1 ? 1 : 0;
  std::cout << nearer_to_face_point << " of " << num_vertices(mesh)
            << " vertices are nearer to the face point than to vertex 100\n";

  // 3. A point query and the shortest path from a vertex back to its nearest source.
  const auto at = geodesics.distance_and_nearest_source(
    SMGD::Exact_geodesic_distances_3<Mesh>::Face_location(Mesh::Face_index(0), {{1. / 3, 1. / 3, 1. / 3}}));
  std::cout << "centre of face 0: distance " << at.first << " to source " << at.second << "\n";

  std::vector<K::Point_3> path;
  geodesics.shortest_path_points(vertex_descriptor(0), std::back_inserter(path));
  double length = 0;
  for(std::size_t i = 1; i < path.size(); ++i) length += std::sqrt(CGAL::squared_distance(path[i - 1], path[i]));
  std::cout << "path from vertex 0: " << path.size() << " points, length " << length
            << " (distance " << geodesics.distance(vertex_descriptor(0)) << ")\n";
  return EXIT_SUCCESS;
}
