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

#include <smgd_support/generated_meshes.h>

#include <boost/property_map/property_map.hpp>

#include <gtest/gtest.h>

#include <array>
#include <iterator>
#include <set>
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

// geodesic Voronoi / Delaunay: the sampling functions, the labelling, the free function and every
// member of the class that uses the traits, compared with the same calls on the kernel (the traits
// compute the same doubles, so the results are identical, not only close)
TEST(GeodesicTraitsArchetype, GeodesicDelaunay)
{
  namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;
  const Surface_mesh sm = smgd_support::flat_jittered_grid<K::Point_3>(12, 5);
  const auto np_a = GP::vertex_point_map(Archetype_point_map{&sm}).geom_traits(Archetype());

  std::vector<vertex_descriptor> random_a, random_k;
  SMGD::random_vertex_samples(sm, 6, std::back_inserter(random_a), GP::random_seed(3u).vertex_point_map(
                                Archetype_point_map{&sm}).geom_traits(Archetype()));
  SMGD::random_vertex_samples(sm, 6, std::back_inserter(random_k), GP::random_seed(3u));
  ASSERT_EQ(random_a.size(), 6u);
  EXPECT_EQ(random_a, random_k);

  std::vector<vertex_descriptor> far_a, far_k;
  SMGD::farthest_point_vertex_samples(sm, random_a, 14, std::back_inserter(far_a), np_a);
  SMGD::farthest_point_vertex_samples(sm, random_k, 14, std::back_inserter(far_k));
  ASSERT_EQ(far_a.size(), 8u);
  EXPECT_EQ(far_a, far_k);
  std::vector<vertex_descriptor> samples = random_a;
  samples.insert(samples.end(), far_a.begin(), far_a.end());

  std::vector<std::size_t> labels_a(num_vertices(sm)), labels_k(num_vertices(sm));
  SMGD::geodesic_Voronoi_labelling(sm, samples, CGAL::make_property_map(labels_a), np_a);
  SMGD::geodesic_Voronoi_labelling(sm, samples, CGAL::make_property_map(labels_k));
  EXPECT_EQ(labels_a, labels_k);
  EXPECT_EQ(std::set<std::size_t>(labels_a.begin(), labels_a.end()).size(), samples.size());

  // the free function, output into a mesh of archetype points
  typedef CGAL::Surface_mesh<Archetype::Point_3> Archetype_mesh;
  Archetype_mesh out_a;
  Surface_mesh out_k;
  std::vector<std::size_t> sites_a(num_vertices(sm)), sites_k(num_vertices(sm));
  const bool valid_a = SMGD::geodesic_Delaunay_triangulation(
    sm, samples, out_a, GP::vertex_site_map(CGAL::make_property_map(sites_a))
                          .number_of_iterations(10).vertex_point_map(Archetype_point_map{&sm}).geom_traits(Archetype()));
  const bool valid_k = SMGD::geodesic_Delaunay_triangulation(
    sm, samples, out_k, GP::vertex_site_map(CGAL::make_property_map(sites_k)).number_of_iterations(10));
  EXPECT_EQ(valid_a, valid_k);
  EXPECT_EQ(num_faces(out_a), num_faces(out_k));
  EXPECT_GT(num_faces(out_a), 10u);
  EXPECT_TRUE(valid_a);
  EXPECT_EQ(sites_a, sites_k);
  EXPECT_GE(num_vertices(out_a), samples.size());

  // the class
  SMGD::Geodesic_Delaunay_triangulation_3<Surface_mesh, Archetype_point_map, Archetype> dt_a(sm, np_a);
  SMGD::Geodesic_Delaunay_triangulation_3<Surface_mesh> dt_k(sm);
  dt_a.set_samples(std::vector<vertex_descriptor>(samples.begin(), samples.end() - 1));
  dt_k.set_samples(std::vector<vertex_descriptor>(samples.begin(), samples.end() - 1));
  dt_a.add_sample(samples.back());
  dt_k.add_sample(samples.back());
  EXPECT_EQ(dt_a.edges(), dt_k.edges());
  EXPECT_EQ(dt_a.triangles(), dt_k.triangles());
  EXPECT_EQ(dt_a.is_valid(), dt_k.is_valid());
  EXPECT_EQ(dt_a.repair(), dt_k.repair());
  const std::vector<double> la = dt_a.edge_lengths(), lk = dt_k.edge_lengths();
  ASSERT_EQ(la.size(), lk.size());
  for(std::size_t i = 0; i < la.size(); ++i) EXPECT_NEAR(la[i], lk[i], 1e-12) << i;
  std::vector<std::vector<Archetype::Point_3> > lines;
  dt_a.edge_polylines(std::back_inserter(lines));
  EXPECT_EQ(lines.size(), la.size());
  std::vector<Archetype::Point_3> line;
  dt_a.edge_polyline(0, std::back_inserter(line));
  EXPECT_EQ(line.size(), lines[0].size());
  Archetype_mesh extracted;
  EXPECT_EQ(dt_a.extract(extracted), dt_k.is_valid());
  EXPECT_EQ(num_faces(extracted), dt_k.triangles().size());
  std::vector<decltype(dt_a)::Voronoi_edge_piece> pieces_a;
  std::vector<decltype(dt_k)::Voronoi_edge_piece> pieces_k;
  dt_a.voronoi_edges(std::back_inserter(pieces_a));
  dt_k.voronoi_edges(std::back_inserter(pieces_k));
  ASSERT_EQ(pieces_a.size(), pieces_k.size());
  EXPECT_GT(pieces_a.size(), 10u);
  for(std::size_t i = 0; i < pieces_a.size(); ++i) {
    EXPECT_EQ(pieces_a[i].first_sample, pieces_k[i].first_sample);
    EXPECT_EQ(pieces_a[i].points.size(), pieces_k[i].points.size());
  }
  const auto far = dt_a.farthest_vertex();
  EXPECT_EQ(far.first, dt_k.farthest_vertex().first);
  EXPECT_GT(far.second, 0.);
}

} // namespace
