// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact geodesics on an OpenMesh mesh through CGAL's graph adaptor: the same
// distances and labels as on Surface_mesh (built only when OpenMesh is found).

#include <smgd_support/data.h>

#include <CGAL/Surface_mesh_geodesic_Delaunay/exact_geodesic_distances.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <CGAL/boost/graph/graph_traits_PolyMesh_ArrayKernelT.h>
#include <CGAL/boost/graph/properties_PolyMesh_ArrayKernelT.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef OpenMesh::PolyMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble> Open_mesh;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

TEST(Exact_geodesics, openmesh_gives_the_same_result)
{
  Surface_mesh sm;
  Open_mesh om;
  smgd_support::read_mesh("mech-holes-shark", sm);
  smgd_support::read_mesh("mech-holes-shark", om);
  ASSERT_EQ(num_vertices(om), num_vertices(sm));
  ASSERT_EQ(num_faces(om), num_faces(sm));

  // both read the file in order: the i-th vertex of each is the i-th point
  std::vector<boost::graph_traits<Open_mesh>::vertex_descriptor> ov(vertices(om).begin(), vertices(om).end());
  const std::vector<std::size_t> idx = {0, 1234, 4000};
  std::vector<Surface_mesh::Vertex_index> s_src;
  std::vector<boost::graph_traits<Open_mesh>::vertex_descriptor> o_src;
  for(std::size_t i : idx) { s_src.push_back(Surface_mesh::Vertex_index(Surface_mesh::size_type(i))); o_src.push_back(ov[i]); }

  std::vector<double> ds(num_vertices(sm));
  std::vector<std::size_t> ls(num_vertices(sm));
  SMGD::exact_geodesic_distances(sm, CGAL::make_property_map(ds), s_src,
                                 SMGD::parameters::nearest_source_map(CGAL::make_property_map(ls)));
  std::map<boost::graph_traits<Open_mesh>::vertex_descriptor, double> d_om;
  std::map<boost::graph_traits<Open_mesh>::vertex_descriptor, std::size_t> l_om;
  SMGD::exact_geodesic_distances(om, boost::make_assoc_property_map(d_om), o_src,
                                 SMGD::parameters::nearest_source_map(boost::make_assoc_property_map(l_om)));
  std::size_t positive = 0;
  for(std::size_t i = 0; i < ov.size(); ++i) {
    // same points but another halfedge order, so other unfolding chains: equal up
    // to rounding (seen: 4e-11 relative), within the 1e-9 of the SMSP comparison
    EXPECT_NEAR(d_om[ov[i]], ds[i], 1e-9 * ds[i]) << "vertex " << i;
    EXPECT_EQ(l_om[ov[i]], ls[i]) << "vertex " << i;
    positive += ds[i] > 0;
  }
  EXPECT_EQ(positive, ov.size() - idx.size());
}

} // namespace
