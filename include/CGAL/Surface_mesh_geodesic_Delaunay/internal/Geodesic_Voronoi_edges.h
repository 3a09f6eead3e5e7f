// Copyright (c) 2026 The Surface_mesh_geodesic_Delaunay project contributors.
// All rights reserved.
//
// This file is part of Surface_mesh_geodesic_Delaunay, a CGAL-style third-party package
// built on CGAL; it is not part of CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Surface_mesh_geodesic_Delaunay developers

#ifndef CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H
#define CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_geodesic_Delaunay {
namespace internal {

// Traces the Voronoi edges inside the faces of a mesh on the exact distance
// field.  Inside a face the field is the lower envelope of the windows
// entering it (and of its vertices' and sources' distances), so the bisector
// of two cells is a union of hyperbola arcs.  Rather than intersecting the
// arcs, every output point is located on the bisector itself: it is where the
// exact nearest-source label switches along a segment of the face, found by
// bisection to the last bit of the segment's parameter.  Hence each point is
// equidistant, up to rounding, from its two (or three) sources.
//
// `Query(f, w)` returns the nearest source of the point with barycentric
// weights `w` in face `f`; `corner_label(f, i)` the label of corner i of f.
template <class Face, class Query, class Corner_label>
struct Voronoi_edge_tracer
{
  typedef std::array<double, 3> Weights;
  struct Piece
  {
    std::size_t first_cell, second_cell;   // the two cells the piece separates
    Face face;
    std::vector<Weights> points;           // from the first point to the last, all in `face`
  };

  Query query;
  Corner_label corner_label;
  int interior_points = 3;   // points between two ends of a piece
  int bisection_steps = 60;

  static Weights lerp(const Weights& a, const Weights& b, double t)
  {
    return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
  }

  // The switch of label along [a,b], label(a) == la != label(b); `other`
  // receives the label just past the switch (not always label(b): a third
  // cell can lie in between).
  Weights bisect(Face f, Weights a, Weights b, std::size_t la, std::size_t& other) const
  {
    other = query(f, b);
    for(int k = 0; k < bisection_steps; ++k) {
      const Weights m = lerp(a, b, 0.5);
      const std::size_t lm = query(f, m);
      if(lm == la) a = m; else { b = m; other = lm; }
    }
    return lerp(a, b, 0.5);
  }

  // A point of the bisector of cells la and lb near `m`: along the ray from
  // the corner `c` of cell la through m, up to the face border.
  bool bisector_point_near(Face f, int c, const Weights& m, std::size_t la, std::size_t lb, Weights& out) const
  {
    Weights corner = {{0, 0, 0}};
    corner[c] = 1;
    double smax = 1e300;
    for(int j = 0; j < 3; ++j) {
      const double d = m[j] - corner[j];
      if(d < 0) smax = std::min(smax, -corner[j] / d);
    }
    if(!(smax >= 1) || smax > 1e299) return false;
    // the exit point on the edge opposite c, computed without the cancellation
    // of corner + smax (m - corner), which is large when m is near the corner
    Weights far = m;
    far[c] = 0;
    double sum = 0;
    for(int j = 0; j < 3; ++j) { far[j] = std::max(far[j], 0.); sum += far[j]; }
    if(!(sum > 0)) return false;
    for(int j = 0; j < 3; ++j) far[j] /= sum;
    std::size_t other;
    out = bisect(f, corner, far, la, other);
    return other == lb;
  }

  template <class OutputIterator>
  OutputIterator trace_face(Face f, OutputIterator out) const
  {
    const std::size_t l[3] = {corner_label(f, 0), corner_label(f, 1), corner_label(f, 2)};
    if(l[0] == l[1] && l[1] == l[2]) return out;
    // crossings of the edges (corner i -> corner i+1) whose ends lie in different cells
    struct Crossing { int edge; Weights point; bool clean; };
    std::vector<Crossing> crossing;
    for(int i = 0; i < 3; ++i) {
      if(l[i] == l[(i + 1) % 3]) continue;
      Weights a = {{0, 0, 0}}, b = {{0, 0, 0}};
      a[i] = 1;
      b[(i + 1) % 3] = 1;
      std::size_t other;
      const Weights p = bisect(f, a, b, l[i], other);
      crossing.push_back(Crossing{i, p, other == l[(i + 1) % 3]});
    }
    if(crossing.size() == 2) {
      // the corner shared by the two crossed edges is alone in its cell
      const int lone = (crossing[0].edge + 1) % 3 == crossing[1].edge ? crossing[1].edge : crossing[0].edge;
      if(crossing[0].clean && crossing[1].clean)
        emit(piece(f, l[lone], l[(lone + 1) % 3], lone, crossing[0].point, crossing[1].point), out);
    } else if(crossing.size() == 3) {
      Weights v;
      if(!three_cell_point(f, l, v)) return out;
      for(const Crossing& c : crossing)
        if(c.clean) emit(piece(f, l[c.edge], l[(c.edge + 1) % 3], c.edge, c.point, v), out);
    }
    return out;
  }

