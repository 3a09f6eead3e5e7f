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

  // Filled in place: no temporary arrays, each interior edge's length computed
  // once (on the halfedge that meets it first).
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  out.start_build(nv, nf);
  // first pass: the corners
  for(auto f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    if(fi >= nf) throw std::invalid_argument("face index map is not in [0, num_faces)");
    const halfedge_descriptor h0 = halfedge(f, tm);
    halfedge_descriptor h = h0;
    for(int i = 0; i < 3; ++i) {
      const std::size_t vi = get(vim, source(h, tm));
      if(vi >= nv) throw std::invalid_argument("vertex index map is not in [0, num_vertices)");
      out.set_source(Index(3 * fi + i), Index(vi));
      h = next(h, tm);
    }
    if(h != h0) throw std::invalid_argument("the mesh has a face that is not a triangle");
  }
  // second pass: opposite halfedges, located through the opposite face's
  // corners (the corner where the opposite halfedge starts, if it is the only
  // one with that vertex; otherwise by walking the face), and lengths
  for(auto f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    halfedge_descriptor h = halfedge(f, tm);
    for(int i = 0; i < 3; ++i, h = next(h, tm)) {
      const Index hi = Index(3 * fi + i);
      if(out.has_length(hi)) continue;  // set from the halfedge across
      const halfedge_descriptor o = opposite(h, tm);
      const double l = double(edge_length(h));
      out.set_length(hi, l);
      if(is_border(o, tm)) continue;
      const std::size_t gi = get(fim, face(o, tm));
      if(gi >= nf) throw std::invalid_argument("face index map is not in [0, num_faces)");
      const Index w = out.source(Intrinsic_mesh::halfedge(Index(fi), (i + 1) % 3));  // source(o)
      int j = -1, matches = 0;
      for(int k = 0; k < 3; ++k)
        if(out.source(Intrinsic_mesh::halfedge(Index(gi), k)) == w) { j = k; ++matches; }
      if(matches != 1) {
        halfedge_descriptor k = halfedge(face(o, tm), tm);
        j = 0;
        while(k != o && j < 3) { k = next(k, tm); ++j; }
        if(j == 3) throw std::logic_error("inconsistent halfedge structure");
      }
      const Index oi = Index(3 * gi + j);
      out.set_opposite(hi, oi);
      out.set_opposite(oi, hi);
      out.set_length(oi, l);
    }
  }
  out.finish_build(true);
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_FROM_FACE_GRAPH_H
