// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

// Wrong calls that the compile-time concept checks must reject with a readable error.  Each
// SMGD_CASE_<name> macro selects one wrong call (see test/CMakeLists.txt); without a case the
// file is a valid program.

#include <CGAL/Surface_mesh_geodesic_Delaunay/vertex_angle_sums.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <CGAL/property_map.h>

#include <boost/property_map/property_map.hpp>

#include <cstdlib>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Surface_mesh;
typedef Surface_mesh::Vertex_index                          vertex_descriptor;

namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
namespace GP = CGAL::Surface_mesh_geodesic_Delaunay::parameters;

// a map that can be read but not written
struct Read_only_map
{
  typedef vertex_descriptor                 key_type;
  typedef double                            value_type;
  typedef double                            reference;
  typedef boost::readable_property_map_tag  category;
  friend double get(const Read_only_map&, vertex_descriptor) { return 0.; }
};

int main()
{
  Surface_mesh sm;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0),
                         K::Point_3(0, 0, 1), sm);
  auto sums = sm.add_property_map<vertex_descriptor, double>("v:sums", 0.).first;

#if defined(SMGD_CASE_wrong_point_type)
  // the traits' Point_3 is not the value type of the vertex point map
  SMGD::vertex_angle_sums(sm, sums, GP::geom_traits(CGAL::Simple_cartesian<double>()));
#elif defined(SMGD_CASE_read_only_output_map)
  SMGD::vertex_angle_sums(sm, Read_only_map());
#elif defined(SMGD_CASE_not_a_graph)
  const std::vector<K::Point_3> points;
  SMGD::vertex_angle_sums(points, sums);
#elif defined(SMGD_CASE_edge_lengths_not_numbers)
  // lengths given as points
  SMGD::vertex_angle_sums(sm, sums, GP::edge_length_map(
    CGAL::Constant_property_map<Surface_mesh::Edge_index, K::Point_3>(K::Point_3(0, 0, 0))));
#else
  SMGD::vertex_angle_sums(sm, sums);
#endif

  return sums[vertex_descriptor(0)] > 0. ? EXIT_SUCCESS : EXIT_FAILURE;
}
