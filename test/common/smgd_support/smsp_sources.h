// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Giving vertices to CGAL's Surface_mesh_shortest_path, the oracle of the tests.

#ifndef SMGD_SUPPORT_SMSP_SOURCES_H
#define SMGD_SUPPORT_SMSP_SOURCES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <stdexcept>

namespace smgd_support {

/// vertex `v` as a corner of one of its faces: CGAL 5.5's SMSP asserts on border vertices given
/// as vertices, never on face locations; throws for an isolated vertex
template <class SMSP, class Mesh>
typename SMSP::Face_location smsp_vertex_location(const Mesh& m,
                                                  typename boost::graph_traits<Mesh>::vertex_descriptor v)
{
  for(auto h : CGAL::halfedges_around_target(v, m)) {
    if(CGAL::is_border(h, m)) continue;
    const auto f = face(h, m);
    typename SMSP::Barycentric_coordinates w{{0, 0, 0}};
    int k = 0;
    for(auto g : CGAL::halfedges_around_face(halfedge(f, m), m)) {
      if(source(g, m) == v) w[k] = 1;
      ++k;
    }
    return typename SMSP::Face_location(f, w);
  }
  throw std::runtime_error("smsp_vertex_location: isolated vertex");
}

} // namespace smgd_support

#endif // SMGD_SUPPORT_SMSP_SOURCES_H
