// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_FROM_FACE_GRAPH_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_FROM_FACE_GRAPH_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/// Builds the intrinsic view of a triangle FaceGraph.  Vertex `v` becomes
/// `get(vim, v)`, face `f` becomes `get(fim, f)`, and halfedge `3*get(fim,f)+i`
/// is the `i`-th halfedge of `f` starting at `halfedge(f, tm)`.
/// `edge_length(h)` returns the length of the edge of halfedge `h` of `tm`.
template <class TriangleMesh, class VertexIndexMap, class FaceIndexMap, class EdgeLength>
void build_intrinsic_mesh(const TriangleMesh& tm, VertexIndexMap vim, FaceIndexMap fim,
                          const EdgeLength& edge_length, Intrinsic_mesh& out)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  // Filled in place, each edge's length computed once.
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm), nh = num_halfedges(tm);
  const auto him = CGAL::get_initialized_halfedge_index_map(tm);
  out.start_build(nv, nf, true);
  // first pass: the corners, and where each halfedge of `tm` went
  std::vector<Index>& position = out.build_scratch();
  assign_prefaulted(position, nh, null_index);
  for(auto f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    if(fi >= nf) throw std::invalid_argument("face index map is not in [0, num_faces)");
    const halfedge_descriptor h0 = halfedge(f, tm);
    halfedge_descriptor h = h0;
    for(int i = 0; i < 3; ++i) {
      const std::size_t vi = get(vim, source(h, tm));
      if(vi >= nv) throw std::invalid_argument("vertex index map is not in [0, num_vertices)");
      const std::size_t hi = get(him, h);
      if(hi >= nh) throw std::logic_error("inconsistent halfedge structure");
      out.set_source(Index(3 * fi + i), Index(vi));
      position[hi] = Index(3 * fi + i);
      h = next(h, tm);
    }
    if(h != h0)
      throw std::invalid_argument("exact geodesics: the input is not a triangle mesh (triangulate it "
                                  "first, e.g. with CGAL::Polygon_mesh_processing::triangulate_faces())");
  }
  // second pass, by edges: lengths and opposite halfedges (the two halfedges of an edge are
  // usually adjacent in `tm`'s order: writing both sides beats looking up the face across)
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    const Index hi = is_border(h, tm) ? null_index : position[get(him, h)];
    const Index oi = is_border(o, tm) ? null_index : position[get(him, o)];
    if(hi == null_index && oi == null_index) continue;  // an edge without faces
    const double l = double(edge_length(h));
    if(hi != null_index) { out.set_length(hi, l); out.set_opposite(hi, oi); }
    if(oi != null_index) { out.set_length(oi, l); out.set_opposite(oi, hi); }
  }
  out.finish_build();
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_FROM_FACE_GRAPH_H
