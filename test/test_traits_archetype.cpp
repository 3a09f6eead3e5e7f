// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

// Instantiates every public function of the package with the `GeodesicTraits_3` archetype, so
// that a function using anything beyond the concept fails to compile here.  When you add a
// public function, add its instantiation below.

#include <CGAL/Surface_mesh_geodesic_Delaunay.h>

#include "Geodesic_traits_3_archetype.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include <iterator>
#include <vector>

namespace {

typedef smgd_test::Geodesic_traits_3_archetype              Archetype;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3>                      Surface_mesh;
typedef Surface_mesh::Vertex_index                          vertex_descriptor;

namespace GP = CGAL::Surface_mesh_geodesic_Delaunay::parameters;

// the mesh's points, seen as archetype points
struct Archetype_point_map
{
  typedef vertex_descriptor                  key_type;
  typedef Archetype::Point_3                 value_type;
  typedef value_type                         reference;
  typedef boost::readable_property_map_tag   category;

  const Surface_mesh* mesh;

  friend value_type get(const Archetype_point_map& map, key_type v)
  {
    const K::Point_3& p = map.mesh->point(v);
    return value_type(p.x(), p.y(), p.z());
  }
};

Surface_mesh icosahedron()
{
  Surface_mesh sm;
  CGAL::make_icosahedron(sm, K::Point_3(1, 2, 3), 2.);
  return sm;
}

TEST(GeodesicTraitsArchetype, VertexAngleSums)
{
  Surface_mesh sm = icosahedron();
  auto with_archetype = sm.add_property_map<vertex_descriptor, double>("v:archetype", -1.).first;
  auto with_kernel = sm.add_property_map<vertex_descriptor, double>("v:kernel", -1.).first;

  CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums(
    sm, with_archetype, GP::vertex_point_map(Archetype_point_map{&sm}).geom_traits(Archetype()));
  CGAL::Surface_mesh_geodesic_Delaunay::vertex_angle_sums(sm, with_kernel, GP::geom_traits(K()));

  ASSERT_EQ(num_vertices(sm), 12u);
  for(vertex_descriptor v : vertices(sm))
  {
    EXPECT_NEAR(with_archetype[v], with_kernel[v], 1e-14) << v;
    EXPECT_NEAR(with_archetype[v], 5. * CGAL_PI / 3., 1e-12) << v;   // five equilateral corners
  }
}

// exact geodesics: the free function and every member of the class that uses the traits
TEST(GeodesicTraitsArchetype, ExactGeodesicDistances)
{
  namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
  Surface_mesh sm = icosahedron();
  const std::vector<vertex_descriptor> sources(1, vertex_descriptor(0));
  std::vector<double> with_archetype(num_vertices(sm)), with_kernel(num_vertices(sm));
  std::vector<std::size_t> labels(num_vertices(sm));
  SMGD::exact_geodesic_distances(
    sm, CGAL::make_property_map(with_archetype), sources,
    SMGD::parameters::nearest_source_map(CGAL::make_property_map(labels))
      .vertex_point_map(Archetype_point_map{&sm}).geom_traits(Archetype()));
  SMGD::exact_geodesic_distances(sm, CGAL::make_property_map(with_kernel), sources);
  for(vertex_descriptor v : vertices(sm)) {
    EXPECT_NEAR(with_archetype[v], with_kernel[v], 1e-14) << v;
    EXPECT_EQ(labels[v], 0u);
  }
  EXPECT_EQ(with_kernel[0], 0.);
  EXPECT_GT(with_kernel[5], 0.);

  SMGD::Exact_geodesic_distances_3<Surface_mesh, Archetype_point_map, Archetype> g(
    sm, GP::vertex_point_map(Archetype_point_map{&sm}).geom_traits(Archetype()));
  g.add_source(vertex_descriptor(3));
  std::vector<Archetype::Point_3> path;
  g.shortest_path_points(vertex_descriptor(9), std::back_inserter(path));
  EXPECT_GE(path.size(), 2u);
  EXPECT_GT(g.distance(vertex_descriptor(9)), 0.);
}

} // namespace
