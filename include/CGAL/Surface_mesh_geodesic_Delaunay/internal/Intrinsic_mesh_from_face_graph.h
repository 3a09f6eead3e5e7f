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

  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  std::vector<std::array<Index, 3> > corners(nf);
  std::vector<double> length(3 * nf);
  std::vector<Index> opposite_he(3 * nf, null_index);

  // first pass: corners and lengths; remember each face's first halfedge
  std::vector<halfedge_descriptor> first(nf);
  for(auto f : faces(tm)) {
    const std::size_t fi = get(fim, f);
    if(fi >= nf) throw std::invalid_argument("face index map is not in [0, num_faces)");
    halfedge_descriptor h = halfedge(f, tm);
    first[fi] = h;
    for(int i = 0; i < 3; ++i) {
      const std::size_t vi = get(vim, source(h, tm));
      if(vi >= nv) throw std::invalid_argument("vertex index map is not in [0, num_vertices)");
      corners[fi][i] = Index(vi);
      length[3 * fi + i] = double(edge_length(h));
      h = next(h, tm);
    }
    if(h != first[fi]) throw std::invalid_argument("the mesh has a face that is not a triangle");
  }
  // second pass: opposite halfedges, located through the opposite face's corners
  for(std::size_t fi = 0; fi < nf; ++fi) {
    halfedge_descriptor h = first[fi];
    for(int i = 0; i < 3; ++i, h = next(h, tm)) {
      const halfedge_descriptor o = opposite(h, tm);
      if(is_border(o, tm)) continue;
      const std::size_t gi = get(fim, face(o, tm));
      halfedge_descriptor k = first[gi];
      int j = 0;
      while(k != o && j < 3) { k = next(k, tm); ++j; }
      if(j == 3) throw std::logic_error("inconsistent halfedge structure");
      opposite_he[3 * fi + i] = Index(3 * gi + j);
    }
  }
  out.build(nv, corners, std::move(opposite_he), std::move(length));
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_FROM_FACE_GRAPH_H
