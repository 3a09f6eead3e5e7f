// Copyright (c) 2026 The CGAL Surface_mesh_geodesic_Delaunay project authors.
// This file is part of the CGAL Surface_mesh_geodesic_Delaunay package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

using Index = std::uint32_t;
constexpr Index null_index = std::numeric_limits<Index>::max();

/*
 * Compact, intrinsic view of a triangle mesh: everything the geodesic code
 * reads is a function of the edge lengths alone (so point input and edge-length
 * input give the same answers).
 *
 * Halfedge `h = 3f + i` runs inside face `f` from its corner `i` to its corner
 * `i+1 (mod 3)`; face `f` lies to its left.  Each halfedge has a local 2D frame:
 * its source at (0,0), its target at (length(h),0), and the third corner of
 * its face (the "apex") at (apex_x(h), apex_y(h)) with apex_y(h) >= 0.
 */
class Intrinsic_mesh
{
public:
  enum Vertex_flag : unsigned char {
    BORDER = 1,   // incident to a border edge
    SADDLE = 2,   // shortest paths may bend here (angle sum > 2 pi, reflex border, degenerate)
    ISOLATED = 4  // no incident face
  };

  Intrinsic_mesh() = default;

  /// `corners[f]` are the three vertices of face `f` in counterclockwise order,
  /// `opposite[3f+i]` the halfedge on the other side of halfedge `3f+i` (or
  /// `null_index` on the border), `length[3f+i]` its length.
  void build(std::size_t number_of_vertices,
             const std::vector<std::array<Index, 3> >& corners,
             std::vector<Index> opposite,
             std::vector<double> length)
  {
    const std::size_t nf = corners.size();
    if(opposite.size() != 3 * nf || length.size() != 3 * nf)
      throw std::invalid_argument("Intrinsic_mesh::build: inconsistent array sizes");
    if(3 * nf >= std::size_t(null_index) || number_of_vertices >= std::size_t(null_index))
      throw std::length_error("Intrinsic_mesh::build: mesh too large for 32-bit indices");

    m_nv = number_of_vertices;
    m_he.assign(3 * nf, Halfedge_record());
    for(std::size_t f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        if(corners[f][i] >= m_nv)
          throw std::invalid_argument("Intrinsic_mesh::build: vertex index out of range");
        m_he[3 * f + i].source = corners[f][i];
      }
    for(std::size_t h = 0; h < 3 * nf; ++h) {
      if(!(length[h] >= 0) || !std::isfinite(length[h]))
        throw std::invalid_argument("Intrinsic_mesh::build: edge length is negative, infinite or NaN");
      m_he[h].length = length[h];
      m_he[h].opposite = opposite[h];
    }
    // one length per edge (the propagation reads a child's edge length from
    // the face it leaves, not from the halfedge across): the halfedge with the
    // smaller index gives it
    for(std::size_t h = 0; h < 3 * nf; ++h) {
      const Index o = m_he[h].opposite;
      if(o == null_index) continue;
      if(o >= 3 * nf || opposite[o] != Index(h))
        throw std::invalid_argument("Intrinsic_mesh::build: inconsistent opposite halfedges");
      if(o < h) m_he[h].length = m_he[o].length;
    }

    compute_face_frames();
    compute_vertex_data();
  }

  std::size_t number_of_vertices() const { return m_nv; }
  std::size_t number_of_faces() const { return m_he.size() / 3; }
  std::size_t number_of_halfedges() const { return m_he.size(); }

  static Index next(Index h) { return (h % 3 == 2) ? h - 2 : h + 1; }
  static Index prev(Index h) { return (h % 3 == 0) ? h + 2 : h - 1; }
  static Index face(Index h) { return h / 3; }
  static Index halfedge(Index f, int i) { return 3 * f + Index(i); }

  Index source(Index h) const { return m_he[h].source; }
  Index target(Index h) const { return m_he[next(h)].source; }
  Index apex(Index h) const { return m_he[prev(h)].source; }
  Index opposite(Index h) const { return m_he[h].opposite; }
  double length(Index h) const { return m_he[h].length; }
  double apex_x(Index h) const { return m_he[h].apex_x; }
  double apex_y(Index h) const { return m_he[h].apex_y; }
  /// true if face `f` has a (numerically) zero-length edge or breaks the
  /// triangle inequality: windows never cross it, its vertices are saddles.
  bool is_degenerate_face(Index f) const { return m_degenerate_face[f] != 0; }

  double angle_sum(Index v) const { return m_angle_sum[v]; }
  bool is_border(Index v) const { return (m_vflags[v] & BORDER) != 0; }
  bool is_saddle(Index v) const { return (m_vflags[v] & SADDLE) != 0; }
  bool is_isolated(Index v) const { return (m_vflags[v] & ISOLATED) != 0; }

  /// halfedges whose source is `v`
  const Index* outgoing_begin(Index v) const { return m_out.data() + m_out_begin[v]; }
  const Index* outgoing_end(Index v) const { return m_out.data() + m_out_begin[v + 1]; }

  /// hint to the processor that halfedge `h`'s record will be read soon
  /// (always inlined: GCC drops calls to a function that only prefetches)
#if defined(__GNUC__) || defined(__clang__)
  __attribute__((always_inline))
#endif
  inline void prefetch(Index h) const
  {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(m_he.data() + h);
#else
    (void)h;
#endif
  }

