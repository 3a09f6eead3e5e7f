// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Intrinsic input: exact geodesics from the connectivity and the edge lengths alone, with the
// named parameter edge_length_map.  Geodesic distances depend only on the edge lengths, so a
// mesh whose vertex positions are unknown (or meaningless) works as well.  To show it, the
// example keeps the lengths of a real mesh, then moves every vertex to the origin.
//
//   intrinsic_lengths_example [mesh]     (default: CGAL's elephant)

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>
#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>

#include <smgd_support/data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Edge_index edge_descriptor;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace GP = CGAL::Surface_mesh_geodesic_Delaunay::parameters;

int main(int argc, char** argv)
{
  Mesh mesh;
  try {
    smgd_support::read_mesh(argc > 1 ? argv[1] : "elephant", mesh);
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return EXIT_FAILURE;
  }
  const vertex_descriptor first = *vertices(mesh).begin();

  // Reference: distances from the vertex positions.
  std::vector<double> from_points(num_vertices(mesh));
  SMGD::exact_geodesic_distances(mesh, CGAL::make_property_map(from_points), first);

  // The intrinsic data: one length per edge, in a property map keyed by edge.  Any readable
  // property map works (lengths read from a file, a metric of a parametrisation, ...).
  Mesh::Property_map<edge_descriptor, double> length =
    mesh.add_property_map<edge_descriptor, double>("e:length", 0.).first;
  for(edge_descriptor e : edges(mesh))
    length[e] = std::sqrt(CGAL::squared_distance(mesh.point(source(halfedge(e, mesh), mesh)),
                                                 mesh.point(target(halfedge(e, mesh), mesh))));
  for(vertex_descriptor v : vertices(mesh)) mesh.point(v) = K::Point_3(0, 0, 0);   // forget the embedding

  // Distances and angle sums from the lengths alone.
  std::vector<double> from_lengths(num_vertices(mesh));
  SMGD::exact_geodesic_distances(mesh, CGAL::make_property_map(from_lengths), first, GP::edge_length_map(length));
  std::vector<double> angle_sum(num_vertices(mesh));
  SMGD::vertex_angle_sums(mesh, CGAL::make_property_map(angle_sum), GP::edge_length_map(length));

  double largest_difference = 0, curvature = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    largest_difference = (std::max)(largest_difference, std::abs(from_points[v] - from_lengths[v]));
    curvature += 2 * CGAL_PI - angle_sum[v];   // angle defect (closed mesh: no border vertex)
  }
  std::cout << "largest difference between the distances from points and from lengths: " << largest_difference
            << "\ntotal angle defect / 2 pi (Euler characteristic for a closed mesh): "
            << curvature / (2 * CGAL_PI) << "\n";
  return largest_difference == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
