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

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef OpenMesh::PolyMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble> Open_mesh;
typedef CGAL::Surface_mesh<K::Point_3> Surface_mesh;
namespace SMGD = CGAL::Surface_mesh_geodesic_Delaunay;

// The OpenMesh copy is made with OpenMesh's own API, not with CGAL::IO::read_polygon_mesh()
// or CGAL::copy_face_graph(): both write the points through CGAL 5.5's OM_point_pmap::put(),
// which casts each coordinate to float (CGAL/boost/graph/properties_OpenMesh.h), so the two
// meshes differed by up to 3e-9 relative in distance.  (GCC 12's SLP vectorizer drops two of
// those three casts at -O2/-O3, not at -O1: the error was 8e-10 in Release, 3e-9 with the
// sanitizers, where the test failed.)  Face f starts at its corner f % 3, so the halfedge
// order differs from the Surface_mesh's.
void copy_to_openmesh(const Surface_mesh& sm, Open_mesh& om)
{
  std::vector<Open_mesh::VertexHandle> vh;
  for(auto v : vertices(sm)) {
    const K::Point_3& p = sm.point(v);
    vh.push_back(om.add_vertex(Open_mesh::Point(p.x(), p.y(), p.z())));
  }
  std::size_t f = 0;
  for(auto fd : faces(sm)) {
    std::vector<Open_mesh::VertexHandle> c;
    for(auto v : vertices_around_face(halfedge(fd, sm), sm)) c.push_back(vh[v]);
    std::rotate(c.begin(), c.begin() + (f++ % c.size()), c.end());
    om.add_face(c);
  }
}

TEST(Exact_geodesics, openmesh_gives_the_same_result)
{
  Surface_mesh sm;
  Open_mesh om;
  smgd_support::read_mesh("mech-holes-shark", sm);
  copy_to_openmesh(sm, om);
  ASSERT_EQ(num_vertices(om), num_vertices(sm));
  ASSERT_EQ(num_faces(om), num_faces(sm));
  ASSERT_EQ(num_halfedges(om), num_halfedges(sm));

  // the i-th vertex of each is the i-th point, bit for bit, as the geodesic code reads it
  std::vector<boost::graph_traits<Open_mesh>::vertex_descriptor> ov(vertices(om).begin(), vertices(om).end());
  const auto ovpm = get(CGAL::vertex_point, om);
  for(std::size_t i = 0; i < ov.size(); ++i)
    ASSERT_EQ(get(ovpm, ov[i]), sm.point(Surface_mesh::Vertex_index(Surface_mesh::size_type(i)))) << "vertex " << i;
  // and the faces start elsewhere
  std::size_t other_start = 0;
  auto of = faces(om).begin();
  for(auto fd : faces(sm)) {
    other_start += std::size_t(source(halfedge(*of, om), om).idx()) != std::size_t(source(halfedge(fd, sm), sm));
    ++of;
  }
  EXPECT_GT(other_start, num_faces(sm) / 2);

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
  double max_relative = 0;
  for(std::size_t i = 0; i < ov.size(); ++i) {
    if(ds[i] > 0) max_relative = (std::max)(max_relative, std::abs(d_om[ov[i]] - ds[i]) / ds[i]);
    // same points, other halfedge order (other unfolding frames): equal up to rounding
    // (measured: bit for bit, in Release and with the sanitizers at -O1)
    EXPECT_NEAR(d_om[ov[i]], ds[i], 1e-12 * ds[i]) << "vertex " << i;
    EXPECT_EQ(l_om[ov[i]], ls[i]) << "vertex " << i;
    positive += ds[i] > 0;
  }
  EXPECT_EQ(positive, ov.size() - idx.size());
  std::ostringstream os;
  os << max_relative;
  RecordProperty("max_relative_difference", os.str());
}

} // namespace