  template <class OutputIterator>
  static void emit(Piece&& pc, OutputIterator& out)
  {
    if(pc.points.size() >= 2) *out++ = std::move(pc);
  }

  // the piece of bisector (la, lb) from p to q (both on it); c is a corner of cell la.
  // Interior points whose bisection meets another cell are left out.
  Piece piece(Face f, std::size_t la, std::size_t lb, int c, const Weights& p, const Weights& q) const
  {
    Piece pc{la, lb, f, {}};
    pc.points.push_back(p);
    for(int k = 1; k <= interior_points; ++k) {
      const Weights m = lerp(p, q, double(k) / (interior_points + 1));
      Weights b;
      if(bisector_point_near(f, c, m, la, lb, b)) pc.points.push_back(b);
    }
    pc.points.push_back(q);
    return pc;
  }

  // Where the three cells of the corners meet, by shrinking a triangle whose
  // corners lie in the three cells of the face's corners: split in four at the edge midpoints when a
  // part keeps three cells, else at the centroid (one of the three parts then
  // does, unless the centroid lies in a fourth cell: no meeting point here).
  bool three_cell_point(Face f, const std::size_t l[3], Weights& v) const
  {
    Weights t[3] = {{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
    std::size_t tl[3] = {l[0], l[1], l[2]};
    // the three original cells, each once (a fourth cell would give another meeting point)
    auto distinct = [l](const std::size_t* x) {
      auto in = [l](std::size_t y) { return y == l[0] || y == l[1] || y == l[2]; };
      return x[0] != x[1] && x[1] != x[2] && x[2] != x[0] && in(x[0]) && in(x[1]) && in(x[2]);
    };
    for(int depth = 0; depth < 2 * bisection_steps; ++depth) {
      const Weights m01 = lerp(t[0], t[1], 0.5), m12 = lerp(t[1], t[2], 0.5), m20 = lerp(t[2], t[0], 0.5);
      const std::size_t a = query(f, m01), b = query(f, m12), c = query(f, m20);
      const Weights sub[4][3] = {{t[0], m01, m20}, {m01, t[1], m12}, {m20, m12, t[2]}, {m01, m12, m20}};
      const std::size_t subl[4][3] = {{tl[0], a, c}, {a, tl[1], b}, {c, b, tl[2]}, {a, b, c}};
      int keep = -1;
      for(int s = 0; s < 4 && keep < 0; ++s) if(distinct(subl[s])) keep = s;
      if(keep >= 0) {
        for(int k = 0; k < 3; ++k) { t[k] = sub[keep][k]; tl[k] = subl[keep][k]; }
        continue;
      }
      const Weights g = {{(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
                          (t[0][2] + t[1][2] + t[2][2]) / 3}};
      const std::size_t lg = query(f, g);
      int replaced = -1;
      for(int k = 0; k < 3; ++k) if(tl[k] == lg) replaced = k;
      if(replaced < 0) return false;
      t[replaced] = g;
    }
    // centroid steps alone can leave a long thin triangle: only a small one locates the point
    double size = 0;
    for(int k = 0; k < 3; ++k)
      for(int j = 0; j < 3; ++j) size = std::max(size, std::abs(t[k][j] - t[(k + 1) % 3][j]));
    if(!(size < 1e-12)) return false;
    v = {{(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
          (t[0][2] + t[1][2] + t[2][2]) / 3}};
    return true;
  }
};

} // namespace internal
} // namespace Surface_mesh_geodesic_Delaunay
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_GEODESIC_DELAUNAY_INTERNAL_GEODESIC_VORONOI_EDGES_H
