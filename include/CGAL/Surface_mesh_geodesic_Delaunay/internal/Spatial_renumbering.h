// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SPATIAL_RENUMBERING_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SPATIAL_RENUMBERING_H

#include <CGAL/Surface_mesh_geodesic_Delaunay/internal/Intrinsic_mesh.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

/// New indices for the faces and vertices of a mesh that keep neighbours near one another in
/// memory: faces along a Morton (Z-order) curve through their centroids, vertices in the order
/// the faces first use them (vertices of no face last, in their old order).  The propagation's
/// bounded runs read the halfedges and vertices of a small disk; in the order a Loop
/// subdivision leaves (the new vertices and faces appended apart from their neighbours) most
/// steps of a run miss the cache.  `vertex_rank[i]` is the new index of vertex `i` of the old
/// numbering, `face_rank[f]` that of face `f`.
struct Spatial_renumbering
{
  std::vector<Index> vertex_rank, face_rank;
};

/// A readable index map: the rank, in `rank`, of the index `base` gives.  (`rank` must outlive
/// the map.)
template <class BaseIndexMap>
class Renumbered_index_map
{
public:
  typedef typename boost::property_traits<BaseIndexMap>::key_type key_type;
  typedef std::size_t value_type;
  typedef std::size_t reference;
  typedef boost::readable_property_map_tag category;

  Renumbered_index_map() : m_rank(nullptr) {}
  Renumbered_index_map(BaseIndexMap base, const std::vector<Index>& rank) : m_base(base), m_rank(&rank) {}

  friend std::size_t get(const Renumbered_index_map& m, const key_type& k)
  {
    return std::size_t((*m.m_rank)[std::size_t(get(m.m_base, k))]);
  }

private:
  BaseIndexMap m_base;
  const std::vector<Index>* m_rank;
};

/// The renumbering of `tm` (faces and vertices indexed by `fim` and `vim`), from `point`: x y z
/// by vertex index (as `vertex_points()` of isotropic_simplification.h gives them).
/// The grid of the curve has 2^10 cells a side over the bounding box: finer than the faces of
/// any mesh up to millions of them, and its 30-bit codes sort in two counting passes.
/// \throws std::invalid_argument if an index map gives an index out of range
template <class TriangleMesh, class VertexIndexMap, class FaceIndexMap>
Spatial_renumbering spatial_renumbering(const TriangleMesh& tm, VertexIndexMap vim, FaceIndexMap fim,
                                        const std::vector<double>& point)
{
  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  if(nv >= std::size_t(null_index) || nf >= std::size_t(null_index))
    throw std::length_error("spatial renumbering: too many vertices or faces for 32-bit indices");
  if(point.size() != 3 * nv) throw std::invalid_argument("spatial renumbering: one point a vertex is needed");
  Spatial_renumbering r;
  double lo[3], hi[3];
  for(int k = 0; k < 3; ++k) { lo[k] = std::numeric_limits<double>::infinity(); hi[k] = -lo[k]; }
  for(std::size_t i = 0; i < nv; ++i)
    for(int k = 0; k < 3; ++k) {
      lo[k] = (std::min)(lo[k], point[3 * i + k]);
      hi[k] = (std::max)(hi[k], point[3 * i + k]);
    }
  double scale[3];
  for(int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 1023.999 / (hi[k] - lo[k]) : 0.;
  // 10 bits of each coordinate, interleaved
  auto spread = [](std::uint32_t x) {
    x &= 0x3ff;
    x = (x | (x << 16)) & 0x030000ff;
    x = (x | (x << 8)) & 0x0300f00f;
    x = (x | (x << 4)) & 0x030c30c3;
    x = (x | (x << 2)) & 0x09249249;
    return x;
  };
  std::vector<std::uint32_t> code(nf, 0);
  std::vector<Index> corner(3 * nf, null_index);   // the first three corners of each face
  for(auto f : faces(tm)) {
    const std::size_t fi = std::size_t(get(fim, f));
    if(fi >= nf) throw std::invalid_argument("face index map is not in [0, num_faces)");
    auto h = halfedge(f, tm);
    double c[3] = {0., 0., 0.};
    for(int j = 0; j < 3; ++j, h = next(h, tm)) {   // (a face of more corners is refused later)
      const std::size_t i = std::size_t(get(vim, source(h, tm)));
      if(i >= nv) throw std::invalid_argument("vertex index map is not in [0, num_vertices)");
      corner[3 * fi + j] = Index(i);
      for(int k = 0; k < 3; ++k) c[k] += point[3 * i + k];
    }
    std::uint32_t z = 0;
    for(int k = 0; k < 3; ++k) {
      const double t = (c[k] / 3 - lo[k]) * scale[k];
      z |= spread(t > 0 ? std::uint32_t((std::min)(t, 1023.)) : 0u) << k;
    }
    code[fi] = z;
  }
  // faces sorted by code: two stable counting passes of 15 bits
  std::vector<Index> order(nf), tmp(nf);
  for(std::size_t f = 0; f < nf; ++f) tmp[f] = Index(f);
  std::vector<std::size_t> count(std::size_t(1) << 15);
  for(int pass = 0; pass < 2; ++pass) {
    const int shift = 15 * pass;
    std::fill(count.begin(), count.end(), std::size_t(0));
    for(Index f : tmp) ++count[(code[f] >> shift) & 0x7fff];
    std::size_t sum = 0;
    for(std::size_t& c : count) { const std::size_t n = c; c = sum; sum += n; }
    for(Index f : tmp) order[count[(code[f] >> shift) & 0x7fff]++] = f;
    if(pass == 0) tmp.swap(order);
  }
  r.face_rank.assign(nf, null_index);
  r.vertex_rank.assign(nv, null_index);
  Index next_vertex = 0;
  for(std::size_t k = 0; k < nf; ++k) {
    const Index f = order[k];
    r.face_rank[f] = Index(k);
    for(int j = 0; j < 3; ++j) {
      const Index v = corner[3 * f + j];   // (null_index: a face index no face was given)
      if(v != null_index && r.vertex_rank[v] == null_index) r.vertex_rank[v] = next_vertex++;
    }
  }
  for(Index& rank : r.vertex_rank)
    if(rank == null_index) rank = next_vertex++;
  return r;
}

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_SPATIAL_RENUMBERING_H