  /// a length scale of the mesh (mean edge length), for relative tolerances
  double mean_edge_length() const { return m_mean_length; }

private:
  void compute_face_frames()
  {
    const std::size_t nh = m_he.size();
    m_degenerate_face.assign(nh / 3, 0);
    double sum = 0;
    for(std::size_t h = 0; h < nh; ++h) sum += m_he[h].length;
    m_mean_length = nh ? sum / double(nh) : 0.;

    for(std::size_t f = 0; f < nh / 3; ++f) {
      for(int i = 0; i < 3; ++i) {
        const Index h = Index(3 * f + i);
        const double a = m_he[h].length;         // base
        const double b = m_he[prev(h)].length;   // apex -> source(h)
        const double c = m_he[next(h)].length;   // target(h) -> apex
        if(!(a > 0)) { m_degenerate_face[f] = 1; continue; }
        const double x = (a * a + b * b - c * c) / (2 * a);
        const double y2 = b * b - x * x;
        m_he[h].apex_x = x;
        m_he[h].apex_y = y2 > 0 ? std::sqrt(y2) : 0.;
      }
      // Degenerate when an edge is negligible against the longest one or the
      // triangle inequality fails beyond rounding.  Zero-height faces with
      // proper edges (needles, caps) are not degenerate: windows cross them as
      // the limit of thin triangles.
      const double l0 = m_he[3 * f].length, l1 = m_he[3 * f + 1].length, l2 = m_he[3 * f + 2].length;
      const double lmax = std::max(l0, std::max(l1, l2));
      const double lmin = std::min(l0, std::min(l1, l2));
      if(!(lmin > 1e-12 * lmax) || lmax > (l0 + l1 + l2 - lmax) * (1 + 1e-12))
        m_degenerate_face[f] = 1;
    }
  }

  static double corner_angle(double opposite_len, double adj1, double adj2)
  {
    if(!(adj1 > 0) || !(adj2 > 0)) return 0.;
    double c = (adj1 * adj1 + adj2 * adj2 - opposite_len * opposite_len) / (2 * adj1 * adj2);
    c = c < -1 ? -1 : (c > 1 ? 1 : c);
    return std::acos(c);
  }

  void compute_vertex_data()
  {
    const std::size_t nh = m_he.size();
    const double two_pi = 2 * 3.14159265358979323846;
    m_angle_sum.assign(m_nv, 0.);
    m_vflags.assign(m_nv, 0);
    std::vector<char> touches_degenerate(m_nv, 0);
    std::vector<char> has_face(m_nv, 0);
    for(std::size_t h = 0; h < nh; ++h) {
      const Index v = m_he[h].source;
      has_face[v] = 1;
      // angle at source(h), between h and prev(h)
      m_angle_sum[v] += corner_angle(m_he[next(Index(h))].length, m_he[h].length, m_he[prev(Index(h))].length);
      if(m_he[h].opposite == null_index) {
        m_vflags[m_he[h].source] |= BORDER;
        m_vflags[m_he[next(Index(h))].source] |= BORDER;
      }
      if(m_degenerate_face[h / 3]) touches_degenerate[v] = 1;
    }
    for(std::size_t v = 0; v < m_nv; ++v) {
      if(!has_face[v]) { m_vflags[v] |= ISOLATED; continue; }
      const bool border = (m_vflags[v] & BORDER) != 0;
      // A shortest path can pass through a vertex only where the total angle on
      // at least one side exceeds pi: interior vertices with angle sum above
      // 2 pi, border vertices above pi.  Flat vertices (2 pi up to rounding) are
      // not saddles: windows sweep straight across them.
      const double limit = border ? two_pi / 2 : two_pi;
      if(m_angle_sum[v] > limit * (1 + 1e-12) || touches_degenerate[v])
        m_vflags[v] |= SADDLE;
    }
    // CSR of outgoing halfedges
    m_out_begin.assign(m_nv + 1, 0);
    for(std::size_t h = 0; h < nh; ++h) ++m_out_begin[m_he[h].source + 1];
    for(std::size_t v = 0; v < m_nv; ++v) m_out_begin[v + 1] += m_out_begin[v];
    m_out.resize(nh);
    std::vector<Index> fill(m_out_begin.begin(), m_out_begin.end() - 1);
    for(std::size_t h = 0; h < nh; ++h) m_out[fill[m_he[h].source]++] = Index(h);
  }

  std::size_t m_nv = 0;
  // everything per halfedge in one 32-byte record: the propagation reads a
  // halfedge's length, frame, opposite and source together, and the three
  // halfedges of a face are adjacent
  struct Halfedge_record
  {
    double length = 0, apex_x = 0, apex_y = 0;
    Index source = null_index, opposite = null_index;
  };
  std::vector<Halfedge_record> m_he;
  std::vector<char> m_degenerate_face;
  std::vector<double> m_angle_sum;   // per vertex
  std::vector<unsigned char> m_vflags;
  std::vector<Index> m_out_begin, m_out;
  double m_mean_length = 0;
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_INTRINSIC_MESH_H
