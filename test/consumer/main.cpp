// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A downstream program: includes the package's convenience header and calls one function.

#include <CGAL/Surface_mesh_geodesic_Delaunay.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Mesh;

int main()
{
  Mesh mesh;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(3, 0, 0), K::Point_3(0, 2, 0),
                         K::Point_3(0, 0, 1), mesh);
  auto sums = mesh.add_property_map<Mesh::Vertex_index, double>("v:angle_sum", 0.).first;
  CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums(
    mesh, sums, CGAL::Surface_mesh_geodesic_Delaunay::parameters::vertex_point_map(mesh.points()));

  double total = 0.;
  for(Mesh::Vertex_index v : vertices(mesh))
    total += sums[v];
  // Gauss-Bonnet on a sphere: sum of (2 pi - angle sum) over the vertices is 4 pi
  const double curvature = 2. * CGAL_PI * double(num_vertices(mesh)) - total;
  std::cout << "smgd_consumer: total curvature / pi = " << curvature / CGAL_PI
#ifdef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_USE_OPENMP
            << " (OpenMP on)"
#else
            << " (OpenMP off)"
#endif
            << std::endl;
  return std::abs(curvature - 4. * CGAL_PI) < 1e-12 ? EXIT_SUCCESS : EXIT_FAILURE;
}
